#include "math/expr.h"

#include <algorithm>

#include "text/numbers.h"

namespace shadestep {

ExprId ExprPool::make(Op op, const ExprId* args, size_t n) {
  Node node;
  node.op = op;
  node.count = static_cast<std::uint16_t>(n);
  node.first = static_cast<std::uint32_t>(args_.size());
  if (n > 0) args_.insert(args_.end(), args, args + n);
  nodes_.push_back(node);
  return static_cast<ExprId>(nodes_.size() - 1);
}

ExprId ExprPool::ref(QuantityId q) {
  const ExprId e = make(Op::Ref, nullptr, 0);
  nodes_[e].ref = q;
  return e;
}

ExprId ExprPool::num(double c) {
  const ExprId e = make(Op::Const, nullptr, 0);
  nodes_[e].constant = c;
  return e;
}

ExprId ExprPool::rebuild(ExprId e, const std::vector<ExprId>& args) {
  const Node old = nodes_[e];
  const ExprId out = make(old.op, args.data(), args.size());
  nodes_[out].role = old.role;
  nodes_[out].ref = old.ref;
  nodes_[out].constant = old.constant;
  return out;
}

ExprId ExprPool::with_role(ExprId e, Role role) {
  nodes_[e].role = role;
  return e;
}

namespace {

void collect(const ExprPool& pool, ExprId e, std::vector<QuantityId>& out) {
  const Node& n = pool.node(e);
  if (n.op == Op::Ref && std::find(out.begin(), out.end(), n.ref) == out.end()) out.push_back(n.ref);
  for (size_t i = 0; i < n.count; ++i) collect(pool, pool.arg(e, i), out);
}

// How tightly a rendered piece binds, to decide where brackets are needed.
enum Binding {
  kSum = 1,      // a + b, −a, a vector written a î + b ĵ + c k̂
  kDotLike = 2,  // a·b, a×b: needs brackets as a factor
  kProduct = 3,  // a b, a × b
  kAtom = 5,     // a name, a number ≥ 0, \frac{}{}, |a|, [a], a^n
};

struct Piece {
  std::string text;
  Binding binding;
  bool vector = false;  // a vector written out as a sum of components
};

std::string paren(const Piece& p, Binding at_least) {
  return p.binding < at_least ? "(" + p.text + ")" : p.text;
}

class Renderer {
 public:
  Renderer(const ExprPool& pool, const RenderLookup& lookup, bool substituted)
      : pool_(pool), lookup_(lookup), substituted_(substituted) {}

  Piece render(ExprId e) const {
    const Node& n = pool_.node(e);
    switch (n.op) {
      case Op::Ref: {
        const RefText t = lookup_.text(n.ref);
        if (!substituted_) return {t.symbol, t.symbol_compound ? kDotLike : kAtom};
        return {t.number, (t.number_vector || t.number_negative) ? kSum : kAtom, t.number_vector};
      }
      case Op::Const:
        return {format_given(n.constant), n.constant < 0 ? kSum : kAtom};
      case Op::Bracket:
        return {"\\left[" + render(arg(e, 0)).text + "\\right]", kAtom};
      // A clamp that lets its argument through prints as the argument; one that zeroes it
      // takes its whole term out of the sum around it (see terms()).
      case Op::Max0: return render(arg(e, 0));
      case Op::AsColour: return render(arg(e, 0));  // "a number applies to every channel" goes without saying
      case Op::IfLit: return render(arg(e, 1));
      // A cap is part of the formula as the lecturer sets it, so it is always written.
      case Op::Min1: return {"\\min\\left(1, " + render(arg(e, 0)).text + "\\right)", kAtom};
      case Op::Add:
      case Op::Sub: {
        const std::vector<std::string> t = terms(e);
        if (n.op == Op::Add && kept(e) == 1) return render(first_kept(e));
        std::string s;
        for (const auto& term : t) s += term;
        return {s, kSum};
      }
      case Op::Mul: {
        std::string s;
        for (size_t i = 0; i < n.count; ++i) {
          const Piece p = render(arg(e, i));
          if (i > 0) s += substituted_ ? " \\times " : " ";
          s += paren(p, kProduct);
        }
        return {s, kProduct};
      }
      case Op::Div:
        return {"\\frac{" + render(arg(e, 0)).text + "}{" + render(arg(e, 1)).text + "}", kAtom};
      case Op::Pow:
        return {paren(render(arg(e, 0)), kAtom) + "^{" + render(arg(e, 1)).text + "}", kAtom};
      case Op::Dot:
      case Op::Cross: {
        const char* sign = n.op == Op::Dot ? " \\cdot " : " \\times ";
        return {paren(render(arg(e, 0)), kProduct) + sign + paren(render(arg(e, 1)), kProduct), kDotLike};
      }
      case Op::Length: {
        const ExprId a = arg(e, 0);
        if (substituted_ && pool_.node(a).op == Op::Ref) {
          // |v| with the numbers in is the square root of the sum of squares, as on paper.
          const RefText t = lookup_.text(pool_.node(a).ref);
          std::string s;
          for (size_t i = 0; i < t.components.size(); ++i) {
            const std::string& c = t.components[i];
            s += (i ? " + " : "") + (c[0] == '-' ? "(" + c + ")" : c) + "^{2}";
          }
          return {"\\sqrt{" + s + "}", kAtom};
        }
        return {"\\left|" + render(a).text + "\\right|", kAtom};
      }
    }
    throw std::logic_error("unknown expression operator");
  }

  // The terms of a sum as printed, each after the first with its sign: "a", " + b", " - c".
  // Terms a clamp zeroes are left out (a sum left with none prints 0). Anything else is
  // one term.
  std::vector<std::string> terms(ExprId e) const {
    const Node& n = pool_.node(e);
    if (n.op == Op::AsColour) return terms(arg(e, 0));
    if (n.op != Op::Add && n.op != Op::Sub) return {render(e).text};
    std::vector<std::string> out;
    for (size_t i = 0; i < n.count; ++i) {
      const ExprId a = arg(e, i);
      if (n.op == Op::Add && zeroed(a)) continue;
      const Piece p = render(a);
      if (out.empty()) {
        // Each vector in a sum of vectors is bracketed, the first too, so the terms line up.
        out.push_back(p.vector ? paren(p, kDotLike) : p.text);
      } else {
        // A vector or a negative number after + or − is bracketed, so each term stays visible.
        out.push_back((n.op == Op::Add ? " + " : " - ") + paren(p, kDotLike));
      }
    }
    if (out.empty()) out.push_back("0");
    return out;
  }

 private:
  ExprId arg(ExprId e, size_t i) const { return pool_.arg(e, i); }
  bool zeroed(ExprId e) const { return clamped_to_zero(pool_, e, lookup_.value); }
  size_t kept(ExprId e) const {
    size_t k = 0;
    for (size_t i = 0; i < pool_.node(e).count; ++i) k += !zeroed(arg(e, i));
    return k;
  }
  ExprId first_kept(ExprId e) const {
    for (size_t i = 0; i < pool_.node(e).count; ++i) {
      if (!zeroed(arg(e, i))) return arg(e, i);
    }
    return arg(e, 0);
  }

  const ExprPool& pool_;
  const RenderLookup& lookup_;
  bool substituted_;
};

}  // namespace

std::vector<QuantityId> references(const ExprPool& pool, ExprId e) {
  std::vector<QuantityId> out;
  collect(pool, e, out);
  return out;
}

std::string render_symbolic(const ExprPool& pool, ExprId e, const RenderLookup& lookup) {
  return Renderer(pool, lookup, false).render(e).text;
}

std::string render_substituted(const ExprPool& pool, ExprId e, const RenderLookup& lookup) {
  return Renderer(pool, lookup, true).render(e).text;
}

std::vector<std::string> render_terms(const ExprPool& pool, ExprId e, const RenderLookup& lookup, bool substituted) {
  return Renderer(pool, lookup, substituted).terms(e);
}

}  // namespace shadestep
