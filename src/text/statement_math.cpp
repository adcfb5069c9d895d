#include "text/statement_math.h"

#include <fmt/format.h>

#include <cctype>

#include "text/quote.h"

namespace shadestep {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Where the math opened by the "$" at s[open] closes, or npos when that "$" is a dollar.
size_t closing(std::string_view s, size_t open) {
  if (open + 1 >= s.size() || is_space(s[open + 1]) || s[open + 1] == '$') return std::string_view::npos;
  for (size_t j = open + 1; j < s.size(); ++j) {
    if (s[j] == '\\') {
      ++j;  // "\$" and the like belong to the math
      continue;
    }
    if (s[j] != '$') continue;
    if (is_space(s[j - 1]) || (j + 1 < s.size() && is_digit(s[j + 1]))) return std::string_view::npos;
    return j;
  }
  return std::string_view::npos;
}

// Calls text(run) and math(span) for the statement's pieces, in order; "\$" in the text is
// a run of its own, "$".
template <class Text, class Math>
void split(std::string_view s, Text text, Math math) {
  if (s.find('$') == std::string_view::npos) {  // most statements: no math, no \$
    text(s);
    return;
  }
  size_t from = 0;  // the start of the text not yet given
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '$') {
      text(s.substr(from, i - from));
      from = i + 1;  // the "$" starts the next run, as a dollar
      ++i;
      continue;
    }
    if (s[i] != '$') continue;
    const size_t close = closing(s, i);
    if (close == std::string_view::npos) continue;
    text(s.substr(from, i - from));
    math(s.substr(i + 1, close - i - 1));
    from = close + 1;
    i = close;
  }
  text(s.substr(from));
}

// A command the math may use, and how many brace arguments it takes.
struct MathCommand {
  std::string_view name;
  int args;
};
constexpr MathCommand kMathCommands[] = {
    {"alpha", 0}, {"beta", 0},   {"gamma", 0},      {"delta", 0},    {"epsilon", 0}, {"varepsilon", 0}, {"zeta", 0},
    {"eta", 0},   {"theta", 0},  {"vartheta", 0},   {"iota", 0},     {"kappa", 0},   {"lambda", 0},     {"mu", 0},
    {"nu", 0},    {"xi", 0},     {"pi", 0},         {"rho", 0},      {"sigma", 0},   {"tau", 0},        {"upsilon", 0},
    {"phi", 0},   {"varphi", 0}, {"chi", 0},        {"psi", 0},      {"omega", 0},   {"Gamma", 0},      {"Delta", 0},
    {"Theta", 0}, {"Lambda", 0}, {"Xi", 0},         {"Pi", 0},       {"Sigma", 0},   {"Phi", 0},        {"Psi", 0},
    {"Omega", 0}, {"cdot", 0},   {"times", 0},      {"div", 0},      {"pm", 0},      {"mp", 0},         {"le", 0},
    {"leq", 0},   {"ge", 0},     {"geq", 0},        {"ne", 0},       {"neq", 0},     {"approx", 0},     {"equiv", 0},
    {"sim", 0},   {"propto", 0}, {"infty", 0},      {"partial", 0},  {"nabla", 0},   {"circ", 0},       {"ldots", 0},
    {"cdots", 0}, {"to", 0},     {"rightarrow", 0}, {"in", 0},       {"sum", 0},     {"quad", 0},       {"qquad", 0},
    {"sin", 0},   {"cos", 0},    {"tan", 0},        {"arccos", 0},   {"arcsin", 0},  {"arctan", 0},     {"exp", 0},
    {"log", 0},   {"ln", 0},     {"min", 0},        {"max", 0},      {"hat", 1},     {"vec", 1},        {"bar", 1},
    {"tilde", 1}, {"mathbf", 1}, {"mathrm", 1},     {"overline", 1}, {"sqrt", 1},    {"frac", 2},       {"dfrac", 2},
};
// \left and \right take a delimiter instead: one of these, or \{ \} \|.
constexpr std::string_view kDelimiters = "()[]|./";
// What may follow a backslash as a symbol of its own.
constexpr std::string_view kControlSymbols = ",;! {}|$%&#_";
// The characters the math may hold as they are, besides letters, digits and spaces.
constexpr std::string_view kPlain = "+-=(),./'|!:;<>*[]";

// Reads one span and says what stops it from being typeset, if anything.
class MathCheck {
 public:
  explicit MathCheck(std::string_view s) : s_(s) {}

  std::string error() {
    list('\0', 0);
    if (error_.empty() && i_ < s_.size()) error_ = "a } that closes no {";
    return error_;
  }

 private:
  static constexpr int kMaxDepth = 16;

  bool fail(std::string why) {
    if (error_.empty()) error_ = std::move(why);
    return false;
  }
  void skip_spaces() {
    while (i_ < s_.size() && is_space(s_[i_])) ++i_;
  }
  // A command's name after its backslash, i_ past it; "" for a control symbol.
  std::string_view name() {
    const size_t from = i_;
    while (i_ < s_.size() && is_letter(s_[i_])) ++i_;
    return s_.substr(from, i_ - from);
  }

  // Atoms up to `stop` ('}' or ']' of an optional argument, '\0' for the end), which is left for the caller.
  bool list(char stop, int depth) {
    if (depth > kMaxDepth) return fail("its braces nest deeper than 16");
    bool sup = false, sub = false;  // the atom just read has a superscript, a subscript
    int lefts = 0;                  // \left not yet closed in this group
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if ((stop != '\0' && c == stop) || c == '}') break;
      if (is_space(c)) {
        ++i_;
        continue;
      }
      if (c == '^' || c == '_' || c == '\'') {
        bool& has = c == '_' ? sub : sup;
        if (has) return fail(c == '_' ? "a double subscript" : "a double superscript");
        ++i_;
        if (c == '\'') continue;  // a prime, which a later ^ may still follow: x'^2
        has = true;
        if (!argument(depth, c == '^' ? "^ with nothing to raise" : "_ with nothing to lower")) return false;
        continue;
      }
      sup = sub = false;  // a new atom
      if (c == '\\') {
        ++i_;
        const std::string_view n = name();
        if (n == "left" || n == "right") {
          if (n == "left")
            ++lefts;
          else if (--lefts < 0)
            return fail("a \\right with no \\left before it");
          if (!delimiter(n)) return false;
          continue;
        }
        if (!command(n, depth)) return false;
        continue;
      }
      if (!atom(depth)) return false;
    }
    if (lefts > 0) return fail("a \\left with no \\right after it");
    return true;
  }

  // A command (its name read) with its arguments.
  bool command(std::string_view n, int depth) {
    if (n.empty()) {
      if (i_ >= s_.size() || kControlSymbols.find(s_[i_]) == std::string_view::npos) {
        return fail(i_ >= s_.size() ? "a \\ at its end" : fmt::format("\\{}, which is not in the list", s_[i_]));
      }
      ++i_;
      return true;
    }
    for (const MathCommand& m : kMathCommands) {
      if (m.name != n) continue;
      if (n == "sqrt") {
        skip_spaces();
        if (i_ < s_.size() && s_[i_] == '[') {  // \sqrt[3]{x}
          ++i_;
          if (!list(']', depth + 1)) return false;
          if (i_ >= s_.size() || s_[i_] != ']') return fail("a \\sqrt[ with no ]");
          ++i_;
        }
      }
      for (int a = 0; a < m.args; ++a) {
        if (!argument(depth, fmt::format("\\{} without its argument", n))) return false;
      }
      return true;
    }
    return fail(fmt::format("\\{}, which is not in the list", n));
  }

  bool delimiter(std::string_view n) {
    skip_spaces();
    if (i_ < s_.size() && kDelimiters.find(s_[i_]) != std::string_view::npos) {
      ++i_;
      return true;
    }
    if (i_ + 1 < s_.size() && s_[i_] == '\\' && (s_[i_ + 1] == '{' || s_[i_ + 1] == '}' || s_[i_ + 1] == '|')) {
      i_ += 2;
      return true;
    }
    return fail(fmt::format("\\{} without a delimiter such as ( or \\{{", n));
  }

  // What ^, _ or a command takes: a group, a character, or a command of no arguments.
  bool argument(int depth, const std::string& missing) {
    skip_spaces();
    if (i_ >= s_.size()) return fail(missing);
    const char c = s_[i_];
    if (c == '}' || c == ']' || c == '^' || c == '_' || c == '\'') return fail(missing);
    if (c == '\\') {
      ++i_;
      const std::string_view n = name();
      for (const MathCommand& m : kMathCommands) {
        if (m.name == n && m.args > 0) return fail(missing + " in braces");
      }
      if (n == "left" || n == "right") return fail(missing + " in braces");
      return command(n, depth);
    }
    return atom(depth);
  }

  // A group or a single character.
  bool atom(int depth) {
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      if (!list('\0', depth + 1)) return false;
      if (i_ >= s_.size()) return fail("a { that no } closes");
      ++i_;  // the }
      return true;
    }
    if (is_letter(c) || is_digit(c) || kPlain.find(c) != std::string_view::npos) {
      ++i_;
      return true;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    return fail(u >= 0x80  ? "a character other than ASCII (write Greek letters as \\alpha, …)"
                : u < 0x20 ? "a control character"
                           : fmt::format("{}, which is not in the list", c));
  }

  std::string_view s_;
  size_t i_ = 0;
  std::string error_;
};

}  // namespace

void append_statement(std::string& out, std::string_view statement, AppendText append_text, AppendText append_math) {
  split(
      statement,
      [&](std::string_view run) {
        if (!run.empty()) append_text(out, run);
      },
      [&](std::string_view span) { append_math(out, span); });
}

std::string statement_math_error(std::string_view statement) {
  std::string error;
  split(
      statement, [](std::string_view) {},
      [&](std::string_view span) {
        if (!error.empty()) return;
        const std::string why = MathCheck(span).error();
        if (!why.empty()) {
          error = fmt::format(
              "the math {} has {}; a statement's math may use letters, digits, + - = ( ) [ ] , . / "
              "' | ! : ; < > * ^ _ {{ }}, \\frac, \\sqrt, \\hat, \\mathbf, \\left … \\right, Greek "
              "letters and the symbols the README lists",
              quote("$" + std::string(span) + "$"), why);
        }
      });
  return error;
}

}  // namespace shadestep
