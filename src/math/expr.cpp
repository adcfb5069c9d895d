#include "math/expr.h"

#include <algorithm>
#include <unordered_set>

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
  nodes_[index_of(e)].ref = q;
  return e;
}

ExprId ExprPool::num(double c) {
  const ExprId e = make(Op::Const, nullptr, 0);
  nodes_[index_of(e)].constant = c;
  return e;
}

ExprId ExprPool::rebuild(ExprId e, const std::vector<ExprId>& args) {
  const Node old = nodes_[index_of(e)];
  const ExprId out = make(old.op, args.data(), args.size());
  nodes_[index_of(out)].role = old.role;
  nodes_[index_of(out)].ref = old.ref;
  nodes_[index_of(out)].constant = old.constant;
  return out;
}

ExprId ExprPool::with_role(ExprId e, Role role) {
  nodes_[index_of(e)].role = role;
  return e;
}

namespace {

// Every Ref under e, in order, repeats included.
void collect(const ExprPool& pool, ExprId e, std::vector<QuantityId>& out) {
  const Node& n = pool.node(e);
  if (n.op == Op::Ref) out.push_back(n.ref);
  for (size_t i = 0; i < n.count; ++i) collect(pool, pool.arg(e, i), out);
}

// Keeps the first of each, in order: by search among a few (a formula reads a handful), by
// a set among many (a vertex of a mesh sums the normals of thousands of faces).
void keep_first_of_each(std::vector<QuantityId>& refs) {
  constexpr size_t kFew = 64;
  size_t kept = 0;
  if (refs.size() <= kFew) {
    for (size_t i = 0; i < refs.size(); ++i) {
      if (std::find(refs.begin(), refs.begin() + static_cast<std::ptrdiff_t>(kept), refs[i]) ==
          refs.begin() + static_cast<std::ptrdiff_t>(kept)) {
        refs[kept++] = refs[i];
      }
    }
  } else {
    std::unordered_set<QuantityId> seen;
    for (size_t i = 0; i < refs.size(); ++i) {
      if (seen.insert(refs[i]).second) refs[kept++] = refs[i];
    }
  }
  refs.resize(kept);
}

// How tightly a rendered piece binds, to decide where brackets are needed.
enum Binding {
  kSum = 1,      // a + b, −a, a vector written a î + b ĵ + c k̂
  kDotLike = 2,  // a·b, a×b: needs brackets as a factor
  kProduct = 3,  // a b, a × b
  kAtom = 5,     // a name, a number ≥ 0, \frac{}{}, |a|, [a], a^n
};

// What a rendered piece is, beside its text.
struct Shape {
  Binding binding;
  bool vector = false;  // a vector written out as a sum of components
};

// Writes a formula into out. A piece that must be bracketed where it stands is written
// first and its "(" put in before it afterwards: whether it needs one depends on what it
// turned out to be (a negative number, a sum with one term left).
class Renderer {
 public:
  Renderer(const ExprPool& pool, const RenderLookup& lookup, bool substituted, std::string& out)
      : pool_(pool), lookup_(lookup), substituted_(substituted), out_(out) {}

  Shape render(ExprId e) {
    const Node& n = pool_.node(e);
    switch (n.op) {
      case Op::Ref: {
        const RefText& t = lookup_.text(n.ref);
        if (!substituted_) {
          out_ += t.symbol;
          return {t.symbol_compound ? kDotLike : kAtom};
        }
        out_ += t.number;
        return {(t.number_vector || t.number_negative) ? kSum : kAtom, t.number_vector};
      }
      case Op::Const:
        append_given(out_, n.constant);
        return {n.constant < 0 ? kSum : kAtom};
      case Op::Bracket:
        out_ += "\\left[";
        render(arg(e, 0));
        out_ += "\\right]";
        return {kAtom};
      // A clamp that lets its argument through prints as the argument; one that zeroes it
      // takes its whole term out of the sum around it (see sum()).
      case Op::Max0:
        return render(arg(e, 0));
      case Op::AsColour:
        return render(arg(e, 0));  // "a number applies to every channel" goes without saying
      case Op::IfLit:
        return render(arg(e, 1));
      // A cap is part of the formula as the lecturer sets it, so it is always written.
      case Op::Min1:
        out_ += "\\min\\left(1, ";
        render(arg(e, 0));
        out_ += "\\right)";
        return {kAtom};
      case Op::Add:
      case Op::Sub:
        if (n.op == Op::Add && kept(e) == 1) return render(first_kept(e));
        sum(e, nullptr);
        return {kSum};
      case Op::Mul:
        for (size_t i = 0; i < n.count; ++i) {
          if (i > 0) out_ += substituted_ ? " \\times " : " ";
          bracketed(arg(e, i), kProduct);
        }
        return {kProduct};
      case Op::Div:
        out_ += "\\frac{";
        render(arg(e, 0));
        out_ += "}{";
        render(arg(e, 1));
        out_ += '}';
        return {kAtom};
      case Op::Pow:
        bracketed(arg(e, 0), kAtom);
        out_ += "^{";
        render(arg(e, 1));
        out_ += '}';
        return {kAtom};
      case Op::Dot:
      case Op::Cross:
        bracketed(arg(e, 0), kProduct);
        out_ += n.op == Op::Dot ? " \\cdot " : " \\times ";
        bracketed(arg(e, 1), kProduct);
        return {kDotLike};
      case Op::Length: {
        const ExprId a = arg(e, 0);
        if (substituted_ && pool_.node(a).op == Op::Ref) {
          // |v| with the numbers in is the square root of the sum of squares, as on paper.
          const RefText& t = lookup_.text(pool_.node(a).ref);
          out_ += "\\sqrt{";
          for (size_t i = 0; i < t.components.size(); ++i) {
            const std::string& c = t.components[i];
            if (i > 0) out_ += " + ";
            if (c[0] == '-') {
              out_ += '(';
              out_ += c;
              out_ += ')';
            } else {
              out_ += c;
            }
            out_ += "^{2}";
          }
          out_ += '}';
          return {kAtom};
        }
        out_ += "\\left|";
        render(a);
        out_ += "\\right|";
        return {kAtom};
      }
    }
    throw std::logic_error("unknown expression operator");
  }

  // The top-level terms of e, and where each starts. A sum that a clamp leaves with one
  // term is that term.
  void terms(ExprId e, std::vector<size_t>& starts) {
    while (pool_.node(e).op == Op::AsColour) e = arg(e, 0);
    const Node& n = pool_.node(e);
    if (n.op == Op::Sub || (n.op == Op::Add && kept(e) != 1)) {
      sum(e, &starts);
    } else {
      starts.push_back(out_.size());
      render(e);
    }
  }

 private:
  ExprId arg(ExprId e, size_t i) const { return pool_.arg(e, i); }

  // Writes e, in brackets where it binds less tightly than at_least.
  Shape bracketed(ExprId e, Binding at_least) {
    const size_t start = out_.size();
    const Shape s = render(e);
    if (s.binding < at_least) {
      out_.insert(start, 1, '(');
      out_ += ')';
    }
    return s;
  }

  // The terms of a sum, each after the first with its sign: "a", " + b", " - c", and where
  // each starts (when starts is given). Terms a clamp zeroes are left out (a sum left with
  // none prints 0).
  void sum(ExprId e, std::vector<size_t>* starts) {
    const Node& n = pool_.node(e);
    bool first = true;
    for (size_t i = 0; i < n.count; ++i) {
      const ExprId a = arg(e, i);
      if (n.op == Op::Add && zeroed(a)) continue;
      if (starts) starts->push_back(out_.size());
      if (first) {
        // Each vector in a sum of vectors is bracketed, the first too, so the terms line up.
        const size_t start = out_.size();
        const Shape s = render(a);
        if (s.vector && s.binding < kDotLike) {
          out_.insert(start, 1, '(');
          out_ += ')';
        }
        first = false;
      } else {
        // A vector or a negative number after + or − is bracketed, so each term stays visible.
        out_ += n.op == Op::Add ? " + " : " - ";
        bracketed(a, kDotLike);
      }
    }
    if (first) {
      if (starts) starts->push_back(out_.size());
      out_ += '0';
    }
  }

  bool zeroed(ExprId e) const { return lookup_.zeroed(pool_, e); }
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
  std::string& out_;
};

}  // namespace

bool RenderLookup::zeroed(const ExprPool& pool, ExprId e) const {
  return clamped_to_zero(pool, e, [this](QuantityId q) -> const Value& { return value(q); });
}

std::vector<QuantityId> references(const ExprPool& pool, ExprId e) {
  std::vector<QuantityId> out;
  collect(pool, e, out);
  keep_first_of_each(out);
  return out;
}

void render_symbolic(const ExprPool& pool, ExprId e, const RenderLookup& lookup, std::string& out) {
  Renderer(pool, lookup, false, out).render(e);
}

void render_substituted(const ExprPool& pool, ExprId e, const RenderLookup& lookup, std::string& out) {
  Renderer(pool, lookup, true, out).render(e);
}

void render_terms(const ExprPool& pool, ExprId e, const RenderLookup& lookup, bool substituted, std::string& out,
                  std::vector<size_t>& starts) {
  Renderer(pool, lookup, substituted, out).terms(e, starts);
}

}  // namespace shadestep
