#include "problem/exact_number.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "problem/suggest.h"
#include "text/numbers.h"
#include "text/utf8.h"

namespace shadestep {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// A piece of the text in double quotes, with quotes, backslashes, control characters and
// bytes that are not UTF-8 escaped, so that an error message stays one line of UTF-8.
std::string quote_piece(std::string_view piece) {
  std::string out = "\"";
  for (size_t i = 0; i < piece.size();) {
    const char c = piece[i];
    const size_t n = utf8_char_length(piece, i);
    if (c == '"' || c == '\\') {
      out += '\\', out += c;
    } else if (n == 0 || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02X}", static_cast<unsigned char>(c));  // as text/quote.h writes it
    } else {
      out += piece.substr(i, n);
      i += n;
      continue;
    }
    ++i;
  }
  return out + "\"";
}

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> names{"sqrt", "sin", "cos", "tan"};
  return names;
}
const std::vector<std::string>& constant_names() {
  static const std::vector<std::string> names{"pi"};
  return names;
}

// sin and cos of an angle in degrees, exact at the multiples of 30° and 45° of a lecturer's
// table: cos 60° is 0.5, where cos(π/3) in doubles is 0.5000000000000001, and cos 90° is 0.
struct SinCos {
  double sin, cos;
};
SinCos sin_cos_degrees(double degrees) {
  // Reduce exactly: fmod is exact, and x = r − 90q loses nothing because r and 90q are
  // within a factor of two of each other (Sterbenz). Then x lies in [−45°, 45°].
  const double r = std::fmod(degrees, 360.0);
  const double q = std::round(r / 90.0);
  const double x = r - 90.0 * q;
  SinCos t;
  if (x == 0) {
    t = {0.0, 1.0};
  } else if (std::fabs(x) == 30) {
    t = {std::copysign(0.5, x), std::sqrt(3.0) / 2};  // both correctly rounded
  } else if (std::fabs(x) == 45) {
    t = {std::copysign(std::sqrt(0.5), x), std::sqrt(0.5)};
  } else {
    const double radians = x * (std::numbers::pi / 180);
    t = {std::sin(radians), std::cos(radians)};
  }
  // Turn by the quarter turns q; adding 0.0 makes a −0 from the sign flips +0.
  switch ((static_cast<int>(q) % 4 + 4) % 4) {
    case 1:
      return {t.cos + 0.0, -t.sin + 0.0};
    case 2:
      return {-t.sin + 0.0, -t.cos + 0.0};
    case 3:
      return {-t.cos + 0.0, t.sin + 0.0};
    default:
      return t;
  }
}

// ---- the syntax tree ----------------------------------------------------------------------

enum class NodeKind : unsigned char {
  Number,  // a literal, as written
  Pi,
  Group,  // brackets the lecturer wrote around a
  Sqrt,   // functions of a
  Sin,
  Cos,
  Tan,
  Negate,  // signs before a
  Plus,
  Add,  // a and b with an operator
  Subtract,
  Multiply,
  Divide,
  Power,
};

struct SyntaxNode {
  NodeKind kind;
  size_t position;        // byte offset of the token that made it, for errors
  std::string_view text;  // Number: the literal as written
  int a = -1, b = -1;     // operands; only a for a bracket, a function or a sign
};

bool is_trig(NodeKind k) { return k == NodeKind::Sin || k == NodeKind::Cos || k == NodeKind::Tan; }
bool is_sign(NodeKind k) { return k == NodeKind::Negate || k == NodeKind::Plus; }

std::optional<NodeKind> function_named(std::string_view name) {
  if (name == "sqrt") return NodeKind::Sqrt;
  if (name == "sin") return NodeKind::Sin;
  if (name == "cos") return NodeKind::Cos;
  if (name == "tan") return NodeKind::Tan;
  return std::nullopt;
}

// ---- parsing ----------------------------------------------------------------------------

enum class Token : unsigned char { End, Number, Name, Degree, Symbol, Other };

struct Lexeme {
  Token kind;
  size_t begin;           // byte offset
  std::string_view text;  // "" at the end
};

// Recursive descent over the grammar in exact_number.h, one token of lookahead.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) { advance(); }

  // The whole text as one expression; its root is the last node.
  std::vector<SyntaxNode> parse() {
    if (token_.kind == Token::End) throw ExpressionError(0, "empty expression");
    sum();
    if (token_.kind == Token::End) return std::move(nodes_);
    if (at(')')) throw ExpressionError(token_.begin, "unmatched \")\" at " + column(token_.begin));
    fail_expected("an operator", true);
  }

 private:
  // One level deeper into brackets, signs or exponents: too deep is an error, not a stack
  // overflow.
  class Nest {
   public:
    Nest(Parser& p, size_t position) : p_(p) {
      if (++p_.depth_ > kMaxExpressionDepth) {
        throw ExpressionError(
            position, fmt::format("nested more than {} levels deep at {}", kMaxExpressionDepth, p_.column(position)));
      }
    }
    ~Nest() { --p_.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser& p_;
  };

  int add(SyntaxNode node) {
    nodes_.push_back(node);
    return static_cast<int>(nodes_.size()) - 1;
  }

  bool at(char symbol) const { return token_.kind == Token::Symbol && token_.text[0] == symbol; }

  // The 1-based character at a byte offset, as a reader counts.
  std::string column(size_t offset) const {
    size_t n = 1;
    for (size_t i = 0; i < offset; ++i) n += !is_continuation(text_[i]);
    return "character " + std::to_string(n);
  }

  // "expected WHAT at character 4, got "x"" or "expected WHAT at the end", with a hint for the usual slips.
  [[noreturn]] void fail_expected(std::string_view what, bool after_operand) const {
    if (token_.kind == Token::End) {
      throw ExpressionError(token_.begin, fmt::format("expected {} at the end", what));
    }
    std::string message =
        fmt::format("expected {} at {}, got {}", what, column(token_.begin), quote_piece(token_.text));
    if (token_.kind == Token::Degree) {
      message += " (an angle in degrees goes inside sin, cos or tan)";
    } else if (after_operand && (token_.kind == Token::Number || token_.kind == Token::Name || at('('))) {
      message += " (write \"*\" for a product)";
    }
    throw ExpressionError(token_.begin, message);
  }

  void advance() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    const size_t begin = pos_;
    if (begin == text_.size()) {
      token_ = {Token::End, begin, {}};
      return;
    }
    const std::string_view rest = text_.substr(begin);
    if (is_digit(rest[0]) || (rest[0] == '.' && rest.size() > 1 && is_digit(rest[1]))) {
      lex_number();
      return;
    }
    Token kind = Token::Other;
    size_t length = std::max<size_t>(1, utf8_char_length(rest, 0));
    if (is_letter(rest[0])) {
      length = 1;
      while (length < rest.size() && (is_letter(rest[length]) || is_digit(rest[length]))) ++length;
      kind = rest.substr(0, length) == "deg" ? Token::Degree : Token::Name;
    } else if (rest.starts_with("π")) {
      kind = Token::Name;
    } else if (rest.starts_with("°")) {
      kind = Token::Degree;
    } else if (std::string_view("+-*/^()").find(rest[0]) != std::string_view::npos) {
      kind = Token::Symbol;
    }
    pos_ = begin + length;
    token_ = {kind, begin, rest.substr(0, length)};
  }

  // 2, 0.5, .5, 3. and 1e-3; straight after the digits may come deg or a name (60deg, 2pi,
  // which the parser then rejects for want of a "*"), but no other letters: not 0x10, not 2e.
  void lex_number() {
    const size_t begin = pos_;
    size_t i = begin;
    auto digits = [&] {
      while (i < text_.size() && is_digit(text_[i])) ++i;
    };
    digits();
    if (i < text_.size() && text_[i] == '.') ++i, digits();
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
      if (j < text_.size() && is_digit(text_[j])) i = j, digits();
    }
    if (i < text_.size() && is_letter(text_[i])) {
      size_t j = i;
      while (j < text_.size() && (is_letter(text_[j]) || is_digit(text_[j]))) ++j;
      const std::string_view word = text_.substr(i, j - i);
      if (word != "deg" && word != "pi" && !function_named(word)) {
        throw ExpressionError(begin, fmt::format("expected a decimal number at {}, got {}", column(begin),
                                                 quote_piece(text_.substr(begin, j - begin))));
      }
    }
    pos_ = i;
    token_ = {Token::Number, begin, text_.substr(begin, i - begin)};
  }

  // sum := product (('+' | '-') product)*
  int sum() {
    int left = product();
    while (at('+') || at('-')) {
      const NodeKind kind = at('+') ? NodeKind::Add : NodeKind::Subtract;
      const size_t position = token_.begin;
      advance();
      const int right = product();
      left = add({kind, position, {}, left, right});
    }
    return left;
  }

  // product := signed (('*' | '/') signed)*
  int product() {
    int left = signed_term();
    while (at('*') || at('/')) {
      const NodeKind kind = at('*') ? NodeKind::Multiply : NodeKind::Divide;
      const size_t position = token_.begin;
      advance();
      const int right = signed_term();
      left = add({kind, position, {}, left, right});
    }
    return left;
  }

  // signed := ('+' | '-') signed | power
  int signed_term() {
    if (!at('+') && !at('-')) return power();
    const NodeKind kind = at('-') ? NodeKind::Negate : NodeKind::Plus;
    const size_t position = token_.begin;
    Nest nest(*this, position);
    advance();
    const int operand = signed_term();
    return add({kind, position, {}, operand});
  }

  // power := atom ('^' signed)?, so the exponent may have a sign and groups to the right.
  int power() {
    const int base = atom();
    if (!at('^')) return base;
    const size_t position = token_.begin;
    Nest nest(*this, position);
    advance();
    const int exponent = signed_term();
    return add({NodeKind::Power, position, {}, base, exponent});
  }

  int atom() {
    const Lexeme t = token_;
    if (t.kind == Token::Number) {
      advance();
      return add({NodeKind::Number, t.begin, t.text});
    }
    if (t.kind == Token::Name) return named();
    if (at('(')) {
      Nest nest(*this, t.begin);
      advance();
      const int inner = sum();
      close(t.begin, false);
      return add({NodeKind::Group, t.begin, {}, inner});
    }
    fail_expected("a number or \"(\"", false);
  }

  // pi, or a function applied to a bracketed argument.
  int named() {
    const Lexeme name = token_;
    advance();
    if (name.text == "pi" || name.text == "π") return add({NodeKind::Pi, name.begin, {}});
    const std::optional<NodeKind> function = function_named(name.text);
    if (!function) {
      // Followed by a bracket it was meant as a function, else as a constant.
      const auto& candidates = at('(') ? function_names() : constant_names();
      throw ExpressionError(
          name.begin, fmt::format("unknown name {}{}", quote_piece(name.text), did_you_mean(name.text, candidates)));
    }
    if (!at('(')) fail_expected(fmt::format("\"(\" after \"{}\"", name.text), false);
    const size_t open = token_.begin;
    Nest nest(*this, open);
    advance();
    const int argument = sum();
    const bool degrees = token_.kind == Token::Degree && is_trig(*function);
    if (degrees) advance();
    close(open, degrees);
    return add({*function, name.begin, {}, argument});
  }

  // The ")" that closes the "(" at byte offset open.
  void close(size_t open, bool after_degrees) {
    if (at(')')) {
      advance();
      return;
    }
    if (token_.kind == Token::End) {
      throw ExpressionError(token_.begin, "expected \")\" at the end, to close the \"(\" at " + column(open));
    }
    fail_expected(after_degrees ? "\")\"" : "an operator or \")\"", !after_degrees);
  }

  std::string_view text_;
  size_t pos_ = 0;  // just after the lookahead
  Lexeme token_{};  // the lookahead
  int depth_ = 0;
  std::vector<SyntaxNode> nodes_;
};

// ---- value and LaTeX ----------------------------------------------------------------------

// "(…)", or "\left(…\right)" around a fraction so the brackets grow to its height.
std::string bracket(const std::string& latex) {
  return latex.find("\\frac") != std::string::npos ? "\\left(" + latex + "\\right)" : "(" + latex + ")";
}

// A term after an operator: one that starts with its own sign is bracketed, 1 - (-2).
std::string after_operator(const std::string& latex) {
  return !latex.empty() && (latex[0] == '-' || latex[0] == '+') ? bracket(latex) : latex;
}

// A decimal as written, but with its leading zero (.5 is 0.5) and exponent typeset:
// 1e-3 is 10^{-3}, 2.5e3 is 2.5 \times 10^{3}.
std::string number_latex(std::string_view text) {
  const size_t e = text.find_first_of("eE");
  std::string mantissa(text.substr(0, e));
  if (mantissa.front() == '.') mantissa.insert(0, "0");
  if (mantissa.back() == '.') mantissa.pop_back();
  if (e == std::string_view::npos) return mantissa;
  std::string_view exponent = text.substr(e + 1);
  if (exponent.front() == '+') exponent.remove_prefix(1);
  const std::string power = "10^{" + std::string(exponent) + "}";
  return mantissa == "1" ? power : mantissa + " \\times " + power;
}

class Tree {
 public:
  explicit Tree(std::vector<SyntaxNode> nodes) : nodes_(std::move(nodes)) {}
  int root() const { return static_cast<int>(nodes_.size()) - 1; }

  double value(int id) const {
    const SyntaxNode& n = nodes_[id];
    const double v = compute(n);
    if (!std::isfinite(v)) throw ExpressionError(n.position, "number too large");
    // Below the least normal double, as a literal "1e-400" is: digits lost, or all of them
    // (1e-300*1e-300 rounds to 0).
    if (v != 0 && std::fabs(v) < std::numeric_limits<double>::min())
      throw ExpressionError(n.position, "number too small");
    return v;
  }

  std::string latex(int id) const {
    const SyntaxNode& n = nodes_[id];
    switch (n.kind) {
      case NodeKind::Number:
        return number_latex(n.text);
      case NodeKind::Pi:
        return "\\pi";
      case NodeKind::Group:
        return bracket(latex(n.a));
      case NodeKind::Sqrt:
        return "\\sqrt{" + latex(unbracketed(n.a)) + "}";
      case NodeKind::Sin:
      case NodeKind::Cos:
      case NodeKind::Tan:
        return trig_latex(n, "");
      case NodeKind::Negate:
        return "-" + after_operator(latex(n.a));
      case NodeKind::Plus:
        return "+" + after_operator(latex(n.a));
      case NodeKind::Add:
        return latex(n.a) + " + " + after_operator(latex(n.b));
      case NodeKind::Subtract:
        return latex(n.a) + " - " + after_operator(latex(n.b));
      case NodeKind::Multiply: {
        const std::string right = after_operator(latex(n.b));
        // 2\pi, 2\sqrt{3}, 2(1 + 3) side by side; 2 \cdot 3, and after a cosine, with a dot.
        const bool side_by_side = !ends_with_trig(n.a) && starts_like_a_letter(n.b);
        return latex(n.a) + (side_by_side ? "" : " \\cdot ") + right;
      }
      case NodeKind::Divide: {
        // The bar groups, so brackets written around either side go; a sign of the
        // numerator goes in front: -sqrt(2)/2 is -\frac{\sqrt{2}}{2}.
        int top = unbracketed(n.a);
        std::string sign;
        if (is_sign(nodes_[top].kind)) {
          sign = nodes_[top].kind == NodeKind::Negate ? "-" : "+";
          top = unbracketed(nodes_[top].a);
        }
        return sign + "\\frac{" + latex(top) + "}{" + latex(unbracketed(n.b)) + "}";
      }
      case NodeKind::Power: {
        const std::string superscript = "^{" + latex(unbracketed(n.b)) + "}";
        const SyntaxNode& base = nodes_[n.a];
        if (is_trig(base.kind)) return trig_latex(base, superscript);  // \cos^{2} 60^\circ
        // 10^{3} is a power already: (10^{3})^{2}, never a double superscript.
        const bool scientific =
            base.kind == NodeKind::Number && base.text.find_first_of("eE") != std::string_view::npos;
        return (scientific ? bracket(latex(n.a)) : latex(n.a)) + superscript;
      }
    }
    return {};
  }

 private:
  double compute(const SyntaxNode& n) const {
    switch (n.kind) {
      case NodeKind::Number: {
        double x = 0;
        if (!read_decimal(n.text, x)) {
          throw ExpressionError(n.position, quote_piece(n.text) + " is out of range");
        }
        return x;
      }
      case NodeKind::Pi:
        return std::numbers::pi;
      case NodeKind::Group:
      case NodeKind::Plus:
        return value(n.a);
      case NodeKind::Negate:
        return -value(n.a);
      case NodeKind::Sqrt: {
        const double x = value(n.a);
        if (x < 0) throw ExpressionError(n.position, "sqrt of a negative number");
        return std::sqrt(x);
      }
      case NodeKind::Sin:
        return sin_cos_degrees(value(n.a)).sin;
      case NodeKind::Cos:
        return sin_cos_degrees(value(n.a)).cos;
      case NodeKind::Tan: {
        const double degrees = value(n.a);
        const SinCos t = sin_cos_degrees(degrees);
        if (t.cos == 0) throw ExpressionError(n.position, fmt::format("tan is infinite at {}°", degrees));
        return t.sin / t.cos;  // exactly ±1 at 45° + k·90°, where |sin| and |cos| are one double
      }
      case NodeKind::Add:
        return value(n.a) + value(n.b);
      case NodeKind::Subtract:
        return value(n.a) - value(n.b);
      case NodeKind::Multiply: {
        const double a = value(n.a), b = value(n.b);
        return nonzero(n, a != 0 && b != 0, a * b);
      }
      case NodeKind::Divide: {
        const double top = value(n.a), bottom = value(n.b);
        if (bottom == 0) throw ExpressionError(n.position, "division by zero");
        return nonzero(n, top != 0, top / bottom);
      }
      case NodeKind::Power: {
        const double base = value(n.a), exponent = value(n.b);
        if (base == 0 && exponent < 0) throw ExpressionError(n.position, "division by zero");
        if (base == 0 && exponent == 0) throw ExpressionError(n.position, "0^0 is undefined");
        if (base < 0 && exponent != std::trunc(exponent)) {
          throw ExpressionError(n.position, "a negative number to a fractional power");
        }
        return nonzero(n, base != 0, std::pow(base, exponent));
      }
    }
    return 0;
  }

  // v, the result of a product, quotient or power that cannot be 0 when `nonzero`: a 0 there
  // is an underflow, all digits lost.
  static double nonzero(const SyntaxNode& n, bool nonzero, double v) {
    if (nonzero && v == 0) throw ExpressionError(n.position, "number too small");
    return v;
  }

  // The node inside any brackets the lecturer wrote around it.
  int unbracketed(int id) const {
    while (nodes_[id].kind == NodeKind::Group) id = nodes_[id].a;
    return id;
  }

  // A number as a plain literal or pi: \cos 60^\circ needs no brackets.
  bool is_atomic(int id) const {
    const SyntaxNode& n = nodes_[id];
    return n.kind == NodeKind::Pi ||
           (n.kind == NodeKind::Number && n.text.find_first_of("eE") == std::string_view::npos);
  }

  // \cos 60^\circ, \sin(-30^\circ), \cos(30 + 30)^\circ; power goes on the name: \cos^{2}.
  std::string trig_latex(const SyntaxNode& n, const std::string& power) const {
    const std::string name = std::string(n.kind == NodeKind::Sin   ? "\\sin"
                                         : n.kind == NodeKind::Cos ? "\\cos"
                                                                   : "\\tan") +
                             power;
    const int angle = unbracketed(n.a);
    if (is_atomic(angle)) return name + " " + latex(angle) + "^\\circ";
    const SyntaxNode& a = nodes_[angle];
    if (is_sign(a.kind) && is_atomic(a.a)) {
      return name + "(" + (a.kind == NodeKind::Negate ? "-" : "+") + latex(a.a) + "^\\circ)";
    }
    return name + bracket(latex(angle)) + "^\\circ";
  }

  // Whether the LaTeX starts with a letter or a bracket, so that a factor before it can
  // stand beside it without a dot (2\pi, 2(1 + 3)); a digit would run into the factor.
  bool starts_like_a_letter(int id) const {
    const SyntaxNode& n = nodes_[id];
    if (n.kind == NodeKind::Power) return starts_like_a_letter(n.a);
    return n.kind == NodeKind::Pi || n.kind == NodeKind::Sqrt || n.kind == NodeKind::Group || is_trig(n.kind);
  }

  // Whether the LaTeX ends with a cosine's angle, which a factor after it would seem to join.
  bool ends_with_trig(int id) const {
    const SyntaxNode& n = nodes_[id];
    if (is_trig(n.kind)) return true;
    if (n.kind == NodeKind::Power) return is_trig(nodes_[n.a].kind);
    if (is_sign(n.kind)) return ends_with_trig(n.a);
    if (n.kind == NodeKind::Multiply) return ends_with_trig(n.b);
    return false;
  }

  std::vector<SyntaxNode> nodes_;
};

}  // namespace

ExactNumber parse_exact_number(std::string_view text) {
  size_t characters = 0, too_far = 0;  // too_far: where the first character over the limit starts
  for (size_t i = 0; i < text.size(); ++i) {
    if (is_continuation(text[i])) continue;
    if (++characters == kMaxExpressionLength + 1) too_far = i;
  }
  if (characters > kMaxExpressionLength) {
    throw ExpressionError(too_far,
                          fmt::format("expected at most {} characters, got {}", kMaxExpressionLength, characters));
  }
  const Tree tree(Parser(text).parse());
  // + 0.0: a -0 from a written "-0" is plain 0.
  return {tree.value(tree.root()) + 0.0, tree.latex(tree.root())};
}

bool is_plain_decimal(std::string_view text) {
  size_t i = 0;
  auto skip_space = [&] {
    while (i < text.size() && is_space(text[i])) ++i;
  };
  auto digits = [&] {
    const size_t start = i;
    while (i < text.size() && is_digit(text[i])) ++i;
    return i - start;
  };
  skip_space();
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  size_t count = digits();
  if (i < text.size() && text[i] == '.') ++i, count += digits();
  skip_space();
  return count > 0 && i == text.size();
}

}  // namespace shadestep
