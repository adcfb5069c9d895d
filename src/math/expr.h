// Expression trees: a step's formula, evaluated for its value (or over intervals, for the
// range rounding can reach) and printed in symbols or with the numbers put in. Leaves are
// quantities (given data or earlier steps), named by their index in a derivation.
//
// The nodes of every formula of a derivation live in one ExprPool, children by index, so
// that building a formula allocates nothing per node once the pool has grown.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "math/value.h"

namespace shadestep {

// A node of an ExprPool: a handle, not a number, so that it cannot be mixed up with a
// QuantityId (the pool turns it into an index with index_of()).
enum class ExprId : std::uint32_t {};
using QuantityId = std::uint32_t;  // a quantity of a derivation
// A quantity that may be absent (a light at infinity has no position): std::nullopt is the one
// "none", in derive/ and check/ alike, since every QuantityId, 0 included, is a quantity.
using MaybeQuantity = std::optional<QuantityId>;

// The position of e in its pool's node list.
constexpr std::uint32_t index_of(ExprId e) { return static_cast<std::uint32_t>(e); }

enum class Op : unsigned char {
  Ref,       // a named quantity
  Const,     // a literal number in the formula, such as the 2 of 2(N·L)N
  Add,       // args[0] + args[1] + …; a number beside a colour applies to every channel
  Sub,       // args[0] − args[1]
  Mul,       // args[0] args[1] …: numbers, one vector, or colours channel by channel
  Div,       // args[0] / args[1], the divisor a number
  Pow,       // args[0] ^ args[1]
  Dot,       // args[0] · args[1]
  Cross,     // args[0] × args[1]
  Length,    // |args[0]|
  Bracket,   // [args[0]]: grouping the notes write with square brackets
  Max0,      // max(0, args[0]): a specular term of a reflection pointing away from the eye is 0
  IfLit,     // args[1] where args[0] > 0, else 0: a light behind the surface adds nothing
  Min1,      // min(1, args[0]): an attenuation factor capped at 1
  AsColour,  // args[0] as a colour: a number becomes the same in every channel (a problem in colour)
};

// What a term of the illumination model is, so that a mistake can find it and a sentence
// can name it.
enum class Role : unsigned char { None, Ambient, Diffuse, Specular };

struct Node {
  Op op = Op::Const;
  Role role = Role::None;
  std::uint16_t count = 0;  // how many arguments
  std::uint32_t first = 0;  // where they start in the pool's argument list
  QuantityId ref = 0;       // Op::Ref: the quantity
  double constant = 0;      // Op::Const
};

class ExprPool {
 public:
  const Node& node(ExprId e) const { return nodes_[index_of(e)]; }
  ExprId arg(ExprId e, size_t i) const { return args_[nodes_[index_of(e)].first + i]; }
  size_t size() const { return nodes_.size(); }
  // Room for this many nodes and arguments before the pool grows again.
  void reserve(size_t nodes, size_t args) {
    nodes_.reserve(nodes);
    args_.reserve(args);
  }

  ExprId ref(QuantityId q);
  ExprId num(double c);
  ExprId add(std::initializer_list<ExprId> terms) { return add(terms.begin(), terms.size()); }
  ExprId add(const std::vector<ExprId>& terms) { return add(terms.data(), terms.size()); }
  ExprId sub(ExprId a, ExprId b) { return make(Op::Sub, {a, b}); }
  ExprId mul(std::initializer_list<ExprId> factors) { return make(Op::Mul, factors.begin(), factors.size()); }
  ExprId mul(const std::vector<ExprId>& factors) { return make(Op::Mul, factors.data(), factors.size()); }
  ExprId div(ExprId a, ExprId b) { return make(Op::Div, {a, b}); }
  ExprId pow(ExprId base, ExprId exponent) { return make(Op::Pow, {base, exponent}); }
  ExprId dot(ExprId a, ExprId b) { return make(Op::Dot, {a, b}); }
  ExprId cross(ExprId a, ExprId b) { return make(Op::Cross, {a, b}); }
  ExprId length(ExprId a) { return make(Op::Length, {a}); }
  ExprId bracket(ExprId a) { return make(Op::Bracket, {a}); }
  ExprId max0(ExprId a) { return make(Op::Max0, {a}); }
  ExprId if_lit(ExprId cosine, ExprId term) { return make(Op::IfLit, {cosine, term}); }
  ExprId min1(ExprId a) { return make(Op::Min1, {a}); }
  ExprId as_colour(ExprId a) { return make(Op::AsColour, {a}); }
  // The unit vector along a: a/|a|.
  ExprId unit(ExprId a) { return div(a, length(a)); }
  // The same node with args replaced (a rewrite), and the node e tagged with a role.
  ExprId rebuild(ExprId e, const std::vector<ExprId>& args);
  ExprId with_role(ExprId e, Role role);

 private:
  ExprId add(const ExprId* terms, size_t n) { return n == 1 ? terms[0] : make(Op::Add, terms, n); }
  ExprId make(Op op, std::initializer_list<ExprId> args) { return make(op, args.begin(), args.size()); }
  ExprId make(Op op, const ExprId* args, size_t n);

  std::vector<Node> nodes_;
  std::vector<ExprId> args_;
};

// The quantities a formula reads, in order of first appearance.
std::vector<QuantityId> references(const ExprPool& pool, ExprId e);

// Evaluates e with each Ref bound by lookup(QuantityId) -> ValueT<T>. Shapes are checked:
// adding a vector to a number is a bug in the solver, not in the input (std::logic_error).
template <class T, class Lookup>
ValueT<T> evaluate(const ExprPool& pool, ExprId e, const Lookup& lookup);

// The same, with each node's value passed through after(node, value) before it is used: a
// student's rounding of the terms inside a formula, for the ranges rounding reaches.
template <class T, class Lookup, class After>
ValueT<T> evaluate(const ExprPool& pool, ExprId e, const Lookup& lookup, const After& after);

// Whether e's value is 0 because a clamp (Max0 of a negative number, IfLit of a light
// behind) zeroes it or a factor of it: such a term is left out when the formula is printed.
template <class Lookup>
bool clamped_to_zero(const ExprPool& pool, ExprId e, const Lookup& lookup);

// The clamps in e that zero their argument, outermost first, not looking inside one.
template <class Lookup>
void active_clamps(const ExprPool& pool, ExprId e, const Lookup& lookup, std::vector<ExprId>& out);

// How a Ref prints: its symbol, and how it prints with its number put in.
struct RefText {
  std::string symbol;                   // LaTeX, e.g. "\\hat{N}_{A}"
  bool symbol_compound;                 // the symbol is itself a product such as N·L: bracket it in products
  std::string number;                   // LaTeX of its value, e.g. "0.94" or "-0.17\\hat{i} + …"
  bool number_vector;                   // the number is a vector, written as a sum of components
  bool number_negative;                 // the number is a negative scalar
  std::vector<std::string> components;  // a vector's three components, for |v| written out
};

// What printing a formula needs to know of its quantities, by reference: a derivation
// answers from the text it made once per quantity, with no copy and no std::function per call.
class RenderLookup {
 public:
  virtual ~RenderLookup() = default;
  virtual const RefText& text(QuantityId q) const = 0;
  virtual const Value& value(QuantityId q) const = 0;  // the carried value, to see which clamps act
  // clamped_to_zero(pool, e) over value(): a formula asks it of each term of each sum, so a
  // lookup whose values never change may remember the answer.
  virtual bool zeroed(const ExprPool& pool, ExprId e) const;
};

// Each appends to out, which the caller owns and can reuse: no string is made per node.
// The formula in symbols: "I_a k_a + \\frac{I_l}{d + K}\\left[…\\right]".
void render_symbolic(const ExprPool& pool, ExprId e, const RenderLookup& lookup, std::string& out);
// The same formula with every quantity replaced by its number.
void render_substituted(const ExprPool& pool, ExprId e, const RenderLookup& lookup, std::string& out);
// Either form, as those write it, and where in out each of its top-level terms starts
// (appended to starts), so that a line too wide for the page can be broken before a sign:
// every term after the first starts with its sign (" + b", " - c"). A formula that is not a
// sum is one term, and so is a sum that its clamps leave with one term.
void render_terms(const ExprPool& pool, ExprId e, const RenderLookup& lookup, bool substituted, std::string& out,
                  std::vector<size_t>& starts);

// ---- templates ------------------------------------------------------------------------

namespace expr_detail {

[[noreturn]] inline void mismatch() { throw std::logic_error("expression shapes do not match"); }

template <class T, class Lookup, class After>
ValueT<T> evaluate_node(const ExprPool& pool, ExprId e, const Lookup& lookup, const After& after);

inline bool positive(double x) { return x > 0; }
inline bool never_positive(double x) { return x <= 0; }
inline bool positive(const Interval& x) { return x.lo > 0; }
inline bool never_positive(const Interval& x) { return x.hi <= 0; }
inline double max0(double x) { return x > 0 ? x : 0; }
inline Interval max0(const Interval& x) { return {x.lo > 0 ? x.lo : 0, x.hi > 0 ? x.hi : 0}; }
inline double min1(double x) { return x < 1 ? x : 1; }
inline Interval min1(const Interval& x) { return {x.lo < 1 ? x.lo : 1, x.hi < 1 ? x.hi : 1}; }
inline double pow_of(double a, double n) { return std::pow(a, n); }
inline Interval pow_of(const Interval& a, const Interval& n) { return pow(a, n.lo); }

// a + b or a − b, a number beside a colour applying to every channel.
template <class T>
ValueT<T> combine(ValueT<T> a, const ValueT<T>& b, bool subtract) {
  if (a.kind != b.kind) {
    if (a.kind == ValueKind::Number && b.kind == ValueKind::Colour)
      a = ValueT<T>::colour({a.c.x, a.c.x, a.c.x});
    else if (!(a.kind == ValueKind::Colour && b.kind == ValueKind::Number))
      mismatch();
  }
  const bool broadcast_b = b.kind == ValueKind::Number && a.kind == ValueKind::Colour;
  for (int i = 0; i < a.size(); ++i) {
    const T& y = broadcast_b ? b.c.x : b.c[i];
    a.c[i] = subtract ? a.c[i] - y : a.c[i] + y;
  }
  return a;
}

template <class T>
ValueT<T> product(const ValueT<T>& a, const ValueT<T>& b) {
  if (a.kind == ValueKind::Number && b.kind == ValueKind::Number) return ValueT<T>::number(a.c.x * b.c.x);
  if (a.kind == ValueKind::Number) return {b.kind, a.c.x * b.c};
  if (b.kind == ValueKind::Number) return {a.kind, b.c.x * a.c};
  if (a.kind == ValueKind::Colour && b.kind == ValueKind::Colour) {
    return ValueT<T>::colour({a.c.x * b.c.x, a.c.y * b.c.y, a.c.z * b.c.z});
  }
  mismatch();
}

}  // namespace expr_detail

template <class T, class Lookup>
ValueT<T> evaluate(const ExprPool& pool, ExprId e, const Lookup& lookup) {
  return evaluate<T>(pool, e, lookup, [](const Node&, ValueT<T>&) {});
}

template <class T, class Lookup, class After>
ValueT<T> evaluate(const ExprPool& pool, ExprId e, const Lookup& lookup, const After& after) {
  ValueT<T> v = expr_detail::evaluate_node<T>(pool, e, lookup, after);
  after(pool.node(e), v);
  return v;
}

namespace expr_detail {

template <class T, class Lookup, class After>
ValueT<T> evaluate_node(const ExprPool& pool, ExprId e, const Lookup& lookup, const After& after) {
  using V = ValueT<T>;
  const Node& n = pool.node(e);
  auto arg = [&](size_t i) { return evaluate<T>(pool, pool.arg(e, i), lookup, after); };
  switch (n.op) {
    case Op::Ref:
      return lookup(n.ref);
    case Op::Const:
      return V::number(T(n.constant));
    case Op::Bracket:
      return arg(0);
    case Op::AsColour: {
      const V a = arg(0);
      if (a.kind == ValueKind::Colour) return a;
      if (a.kind != ValueKind::Number) mismatch();
      return V::colour({a.c.x, a.c.x, a.c.x});
    }
    case Op::Add:
    case Op::Sub: {
      V acc = arg(0);
      for (size_t i = 1; i < n.count; ++i) acc = combine(acc, arg(i), n.op == Op::Sub);
      return acc;
    }
    case Op::Mul: {
      V acc = arg(0);
      for (size_t i = 1; i < n.count; ++i) acc = product(acc, arg(i));
      return acc;
    }
    case Op::Div: {
      const V a = arg(0), b = arg(1);
      if (b.kind != ValueKind::Number) mismatch();
      V out = a;
      for (int i = 0; i < a.size(); ++i) out.c[i] = a.c[i] / b.c.x;
      return out;
    }
    case Op::Pow: {
      const V a = arg(0), b = arg(1);
      if (a.kind != ValueKind::Number || b.kind != ValueKind::Number) mismatch();
      return V::number(pow_of(a.c.x, b.c.x));
    }
    case Op::Dot: {
      const V a = arg(0), b = arg(1);
      if (a.kind != ValueKind::Vector || b.kind != ValueKind::Vector) mismatch();
      return V::number(shadestep::dot(a.c, b.c));
    }
    case Op::Cross: {
      const V a = arg(0), b = arg(1);
      if (a.kind != ValueKind::Vector || b.kind != ValueKind::Vector) mismatch();
      return V::vector(shadestep::cross(a.c, b.c));
    }
    case Op::Length: {
      const V a = arg(0);
      if (a.kind != ValueKind::Vector) mismatch();
      return V::number(shadestep::length(a.c));
    }
    case Op::Max0: {
      const V a = arg(0);
      if (a.kind != ValueKind::Number) mismatch();
      return V::number(max0(a.c.x));
    }
    case Op::Min1: {
      const V a = arg(0);
      if (a.kind != ValueKind::Number) mismatch();
      return V::number(min1(a.c.x));
    }
    case Op::IfLit: {
      const V cosine = arg(0);
      if (cosine.kind != ValueKind::Number) mismatch();
      if (never_positive(cosine.c.x)) return V::number(T(0));
      const V term = arg(1);
      if (positive(cosine.c.x)) return term;
      // An interval of cosines either side of 0: the term, or nothing.
      V out = term;
      if constexpr (std::is_same_v<T, Interval>) {
        for (int i = 0; i < term.size(); ++i) out.c[i] = hull(Interval(0), term.c[i]);
      }
      return out;
    }
  }
  throw std::logic_error("unknown expression operator");
}

}  // namespace expr_detail

template <class Lookup>
bool clamped_to_zero(const ExprPool& pool, ExprId e, const Lookup& lookup) {
  const Node& n = pool.node(e);
  switch (n.op) {
    case Op::Max0:
      return evaluate<double>(pool, pool.arg(e, 0), lookup).num() < 0;
    case Op::IfLit:
      return evaluate<double>(pool, pool.arg(e, 0), lookup).num() <= 0 || clamped_to_zero(pool, pool.arg(e, 1), lookup);
    case Op::Mul:
      for (size_t i = 0; i < n.count; ++i) {
        if (clamped_to_zero(pool, pool.arg(e, i), lookup)) return true;
      }
      return false;
    case Op::Pow:
    case Op::Bracket:
    case Op::AsColour:
      return clamped_to_zero(pool, pool.arg(e, 0), lookup);
    case Op::Add:
      for (size_t i = 0; i < n.count; ++i) {
        if (!clamped_to_zero(pool, pool.arg(e, i), lookup)) return false;
      }
      return true;
    default:
      return false;
  }
}

template <class Lookup>
void active_clamps(const ExprPool& pool, ExprId e, const Lookup& lookup, std::vector<ExprId>& out) {
  const Node& n = pool.node(e);
  const bool acts = (n.op == Op::Max0 && evaluate<double>(pool, pool.arg(e, 0), lookup).num() < 0) ||
                    (n.op == Op::IfLit && evaluate<double>(pool, pool.arg(e, 0), lookup).num() <= 0);
  if (acts) {
    out.push_back(e);
    return;
  }
  for (size_t i = 0; i < n.count; ++i) active_clamps(pool, pool.arg(e, i), lookup, out);
}

}  // namespace shadestep
