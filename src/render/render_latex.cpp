#include "render/render_latex.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "problem/error.h"
#include "problem/technique_info.h"
#include "render/document_writer.h"
#include "text/latex.h"

namespace shadestep {

const std::vector<std::string> kLatexPackages{"\\usepackage[T1]{fontenc}", "\\usepackage{lmodern}",
                                              "\\usepackage{amsmath}", "\\usepackage{tikz}"};

namespace {

// The width an equation line may take, in the estimate's points. The estimate runs about
// 10% wide: at 400 the problems in problems/ overflow article's 345 pt text width by up to
// 20 pt, at 370 none does; 340 keeps real lines within about 315 pt.
constexpr double kLineWidth = 340;
constexpr double kEquals = 15;  // " = " in points

// The brace group starting at s[i] ('{'), without its braces; i moves past it. Every brace
// counts, an escaped one too.
std::string_view group(std::string_view s, size_t& i) {
  if (i >= s.size()) return {};
  if (s[i] != '{') return s.substr(i++, 1);
  int depth = 0;
  const size_t start = i + 1;
  for (; i < s.size(); ++i) {
    if (s[i] == '{')
      ++depth;
    else if (s[i] == '}' && --depth == 0)
      break;
  }
  const std::string_view inner = s.substr(start, i - start);
  ++i;
  return inner;
}

// The width of each character that is not a command, a subscript or a superscript: spaces
// nothing, signs 13, = as " = ", punctuation 3, brackets 4.5, the rest 6. Those that need
// more than a width (\ ^ _ and the braces, which count nothing) are kSpecial, so that the
// measuring loop asks one question of a plain character.
constexpr double kSpecial = -1;
struct CharWidths {
  double w[256];
  constexpr CharWidths() : w{} {
    for (double& x : w) x = 6;
    w[static_cast<unsigned char>(' ')] = 0;
    for (char c : {'+', '-'}) w[static_cast<unsigned char>(c)] = 13;
    w[static_cast<unsigned char>('=')] = kEquals;
    for (char c : {'.', ','}) w[static_cast<unsigned char>(c)] = 3;
    for (char c : {'(', ')', '[', ']', '|'}) w[static_cast<unsigned char>(c)] = 4.5;
    for (char c : {'\\', '^', '_', '{', '}'}) w[static_cast<unsigned char>(c)] = kSpecial;
  }
  double operator[](char c) const { return w[static_cast<unsigned char>(c)]; }
};
constexpr CharWidths kCharWidths;

bool ascii_letter(char c) { return static_cast<unsigned>((c | 0x20) - 'a') < 26u; }

// How a command counts, by its name (matched by length first: this runs over every
// character of every equation a document writes).
enum class Command { Space, Frac, Sqrt, Operator, Text, Nothing, Other };
Command command(std::string_view name) {
  switch (name.size()) {
    case 0:
      return Command::Space;  // \, \{ \\ and the like
    case 2:
      return name == "pm" ? Command::Operator : Command::Other;
    case 3:
      return name == "hat" ? Command::Nothing : Command::Other;
    case 4:
      if (name == "frac") return Command::Frac;
      if (name == "sqrt") return Command::Sqrt;
      if (name == "cdot") return Command::Operator;
      if (name == "text") return Command::Text;
      if (name == "left") return Command::Nothing;
      return Command::Other;
    case 5:
      if (name == "times") return Command::Operator;
      if (name == "right") return Command::Nothing;
      return Command::Other;
    case 6:
      if (name == "mathrm") return Command::Text;
      if (name == "mathbf") return Command::Nothing;
      return Command::Other;
    case 13:
      return name == "textbackslash" ? Command::Text : Command::Other;
    case 14:
      return name == "textasciitilde" ? Command::Text : Command::Other;
    default:
      return Command::Other;
  }
}

double group_width(std::string_view s, size_t& i);

// The width of s from i to its end or, in a group, to the } that closes it (i then past
// it), in one pass: a group's width is worked out as it is read, and added to the width
// before it as a whole (so a group's sum is the same whether it is read here or alone).
// A brace closes or opens a group as group() counts braces, an escaped one too.
double measure(std::string_view s, size_t& at, bool in_group) {
  double w = 0;
  int depth = 0;
  size_t i = at;  // at is written back on the way out: a local stays in a register
  const size_t n = s.size();
  while (i < n) {
    const char c = s[i];
    if (const double plain = kCharWidths[c]; plain != kSpecial) {
      w += plain;
      ++i;
    } else if (c == '{') {
      ++depth;
      ++i;
    } else if (c == '}') {
      ++i;
      if (in_group && depth == 0) break;
      --depth;
    } else if (c == '\\') {
      size_t j = i + 1;
      while (j < n && ascii_letter(s[j])) ++j;
      const Command command_kind = command(s.substr(i + 1, j - i - 1));
      i = j;
      switch (command_kind) {
        case Command::Space:
          w += 4;
          if (i < n && (s[i] == '{' || s[i] == '}')) {  // \{ or \}: a brace as group() counts it
            if (s[i++] == '{') {
              ++depth;
            } else if (in_group && depth == 0) {
              at = i;
              return w;
            } else {
              --depth;
            }
          } else {
            ++i;
          }
          break;
        case Command::Frac: {
          const double num = group_width(s, i), den = group_width(s, i);
          w += std::max(num, den) + 4;
          break;
        }
        case Command::Sqrt:
          w += 10 + group_width(s, i);
          break;
        case Command::Operator:
          w += 14;
          break;
        case Command::Text:
          w += 6 * static_cast<double>(group(s, i).size());
          break;
        case Command::Nothing:
          break;  // the argument or delimiter that follows counts
        case Command::Other:
          w += 7;
          break;
      }
    } else {  // ^ or _
      ++i;
      if (i + 2 < n && s[i] == '{' && s[i + 2] == '}' && kCharWidths[s[i + 1]] != kSpecial) {
        w += 0.7 * kCharWidths[s[i + 1]];  // _{P}: what group_width works out, quicker
        i += 3;
      } else {
        w += 0.7 * group_width(s, i);
      }
    }
  }
  at = i;
  return w;
}

// The width of the group at s[i], or of the one character there when it is not a group.
double group_width(std::string_view s, size_t& i) {
  if (i >= s.size()) return 0;
  if (s[i] != '{') {
    size_t k = 0;
    return measure(s.substr(i++, 1), k, false);
  }
  ++i;
  return measure(s, i, true);
}

}  // namespace

double latex_math_width(std::string_view s) {
  size_t i = 0;
  return measure(s, i, false);
}

namespace {

constexpr EquationLayout kLatexLayout{kLineWidth, "\\[\n", "\n\\]", "\\begin{align*}\n", "\n\\end{align*}"};

// An equation's parts measured once: each part's width and, for a form that may be broken
// before its terms, each term's (a part's width is then the sum of its terms', which is its
// width read whole up to rounding; a decision that rounding could turn, within kTie of the
// line's width, is taken on the width read whole, as it always was).
constexpr double kTie = 1e-6;
struct Measured {
  std::string_view parts[4];
  double widths[4];
  const std::vector<size_t>* starts[4];  // a part's terms, or null
  size_t first_term[4];                  // its first in term_widths
  std::vector<double>& term_widths;

  std::string_view term(size_t k, size_t t) const {
    const std::vector<size_t>& st = *starts[k];
    const size_t from = st[t], to = t + 1 < st.size() ? st[t + 1] : parts[k].size();
    return parts[k].substr(from, to - from);
  }
  // Whether width w plus what is before it fits the line, decided as on the exact width.
  static bool fits(double before, double w, std::string_view part, double line) {
    if (std::abs(before + w - line) <= kTie) w = latex_math_width(part);
    return before + w <= line;
  }
};

// A form that may be broken before its terms: its text, and where each term starts in it.
struct Breakable {
  std::string_view text;
  const std::vector<size_t>* starts;
};

Measured measure_parts(const std::string_view* parts, size_t n, Breakable symbolic, Breakable substituted,
                       std::vector<double>& term_widths) {
  Measured m{{}, {}, {}, {}, term_widths};
  term_widths.clear();
  for (size_t k = 0; k < n; ++k) {
    m.parts[k] = parts[k];
    m.starts[k] = k == 0                         ? nullptr
                  : parts[k] == substituted.text ? substituted.starts
                  : parts[k] == symbolic.text    ? symbolic.starts
                                                 : nullptr;
    if (!m.starts[k]) {
      m.widths[k] = latex_math_width(parts[k]);
      continue;
    }
    m.first_term[k] = term_widths.size();
    double w = 0;
    for (size_t t = 0; t < m.starts[k]->size(); ++t) w += term_widths.emplace_back(latex_math_width(m.term(k, t)));
    m.widths[k] = w;
  }
  return m;
}

// Whether the parts fit on one line, joined by " = ".
bool fits_one_line(const Measured& m, size_t n, double line) {
  double total = 0;
  for (size_t k = 0; k < n; ++k) total += m.widths[k] + kEquals;
  if (std::abs(total - kEquals - line) <= kTie) {  // too near to call on the sums: measured whole
    total = 0;
    for (size_t k = 0; k < n; ++k) total += latex_math_width(m.parts[k]) + kEquals;
  }
  return total - kEquals <= line;
}

// The equation over aligned lines, one `=` to a line, a form still too wide broken before
// the signs of its top-level terms.
std::string aligned_equation(const Measured& m, size_t n, const EquationLayout& layout) {
  const double indent = m.widths[0] + kEquals;  // where the right-hand sides start
  std::string out;
  out += layout.aligned_open;
  out += m.parts[0];
  for (size_t k = 1; k < n; ++k) {
    out += k == 1 ? " &= " : " \\\\\n  &= ";
    if (!m.starts[k] || Measured::fits(indent, m.widths[k], m.parts[k], layout.width)) {
      out += m.parts[k];
      continue;
    }
    // Too wide: as many terms to a line as fit, later lines indented and starting with
    // their sign ({} makes it a binary sign, not a unary one).
    double line = indent;
    for (size_t t = 0; t < m.starts[k]->size(); ++t) {
      const std::string_view term = m.term(k, t);
      const double w = m.term_widths[m.first_term[k] + t];
      if (t > 0 && line + w > layout.width) {
        out += " \\\\\n  &\\quad {}";
        out += term.substr(1);  // " + x" → "{}+ x"
        line = indent + 18 + w;
      } else {
        out += term;
        line += w;
      }
    }
  }
  out += layout.aligned_close;
  return out;
}

}  // namespace

std::string latex_equation(const Derivation& d, const Step& s) { return broken_equation(d, s, kLatexLayout); }

std::string latex_equation(const EquationForms& forms) { return broken_equation(forms, kLatexLayout); }

std::string broken_equation(const EquationForms& forms, const EquationLayout& layout) {
  const std::vector<std::string_view> parts = equation_parts(forms);
  std::vector<double> term_widths;
  const Measured m = measure_parts(parts.data(), parts.size(), {forms.symbolic, &forms.symbolic_terms},
                                   {forms.substituted, &forms.substituted_terms}, term_widths);
  if (!fits_one_line(m, parts.size(), layout.width)) return aligned_equation(m, parts.size(), layout);
  std::string out = layout.line_open;
  for (size_t k = 0; k < parts.size(); ++k) {
    if (k > 0) out += " = ";
    out += parts[k];
  }
  out += layout.line_close;
  return out;
}

std::string broken_equation(const Derivation& d, const Step& s, const EquationLayout& layout) {
  // Written once, straight into the string returned, and measured there, each character
  // once; one too wide is set again over aligned lines from the same text.
  thread_local EquationTerms terms;  // kept from one equation to the next, so not made again
  thread_local std::vector<double> term_widths;
  terms.symbolic.clear();
  terms.substituted.clear();
  std::string out;
  out.reserve(256);
  out += layout.line_open;
  const EquationSpans spans = append_equation_latex(out, d, s, &terms);
  std::string_view parts[4];
  const auto n = static_cast<size_t>(spans.count);
  for (size_t k = 0; k < n; ++k) parts[k] = spans.part(out, static_cast<int>(k));
  const Measured m = measure_parts(parts, n, {spans.form(out, 0), &terms.symbolic},
                                   {spans.form(out, 1), &terms.substituted}, term_widths);
  if (!fits_one_line(m, n, layout.width)) return aligned_equation(m, n, layout);
  out += layout.line_close;
  return out;
}

std::string latex_pictures(const Pictures& pics, const std::vector<std::string>& paths, int decimals) {
  std::string columns, images, labels;
  for (size_t k = 0; k < pics.pictures.size(); ++k) {
    const std::string& path = paths.at(k);
    for (unsigned char c : path) {
      if (!std::isalnum(c) && c != '/' && c != '.' && c != '-' && c != '_' && c != '+') {
        throw InputError(
            path, "",
            "LaTeX cannot include a picture whose path has this character; give --pictures a plain folder name");
      }
    }
    columns += "c";
    images += (k ? " & " : "") + std::string("\\includegraphics[width=0.3\\linewidth]{") + path + "}";
    labels += (k ? " & " : "") + latex_escape_text(technique_info(pics.pictures[k].technique).words);
  }
  return "\\begin{center}\n\\begin{tabular}{@{}" + columns + "@{}}\n" + images + " \\\\\n" + labels +
         "\n\\end{tabular}\n\n\\smallskip\n\\textit{" + latex_escape_text(picture_caption(pics, decimals)) +
         "}\n\\end{center}";
}

std::string latex_no_pictures(const std::string& why) {
  return "\\begin{center}\n\\textit{" + latex_escape_text(no_pictures_note(why)) + "}\n\\end{center}";
}

TextFormat latex_format() { return TextFormat{append_latex_escaped, append_dollar_math, latex_equation}; }

DocumentText render_latex(const std::vector<DocumentProblem>& problems, const DocumentOptions& o, bool fragment,
                          const std::optional<std::string>& template_path) {
  // \includegraphics for the pictures, when a problem has them.
  const bool graphicx =
      std::any_of(problems.begin(), problems.end(), [](const DocumentProblem& p) { return !p.pictures.empty(); });
  DocumentText out;
  out.format = TableFormat::Latex;
  auto writer = latex_writer(o, problems.size(), fragment, graphicx, template_path, out.sink());
  for (const auto& p : problems) writer->add(p);
  writer->finish();
  return out;
}

}  // namespace shadestep
