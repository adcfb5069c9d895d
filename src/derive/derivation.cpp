#include "derive/derivation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "text/numbers.h"

namespace shadestep {

void append_vector_latex(std::string& out, const std::string_view (&components)[3], bool drop_trivial) {
  static const char* const kUnit[] = {"\\hat{i}", "\\hat{j}", "\\hat{k}"};
  bool empty = true;
  for (size_t i = 0; i < 3; ++i) {
    std::string_view c = components[i];
    if (c == "0") continue;  // an exact zero (a rounded one prints as 0.00)
    const bool negative = c[0] == '-';
    if (negative) c.remove_prefix(1);
    if (drop_trivial && c == "1") c = {};
    if (empty)
      out += negative ? "-" : "";
    else
      out += negative ? " - " : " + ";
    out += c;
    out += kUnit[i];
    empty = false;
  }
  if (empty) out += "\\mathbf{0}";
}

std::string vector_latex(const std::vector<std::string>& components, bool drop_trivial) {
  std::string s;
  append_vector_latex(s, {components[0], components[1], components[2]}, drop_trivial);
  return s;
}

// ---- Derivation ----------------------------------------------------------------------

std::optional<QuantityId> Derivation::find(std::string_view name) const {
  auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

const Step* Derivation::step_of(QuantityId q) const {
  const int i = step_of_[q];
  return i < 0 ? nullptr : &steps_[static_cast<size_t>(i)];
}

const Step* Derivation::find_step(std::string_view name) const {
  const auto q = find(name);
  return q ? step_of(*q) : nullptr;
}

std::optional<QuantityId> Derivation::result(Technique t) const {
  for (const auto& [technique, q] : results_) {
    if (technique == t) return q;
  }
  return std::nullopt;
}

std::string Derivation::display(const Value& v) const {
  std::string out;
  append_display(out, v);
  return out;
}

std::string Derivation::display(const Value& v, int decimals) const {
  std::string out;
  append_display(out, v, decimals);
  return out;
}

void Derivation::append_display(std::string& out, const Value& v, int decimals) const {
  switch (v.kind) {
    case ValueKind::Number:
      append_fixed(out, v.c.x, decimals);
      break;
    case ValueKind::Vector: {
      std::string c[3];  // short enough not to allocate
      for (int i = 0; i < 3; ++i) {
        if (v[i] == 0)
          c[i] = "0";
        else
          append_fixed(c[i], v[i], decimals);
      }
      append_vector_latex(out, {c[0], c[1], c[2]}, false);
      break;
    }
    case ValueKind::Colour:
      // No light at all is (0, 0, 0), as formulas write it: exactly 0, not a rounded 0.00.
      if (v[0] == 0 && v[1] == 0 && v[2] == 0) {
        out += "(0, 0, 0)";
        break;
      }
      for (int i = 0; i < 3; ++i) {
        out += i == 0 ? "(" : ", ";
        append_fixed(out, v[i], decimals);
      }
      out += ')';
      break;
  }
}

const RefText& Derivation::ref_text(QuantityId id) const {
  // Quantities are only ever added, so the cache grows with them (and only between renderings,
  // which hold references into it).
  if (ref_texts_.size() < quantities_.size()) ref_texts_.resize(quantities_.size());
  std::optional<RefText>& cached = ref_texts_[id];
  if (!cached) cached = make_ref_text(id);
  return *cached;
}

std::span<const QuantityId> Derivation::reads(QuantityId q) const {
  if (reads_start_.size() != quantities_.size() + 1) {  // first asked for, or the derivation has grown
    reads_.clear(), reads_start_.clear();
    reads_start_.reserve(quantities_.size() + 1);
    for (QuantityId at = 0; at < quantities_.size(); ++at) {
      reads_start_.push_back(static_cast<uint32_t>(reads_.size()));
      if (const Step* s = step_of(at)) {
        const std::vector<QuantityId> r = references(pool_, s->formula);
        reads_.insert(reads_.end(), r.begin(), r.end());
      }
    }
    reads_start_.push_back(static_cast<uint32_t>(reads_.size()));
  }
  return {reads_.data() + reads_start_[q], reads_.data() + reads_start_[q + 1]};
}

bool Derivation::zeroed(ExprId e) const {
  // Nodes are only ever added, and a node reads quantities added before it, whose carried
  // values do not change: the answer of each node holds for good.
  if (zeroed_.size() < pool_.size()) zeroed_.resize(pool_.size(), -1);
  signed char& z = zeroed_[index_of(e)];
  if (z < 0) z = clamped_to_zero(pool_, e, [this](QuantityId q) -> const Value& { return carried(q); }) ? 1 : 0;
  return z == 1;
}

RefText Derivation::make_ref_text(QuantityId id) const {
  const Quantity& q = quantities_[id];
  // The printed number is always the one carried, rounded for display (a bound student's
  // value included), so that the numbers printed give the result printed.
  const Value& v = q.carried;
  // A datum written as an expression prints rounded, unless it is a decimal that short:
  // cos 60° is 0.5, and 0.2·0.2 is 0.04 (its double, 0.04000000000000001, is not shorter).
  auto shown = [&](std::string& out, double x) {
    if (x == 0 || (q.given && !q.written)) return append_given(out, x);
    if (q.written) {
      const double rounded = round_to(x, decimals_);
      if (std::fabs(rounded - x) <= 1e-12 * std::max(1.0, std::fabs(x))) return append_given(out, rounded);
    }
    append_fixed(out, x, decimals_);
  };
  RefText t{q.symbol, q.symbol_compound, "", v.is_vector(), false, {}};
  switch (v.kind) {
    case ValueKind::Vector: {
      t.components.resize(3);
      for (int i = 0; i < 3; ++i) shown(t.components[i], v[i]);
      const std::string_view c[3] = {t.components[0], t.components[1], t.components[2]};
      t.number.reserve(c[0].size() + c[1].size() + c[2].size() + 3 * 10);  // each \hat{x} and its sign
      append_vector_latex(t.number, c, q.given);
      t.number_vector = v[0] != 0 || v[1] != 0 || v[2] != 0;  // the zero vector prints as one symbol, 0
      break;
    }
    case ValueKind::Colour:
      for (int i = 0; i < 3; ++i) {
        t.number += i == 0 ? "(" : ", ";
        shown(t.number, v[i]);
      }
      t.number += ')';
      break;
    case ValueKind::Number:
      shown(t.number, v.c.x);
      t.number_negative = t.number[0] == '-';
      break;
  }
  return t;
}

bool holds(const Choice& c, const std::vector<Value>& carried) {
  const Value& a = carried[c.a];
  switch (c.test) {
    case Choice::Test::Positive:
      return (a.num() > 0) == c.outcome;
    case Choice::Test::Greater:
      return (a.num() > carried[c.b].num()) == c.outcome;
    case Choice::Test::Length:
      return !(length(a.vec()) < 1e-9) == c.outcome;
    case Choice::Test::Same:
      if (a.kind != c.seen.kind) return false;
      for (int i = 0; i < a.size(); ++i) {
        if (!(a[i] == c.seen[i])) return false;
      }
      return true;
  }
  return false;
}

// ---- DerivationBuilder ---------------------------------------------------------------

DerivationBuilder::DerivationBuilder(int decimals, Carry carry) {
  d_.decimals_ = decimals;
  d_.carry_ = carry;
  // Room for a typical problem's quantities (a surface of three vertices under a few lights
  // has 50 to 150), so that they are not moved again and again as the lists grow.
  constexpr size_t kTypical = 128;
  d_.quantities_.reserve(kTypical);
  d_.step_of_.reserve(kTypical);
  d_.steps_.reserve(kTypical);
  d_.by_name_.reserve(kTypical);
  d_.pool_.reserve(8 * kTypical, 8 * kTypical);  // a formula has a few nodes
}

QuantityId DerivationBuilder::add_quantity(StepId id, std::string symbol, bool compound, bool given, Value value) {
  Quantity q;
  q.name = to_string(id);
  q.id = std::move(id);
  q.symbol = std::move(symbol);
  q.symbol_compound = compound;
  q.given = given;
  q.value = value;
  q.carried = value;
  if (!given && bound_) {
    if (auto b = bound_->find(q.name); b != bound_->end()) {
      q.carried = b->second;
      q.bound = true;
    }
  }
  if (!given && !q.bound && d_.carry_ == Carry::Displayed) {
    for (int i = 0; i < q.carried.size(); ++i) q.carried[i] = round_to(q.carried[i], d_.decimals_);
  }
  const auto index = static_cast<QuantityId>(d_.quantities_.size());
  if (!d_.by_name_.emplace(q.name, index).second) throw std::logic_error("quantity defined twice: " + q.name);
  d_.quantities_.push_back(std::move(q));
  d_.step_of_.push_back(-1);
  return index;
}

QuantityId DerivationBuilder::given(StepId id, std::string symbol, Value value) {
  return add_quantity(std::move(id), std::move(symbol), false, true, value);
}

QuantityId DerivationBuilder::step(StepId id, std::string title, std::string symbol, ExprId formula,
                                   bool symbol_compound) {
  bool mistaken = false;
  if (rewrite_) {
    ExprId rewritten = rewrite_(*this, id, formula);
    if (second_rewrite_) rewritten = second_rewrite_(*this, id, rewritten);
    mistaken = rewritten != formula;
    formula = rewritten;
  }
  const auto& qs = d_.quantities_;
  const Value value = without_noise(evaluate<double>(d_.pool_, formula, [&qs](QuantityId r) { return qs[r].carried; }));
  const QuantityId q = add_quantity(std::move(id), std::move(symbol), symbol_compound, false, value);
  d_.step_of_[q] = static_cast<int>(d_.steps_.size());
  d_.steps_.push_back(Step{q, std::move(title), formula, std::move(early_remarks_), mistaken});
  early_remarks_.clear();
  return q;
}

bool DerivationBuilder::positive(QuantityId q) {
  const bool outcome = d_.carried(q).num() > 0;
  d_.choices_.push_back({Choice::Test::Positive, q, 0, outcome, {}});
  return outcome;
}

bool DerivationBuilder::greater(QuantityId a, QuantityId b) {
  const bool outcome = d_.carried(a).num() > d_.carried(b).num();
  d_.choices_.push_back({Choice::Test::Greater, a, b, outcome, {}});
  return outcome;
}

bool DerivationBuilder::has_length(QuantityId q) {
  const bool outcome = !(length(d_.carried(q).vec()) < 1e-9);
  d_.choices_.push_back({Choice::Test::Length, q, 0, outcome, {}});
  return outcome;
}

const Value& DerivationBuilder::carried(QuantityId q) {
  d_.choices_.push_back({Choice::Test::Same, q, 0, true, d_.carried(q)});
  return d_.carried(q);
}

ExprId DerivationBuilder::formula_of(QuantityId q) {
  const Step* s = d_.step_of(q);
  return s ? s->formula : e().ref(q);
}

// ---- equations -------------------------------------------------------------------------

namespace {

// A step a clamp zeroes whole (the diffuse part of a light behind the surface) is 0; its
// remark says why.
bool zero_step(const Derivation& d, const Step& s) { return d.zeroed(s.formula); }

// How such a step's 0 is written: a colour as every other colour is, (0, 0, 0).
const char* zero_text(const Value& v) { return v.kind == ValueKind::Colour ? "(0, 0, 0)" : "0"; }

}  // namespace

EquationForms equation_forms(const Derivation& d, const Step& s) {
  EquationForms f;
  f.symbol = d.quantity(s).symbol;
  if (zero_step(d, s)) {
    f.symbolic = f.substituted = f.result = zero_text(d.value(s));
    f.symbolic_terms = f.substituted_terms = {0};
    return f;
  }
  const DerivationLookup lookup(d);
  render_terms(d.pool(), s.formula, lookup, false, f.symbolic, f.symbolic_terms);
  render_terms(d.pool(), s.formula, lookup, true, f.substituted, f.substituted_terms);
  d.append_display(f.result, d.value(s));
  return f;
}

std::vector<std::string_view> equation_parts(const EquationForms& f) {
  std::vector<std::string_view> parts{f.symbol};
  for (const std::string* form : {&f.symbolic, &f.substituted, &f.result}) {
    if (*form != parts.back()) parts.push_back(*form);
  }
  return parts;
}

std::string equation_latex(const Derivation& d, const Step& s) {
  std::string out;
  out.reserve(256);
  append_equation_latex(out, d, s);
  return out;
}

EquationSpans append_equation_latex(std::string& out, const Derivation& d, const Step& s, EquationTerms* terms) {
  // The parts of equation_parts, each written after " = " and taken back out if it only
  // repeats the part before it.
  EquationSpans spans;
  spans.begin[0] = out.size();
  out += d.quantity(s).symbol;
  spans.end[0] = out.size();
  spans.count = 1;
  // Writes a part; gives back where it lies (a repeat: where the part it repeats does).
  const auto part = [&](auto write) {
    out += " = ";
    const size_t start = out.size();
    write();
    const size_t size = out.size() - start, last = spans.begin[spans.count - 1];
    if (size == spans.end[spans.count - 1] - last && out.compare(start, size, out, last, size) == 0) {
      out.resize(start - 3);
      return std::pair{last, last + size};
    }
    spans.begin[spans.count] = start;
    spans.end[spans.count] = out.size();
    ++spans.count;
    return std::pair{start, out.size()};
  };
  const auto form = [&](int f, bool substituted, const DerivationLookup& lookup) {
    std::tie(spans.form_begin[f], spans.form_end[f]) = part([&] {
      if (!terms) {
        return substituted ? render_substituted(d.pool(), s.formula, lookup, out)
                           : render_symbolic(d.pool(), s.formula, lookup, out);
      }
      std::vector<size_t>& starts = substituted ? terms->substituted : terms->symbolic;
      const size_t from = starts.size(), start = out.size();
      render_terms(d.pool(), s.formula, lookup, substituted, out, starts);
      for (size_t t = from; t < starts.size(); ++t) starts[t] -= start;
    });
  };
  if (zero_step(d, s)) {  // every form is the 0, one term
    const auto [begin, end] = part([&] { out += zero_text(d.value(s)); });
    for (int f = 0; f < 2; ++f) spans.form_begin[f] = begin, spans.form_end[f] = end;
    if (terms) terms->symbolic.push_back(0), terms->substituted.push_back(0);
    return spans;
  }
  const DerivationLookup lookup(d);
  form(0, false, lookup);
  form(1, true, lookup);
  part([&] { d.append_display(out, d.value(s)); });
  return spans;
}

}  // namespace shadestep
