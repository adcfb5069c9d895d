#include "render/render_latex.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <string_view>

#include "derive/derivation.h"
#include "derive/solver.h"
#include "math/expr.h"
#include "problem/spec.h"
#include "test_support.h"
#include "text/latex.h"
#include "text/markdown.h"
#include "text/rich_text.h"

using namespace shadestep;

namespace {

// A step's forms as the given strings, as rendering its tree would give them.
EquationForms step(const std::string& symbol, const std::vector<std::string>& symbolic_terms,
                   const std::vector<std::string>& substituted_terms, const std::string& result) {
  EquationForms s;
  s.symbol = symbol;
  for (const auto& t : symbolic_terms) {
    s.symbolic_terms.push_back(s.symbolic.size());
    s.symbolic += t;
  }
  for (const auto& t : substituted_terms) {
    s.substituted_terms.push_back(s.substituted.size());
    s.substituted += t;
  }
  s.result = result;
  return s;
}

// Quantities 0, 1, 2 are a, b, c; b is the negative number −2, the others 3.
class AbcLookup final : public RenderLookup {
 public:
  AbcLookup() {
    for (QuantityId q = 0; q < 3; ++q) {
      texts_[q] = RefText{std::string(1, static_cast<char>('a' + q)), false, q == 1 ? "-2" : "3", false, q == 1, {}};
      values_[q] = Value::number(q == 1 ? -2 : 3);
    }
  }
  const RefText& text(QuantityId q) const override { return texts_[q]; }
  const Value& value(QuantityId q) const override { return values_[q]; }

 private:
  RefText texts_[3];
  Value values_[3];
};

// A form and its top-level terms, cut where render_terms says each starts.
std::vector<std::string> terms(const ExprPool& p, ExprId e, bool substituted, const std::string& before = "") {
  std::string out = before;
  std::vector<size_t> starts;
  render_terms(p, e, AbcLookup(), substituted, out, starts);
  std::vector<std::string> cut;
  for (size_t t = 0; t < starts.size(); ++t) {
    cut.push_back(out.substr(starts[t], (t + 1 < starts.size() ? starts[t + 1] : out.size()) - starts[t]));
  }
  if (!starts.empty()) CHECK(out.substr(0, starts[0]) == before);
  return cut;
}

}  // namespace

TEST_CASE("Every LaTeX special in text prints as itself", "[latex]") {
  CHECK(latex_escape_text("#$%&~_^\\{}") ==
        "\\#\\$\\%\\&\\textasciitilde{}\\_\\textasciicircum{}\\textbackslash{}\\{\\}");
  CHECK(latex_escape_text("\\input{/etc/passwd}") == "\\textbackslash{}input\\{/etc/passwd\\}");
  CHECK(latex_escape_text("\\write18{rm -rf /}") == "\\textbackslash{}write18\\{rm -rf /\\}");
}

TEST_CASE("Control characters are dropped from LaTeX text, line breaks kept", "[latex]") {
  CHECK(latex_escape_text(std::string("a\x01"
                                      "b\x1b"
                                      "c\nd")) == "abc\nd");
}

TEST_CASE("TeX's ligatures of text from the file print as the characters written", "[latex]") {
  // Under T1 -- is an en dash, --- an em dash, `` and '' curly quotes, ,, a low quote, !` ¡ and ?` ¿.
  CHECK(latex_escape_text("a--b---c") == "a-{}-b-{}-{}-c");
  CHECK(latex_escape_text("``q'' ,,r") == "\\`{}\\`{}q'{}' ,{},r");
  CHECK(latex_escape_text("!`?`") == "!\\`{}?\\`{}");
  CHECK(latex_escape_text("a-b, c's") == "a-b, c's");  // one of each is no ligature: as written
  CHECK(latex_escape_text("x-") == "x-");
}

TEST_CASE("ESC, VT, CR and DEL reach Markdown as their pictures, and LaTeX as nothing", "[latex]") {
  CHECK(markdown_escape(std::string("a\x1b[31mb\vc\rd\x7f"
                                    "e\tf\ng")) == "a\u241b\\[31mb\u240bc\u240dd\u2421e\tf\ng");
  CHECK(latex_escape_text(std::string("a\x1b"
                                      "b\vc\rd\x7f"
                                      "e")) == "abcde");
}

TEST_CASE("A list break ends a LaTeX line ragged there, and is nothing in Markdown", "[latex]") {
  const std::string text = "a," + list_break() + " b";
  CHECK(latex_escape_text(text) == "a,\\hspace{0pt plus 1fil}\\penalty0\\hspace{0pt plus -1fil} b");
  CHECK(markdown_escape(text) == "a, b");
  CHECK(rich_to_plain(text) == "a, b");
}

TEST_CASE("A Markdown line is cut between characters, never inside one", "[latex]") {
  CHECK(markdown_escape_line("ab\ncd") == "ab cd");
  CHECK(markdown_escape_line("a*bc", 2) == "a\\*…");
  std::string accents;  // 65 × é in 130 bytes: the cut keeps 64 whole é, 128 bytes
  for (int i = 0; i < 65; ++i) accents += "\xC3\xA9";
  CHECK(markdown_escape_line(accents, 64) == accents.substr(0, 128) + "…");
  CHECK(markdown_escape_line(accents.substr(0, 128), 64) == accents.substr(0, 128));
}

TEST_CASE("Symbols of the program's own sentences become text commands", "[latex]") {
  CHECK(latex_escape_text("1 \u2212 u, N\u00b7L, \u00b12") ==
        "1 \\textminus{} u, N\\textperiodcentered{}L, \\textpm{}2");
  CHECK(latex_escape_text("caf\u00e9") == "caf\u00e9");  // Latin letters go to pdflatex as they are
}

TEST_CASE("Every byte is escaped as the rules say, alone and between plain text", "[latex]") {
  // The rules, byte by byte, written out here rather than looked up in a table.
  const auto markdown = [](unsigned char c) -> std::string {
    if (c == static_cast<unsigned char>(list_break()[0])) return "";
    if (std::string_view("\\`*_[]<>$|#~&").find(static_cast<char>(c)) != std::string_view::npos)
      return "\\" + std::string(1, static_cast<char>(c));
    // A control character but a tab or a line feed, and DEL: its picture, U+2400 + c (U+2421 for DEL).
    if (c == 0x7F) return "\u2421";
    if (c < 0x20 && c != '\n' && c != '\t')
      return std::string{'\xE2', static_cast<char>(0x90), static_cast<char>(0x80 + c)};
    return std::string(1, static_cast<char>(c));
  };
  const auto latex = [](unsigned char c) -> std::string {
    if (c == static_cast<unsigned char>(list_break()[0]))
      return "\\hspace{0pt plus 1fil}\\penalty0\\hspace{0pt plus -1fil}";
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) return "";
    switch (c) {
      case '`':
        return "\\`{}";
      case '#':
        return "\\#";
      case '$':
        return "\\$";
      case '%':
        return "\\%";
      case '&':
        return "\\&";
      case '_':
        return "\\_";
      case '{':
        return "\\{";
      case '}':
        return "\\}";
      case '~':
        return "\\textasciitilde{}";
      case '^':
        return "\\textasciicircum{}";
      case '\\':
        return "\\textbackslash{}";
      case '<':
        return "\\textless{}";
      case '>':
        return "\\textgreater{}";
      case '|':
        return "\\textbar{}";
      default:
        return std::string(1, static_cast<char>(c));  // a lone byte beyond ASCII too: no symbol is one byte
    }
  };
  std::string all, all_markdown, all_latex;
  for (int b = 0; b < 256; ++b) {
    const auto c = static_cast<unsigned char>(b);
    const std::string one(1, static_cast<char>(c));
    INFO("byte " << b);
    CHECK(markdown_escape(one) == markdown(c));
    CHECK(latex_escape_text(one) == latex(c));
    CHECK(markdown_escape("ab" + one + "cd") == "ab" + markdown(c) + "cd");
    CHECK(latex_escape_text("ab" + one + "cd") == "ab" + latex(c) + "cd");
    if (b >= 0x80) continue;  // bytes beyond ASCII side by side could make a symbol
    all += one;
    all_markdown += markdown(c);
    all_latex += latex(c);
  }
  CHECK(markdown_escape(all) == all_markdown);
  CHECK(latex_escape_text(all) == all_latex);
}

TEST_CASE("A symbol is replaced only when all of its bytes are there", "[latex]") {
  CHECK(latex_escape_text("\u2212\u2212") == "\\textminus{}\\textminus{}");
  CHECK(latex_escape_text("a\u2014") == "a---");
  CHECK(latex_escape_text("\u00d7b") == "\\texttimes{}b");
  CHECK(latex_escape_text("a\xE2\x88") == "a\xE2\x88");  // the first two bytes of −, cut off
  CHECK(latex_escape_text("\xE2"
                          "b") ==
        "\xE2"
        "b");
  CHECK(latex_escape_text("\u00e9\u00d7") == "\u00e9\\texttimes{}");  // é and × share their first byte
}

TEST_CASE("Names in math are single letters, upright words, or escaped text", "[latex]") {
  CHECK(latex_name("A") == "A");
  CHECK(latex_name("F2") == "\\mathrm{F2}");
  CHECK(latex_name("top") == "\\mathrm{top}");
  CHECK(latex_name("a_b#") == "\\text{a\\_b\\#}");
  CHECK(latex_name("\\x{") == "\\text{\\textbackslash{}x\\{}");
}

TEST_CASE("A short equation stays on one line", "[latex]") {
  const EquationForms s = step("\\hat{N}_{3} \\cdot \\hat{L}", {"\\hat{N}_{3} \\cdot \\hat{L}"},
                               {"(-0.21\\hat{i} + 0.91\\hat{k}) \\cdot (1.00\\hat{k})"}, "0.91");
  CHECK(latex_equation(s) ==
        "\\[\n\\hat{N}_{3} \\cdot \\hat{L} = (-0.21\\hat{i} + 0.91\\hat{k}) \\cdot (1.00\\hat{k}) = 0.91\n\\]");
}

TEST_CASE("A long equation has one = per line and breaks a wide form before a sign", "[latex]") {
  const std::string bracket = " \\left[0.6 \\times 0.67 + 0.4 \\times 0.13^{4} + 0.4 \\times 0.13^{4}\\right]";
  const EquationForms s = step(
      "I_{P}", {"I_a k_a", " + \\frac{I_{l,1}}{d + K}", " + \\frac{I_{l,2}}{d + K}"},
      {"2 \\times 0.25", " + \\frac{8}{1 + 1} \\times" + bracket, " + \\frac{4}{1 + 1} \\times" + bracket}, "3.13");
  CHECK(latex_equation(s) ==
        "\\begin{align*}\n"
        "I_{P} &= I_a k_a + \\frac{I_{l,1}}{d + K} + \\frac{I_{l,2}}{d + K} \\\\\n"
        "  &= 2 \\times 0.25 + \\frac{8}{1 + 1} \\times" +
            bracket +
            " \\\\\n"
            "  &\\quad {}+ \\frac{4}{1 + 1} \\times" +
            bracket +
            " \\\\\n"
            "  &= 3.13\n"
            "\\end{align*}");
}

TEST_CASE("Math width counts a fraction as the wider of its parts and commands as nothing", "[latex]") {
  CHECK(latex_math_width("\\frac{123}{4}") == Approx(latex_math_width("123") + 4));
  CHECK(latex_math_width("\\hat{i}") == Approx(latex_math_width("i")));
  CHECK(latex_math_width("x^{2}") == Approx(latex_math_width("x") + 0.7 * latex_math_width("2")));
  CHECK(latex_math_width("a + b") > latex_math_width("ab"));
}

TEST_CASE("Math width, worked by hand from its rules", "[latex]") {
  // A letter or digit 6, a sign 13, . and , 3, a bracket 4.5, \cdot 14, spaces and braces
  // nothing; a subscript 0.7 of its own width; \frac the wider part + 4; \sqrt 10 + its
  // argument; \text 6 a character; an escaped brace 4.
  CHECK(latex_math_width("\\hat{N}_{3} \\cdot \\hat{L}") == Approx(6 + 0.7 * 6 + 14 + 6));
  CHECK(latex_math_width("\\frac{a + b}{c}") == Approx(6 + 13 + 6 + 4));
  CHECK(latex_math_width("\\frac{c}{a + b}") == Approx(6 + 13 + 6 + 4));
  CHECK(latex_math_width("\\sqrt{x^{2}}") == Approx(10 + 6 + 0.7 * 6));
  CHECK(latex_math_width("I_{l,1}") == Approx(6 + 0.7 * (6 + 3 + 6)));
  CHECK(latex_math_width("x^2") == Approx(6 + 0.7 * 6));  // a script of one character, no braces
  CHECK(latex_math_width("\\text{ab} = 0.5") == Approx(12 + 15 + 6 + 3 + 6));
  CHECK(latex_math_width("\\left(x\\right)") == Approx(4.5 + 6 + 4.5));
  CHECK(latex_math_width("\\{x\\}") == Approx(4 + 6 + 4));
  CHECK(latex_math_width("k_{\\{x\\}}") == Approx(6 + 0.7 * (4 + 6 + 4)));
  CHECK(latex_math_width("a^{b_{c}}") == Approx(6 + 0.7 * (6 + 0.7 * 6)));
}

TEST_CASE("An equation is set the same from the derivation's one string as from its forms", "[latex]") {
  // The fast route writes each equation once and measures each term once, a form's width the
  // sum of its terms'; the forms' route makes every form a string of its own. Both set every
  // step of every problem alike, at the widths of LaTeX and Markdown and at one so narrow
  // that nearly every equation is broken.
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("problems"))) {
    if (entry.path().extension() != ".json") continue;
    const Derivation d = solve(load_problem(entry.path().string()));
    for (const double width : {340.0, 420.0, 120.0}) {
      const EquationLayout layout{width, "[", "]", "<", ">"};
      for (const Step& s : d.steps()) {
        INFO(entry.path().filename().string() << " " << d.name(s) << " at " << width);
        const EquationForms f = equation_forms(d, s);
        CHECK(broken_equation(d, s, layout) == broken_equation(f, layout));
        for (const auto& [form, starts] :
             {std::pair{&f.symbolic, &f.symbolic_terms}, std::pair{&f.substituted, &f.substituted_terms}}) {
          double sum = 0;
          for (size_t t = 0; t < starts->size(); ++t) {
            const size_t to = t + 1 < starts->size() ? (*starts)[t + 1] : form->size();
            sum += latex_math_width(std::string_view(*form).substr((*starts)[t], to - (*starts)[t]));
          }
          CHECK(sum == Approx(latex_math_width(*form)).epsilon(1e-12));
        }
      }
    }
  }
}

TEST_CASE("Sums render as their top-level terms, each after the first with its sign", "[latex][expr]") {
  ExprPool p;
  const ExprId e = p.add({p.ref(0), p.mul({p.ref(1), p.ref(2)}), p.ref(1)});
  CHECK(terms(p, e, false) == std::vector<std::string>{"a", " + b c", " + b"});
  CHECK(terms(p, e, true) == std::vector<std::string>{"3", " + (-2) \\times 3", " + (-2)"});
  std::string substituted = "x = ";  // appended to what the buffer holds
  render_substituted(p, e, AbcLookup(), substituted);
  CHECK(substituted == "x = 3 + (-2) \\times 3 + (-2)");
  CHECK(terms(p, p.sub(p.ref(0), p.ref(2)), false) == std::vector<std::string>{"a", " - c"});
  CHECK(terms(p, p.mul({p.ref(0), p.ref(2)}), false) == std::vector<std::string>{"a c"});
  // The offsets are into the whole buffer, after whatever it held (the README's example).
  CHECK(terms(p, e, false, "I = ") == std::vector<std::string>{"a", " + b c", " + b"});
  std::string out = "I = ";
  std::vector<size_t> starts{99};  // appended to what the list holds
  render_terms(p, e, AbcLookup(), true, out, starts);
  CHECK(starts == std::vector<size_t>{99, 4, 5, 21});
  CHECK(out == "I = 3 + (-2) \\times 3 + (-2)");
}

TEST_CASE("A bracket put in before a piece keeps the terms' offsets", "[latex][expr]") {
  // (a + b) b − b^c, b being −2: the sum and the negative numbers are bracketed once written.
  ExprPool p;
  const ExprId e = p.sub(p.mul({p.add({p.ref(0), p.ref(1)}), p.ref(1)}), p.pow(p.ref(1), p.ref(2)));
  CHECK(terms(p, e, false) == std::vector<std::string>{"(a + b) b", " - b^{c}"});
  CHECK(terms(p, e, true) == std::vector<std::string>{"(3 + (-2)) \\times (-2)", " - (-2)^{3}"});
  std::string symbolic;
  render_symbolic(p, e, AbcLookup(), symbolic);
  CHECK(symbolic == "(a + b) b - b^{c}");
}
