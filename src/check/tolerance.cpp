#include "check/tolerance.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "problem/error.h"
#include "text/numbers.h"
#include "text/quote.h"

namespace shadestep {

namespace {

// Double arithmetic is exact to about 1e-15; a range is widened by this much more, so a
// value exactly on its edge (4.205 against decimals:2 of 4.2) is never lost to it.
constexpr double kSlack = 1e-9;

double slack(double x) { return kSlack * std::max(1.0, std::fabs(x)); }

// The half-width a key is accepted within under the tolerances that do not propagate.
double half_width(const Tolerance& t, double key) {
  switch (t.mode) {
    case Tolerance::Mode::Abs:
      return t.amount;
    case Tolerance::Mode::Rel:
      return t.amount * std::fabs(key);
    case Tolerance::Mode::SigFigs: {
      if (key == 0) return 0;  // 0 has no significant figures: only 0 is accepted
      const int leading = static_cast<int>(std::floor(std::log10(std::fabs(key))));
      return 0.5 * std::pow(10.0, leading - t.digits + 1);
    }
    case Tolerance::Mode::Decimals:
    case Tolerance::Mode::Rounding:
      return 0.5 * std::pow(10.0, -t.digits);
  }
  return 0;
}

// What a student who writes x rounded can write: x itself, or x rounded to K places or any
// number more (a student may keep more digits than asked for), never anything else near it.
Interval written(Interval x, int K) {
  // round_to(v, j) is v's 15 significant digits rounded half up at the j-th place, and so
  // within half a unit of that place and half a unit of the 15th digit (≤ 0.5e-14·|v|) of v.
  // An end already further out than that (as after the rounding to K places, more often
  // than not) is not moved by it: its rounding is not worked out.
  static const auto half_unit = [] {
    std::array<double, 16> h{};
    for (int j = 0; j < 16; ++j) h[j] = 0.5 * std::pow(10.0, -j) * (1 + 1e-12);
    return h;
  }();
  const auto moves = [](double v, int j) { return half_unit[j] + 1e-13 * std::fabs(v); };
  // And once an end rounds outwards (or onto itself) at place j, no finer place takes it
  // further out: rounded down at j, the rounding at j + 1 is at least the truncation at j;
  // rounded up at j, it is at most the truncation at j + 1 plus a unit there, which is at
  // most the rounding at j (for a magnitude, so for either sign).
  Interval out = x;
  bool lo_done = false, hi_done = false;
  for (int j = K; j <= 15 && !(lo_done && hi_done); ++j) {
    // As hull(out, Interval(round_to(x.lo, j), round_to(x.hi, j))).
    double lo = out.lo, hi = out.hi;
    if (!lo_done && out.lo > x.lo - moves(x.lo, j)) {
      const double r = round_to(x.lo, j);
      lo = std::min(out.lo, r);
      lo_done = r <= x.lo;
    }
    if (!hi_done && out.hi < x.hi + moves(x.hi, j)) {
      const double r = round_to(x.hi, j);
      hi = std::max(out.hi, r);
      hi_done = r >= x.hi;
    }
    out = Interval(lo, hi);
  }
  return out;
}

// Where a step's natural range clamps: unit vectors have components in [−1, 1], and the
// cosine of two unit vectors lies in [−1, 1], whatever the rounding.
bool unit_kind(Kind k) { return k == Kind::Lhat || k == Kind::Vhat || k == Kind::Nhat || k == Kind::R || k == Kind::H; }
bool cosine_kind(Kind k) { return k == Kind::NdotL || k == Kind::RdotV || k == Kind::NdotH; }

IntervalValue intersect(IntervalValue a, const IntervalValue& b) {
  for (int i = 0; i < a.size(); ++i) {
    a[i] = Interval(std::max(a[i].lo, b[i].lo - slack(b[i].lo)), std::min(a[i].hi, b[i].hi + slack(b[i].hi)));
  }
  return a;
}

}  // namespace

Ranges natural_ranges(const Derivation& d) {
  Ranges out(d.quantities().size());
  const auto lookup = [&out](QuantityId q) { return out[q]; };
  for (QuantityId q = 0; q < out.size(); ++q) {
    const Quantity& quantity = d.quantity(q);
    const Step* s = d.step_of(q);
    IntervalValue r;
    r.kind = quantity.value.kind;
    if (!s) {
      r = to_interval(quantity.value);
    } else if (!s->mistaken && (unit_kind(quantity.id.kind) || cosine_kind(quantity.id.kind))) {
      for (int i = 0; i < r.size(); ++i) r[i] = Interval(-1, 1);
    } else {
      r = evaluate<Interval>(d.pool(), s->formula, lookup);
      r.kind = quantity.value.kind;
    }
    // Unbounded parts (a division by a range holding 0) bound nothing, and nor does a single
    // number: a step worked from exact data alone (the given intensities of a rasterized
    // triangle) is moved by nothing but the rounding the accepted range is there to take in
    // (the terms of 0.25 × 9.50 + 0.75 × 11.50 written rounded give 11.01, not 11).
    for (int i = 0; i < r.size(); ++i) {
      if (!(r[i].lo < r[i].hi) && (s || !(r[i].lo <= r[i].hi))) r[i] = Interval(-INFINITY, INFINITY);
    }
    out[q] = r;
  }
  return out;
}

Ranges accepted_ranges(const Derivation& d, const Tolerance& t, const Ranges* natural, bool keep_values) {
  const Numbers n = numbers_of(d);
  Ranges ranges(d.quantities().size());
  for (QuantityId q = 0; q < ranges.size(); ++q) {
    ranges[q] = accepted_range(d, n, q, t, natural ? &(*natural)[q] : nullptr, keep_values);
  }
  return ranges;
}

namespace {

// How far what a formula gives can move as the student's numbers it reads move within what
// they stand for (Numbers::spread), per component of its value: each number moved on its
// own, the effects added (exact to first order, as the spreads are half a unit of a place).
// Not the formula over the intervals themselves, which takes a number the formula reads
// twice at both ends at once: (1 − t) I_Q + t I_R with t = 0.75 ± 0.005 moves by 0.01, where
// intervals would give ± 0.105.
Value spread_reach(const Derivation& d, const Numbers& n, QuantityId q, const Value& value) {
  Value out = value;
  for (int c = 0; c < out.size(); ++c) out[c] = 0;
  if (n.spread.empty()) return out;
  const ExprId formula = d.step_of(q)->formula;
  for (const QuantityId r : d.reads(q)) {
    if (!n.bound[r] || !n.spread[r]) continue;
    const Value& h = *n.spread[r];
    for (int i = 0; i < h.size(); ++i) {
      if (h[i] == 0) continue;
      Value moved[2] = {n.carried[r], n.carried[r]};
      moved[0][i] -= h[i], moved[1][i] += h[i];
      Value ends[2];
      for (int e = 0; e < 2; ++e) {
        ends[e] = evaluate<double>(d.pool(), formula, [&](QuantityId x) { return x == r ? moved[e] : n.carried[x]; });
      }
      for (int c = 0; c < out.size() && c < ends[0].size(); ++c) out[c] += 0.5 * std::fabs(ends[1][c] - ends[0][c]);
    }
  }
  return out;
}

}  // namespace

IntervalValue accepted_range(const Derivation& d, const Numbers& n, QuantityId q, const Tolerance& t,
                             const IntervalValue* natural, bool keep_values, bool inner) {
  const Step* s = d.step_of(q);
  if (!s) return to_interval(n.carried[q]);
  const int K = t.digits;
  const Value& value = n.value[q];
  // What the step's value can be: the key's under the fixed tolerances, and under
  // rounding:K the formula over what the student may have written for its inputs.
  IntervalValue reach = to_interval(value);
  // A student's own answer stands for every number that rounds to it (Numbers::spread): its
  // own number here, and how far that moves the result added at the end.
  const auto exact = [&n](QuantityId r) { return to_interval(n.carried[r]); };
  if (t.mode == Tolerance::Mode::Rounding) {
    // Each earlier step a formula reads is taken as the student may have written it:
    // exactly, or rounded to K places; given data and the student's own answers exactly.
    const auto as_written = [&d, &n, K](QuantityId r) {
      const Value& carried = n.carried[r];
      if (n.bound[r]) return to_interval(carried);
      IntervalValue v = to_interval(carried);
      if (d.quantity(r).given) return v;
      for (int i = 0; i < v.size(); ++i) v[i] = hull(v[i], Interval(round_to(carried[i], K)));
      return v;
    };
    reach = evaluate<Interval>(d.pool(), s->formula, as_written);
    if (inner) {
      // Or the student works from the steps' own values and writes each term inside the
      // formula (a product, as u I_A of an interpolation or k_d (N·L) of a light, and the
      // ambient, diffuse and specular terms) exact or rounded to K places: the notes' I_C =
      // 0.15 + 10 [(0.14) + (0.29)]. Not both: a term rounded from inputs already rounded
      // reaches slips (the notes' I_B = 0.15 + 10 [(0.15) + (0.30)], for 0.29).
      const auto term_written = [K](const Node& node, IntervalValue& v) {
        if (node.op != Op::Mul && node.role == Role::None) return;
        for (int i = 0; i < v.size(); ++i) {
          v[i] = hull(v[i], Interval(round_to(v[i].lo, K), round_to(v[i].hi, K)));
        }
      };
      join(reach, evaluate<Interval>(d.pool(), s->formula, exact, term_written));
    }
    reach.kind = value.kind;
    for (int i = 0; i < reach.size(); ++i) reach[i] = hull(reach[i], Interval(value[i]));
  }
  if (!n.spread.empty()) {  // under every tolerance, what follows from all a student's numbers stand for
    const Value by = spread_reach(d, n, q, value);
    for (int i = 0; i < reach.size(); ++i) reach[i] = widen(reach[i], by[i]);
  }
  // Cut to what the problem allows (a cosine above 1 is nobody's honest rounding), then
  // widened by how the student writes the value down.
  if (natural) {
    reach = intersect(reach, *natural);
    // Where a cut was asked for, nothing is unbounded: a step divided by a difference of data
    // that rounding can take to 0 (a screen span shorter than a unit of the last place) is
    // accepted as the key works and carries it.
    for (int i = 0; i < reach.size(); ++i) {
      if (!std::isfinite(reach[i].lo) || !std::isfinite(reach[i].hi))
        reach[i] = hull(Interval(value[i]), Interval(n.carried[q][i]));
    }
  }
  for (int i = 0; keep_values && i < reach.size(); ++i) {
    const Interval v = hull(Interval(value[i]), Interval(n.carried[q][i]));  // as it is worked, and as carried on
    reach[i] = reach[i].lo <= reach[i].hi ? hull(reach[i], v) : v;
  }
  IntervalValue accepted = as_accepted(reach, value, t);
  // A unit vector's components and a cosine stay within [−1, 1] whatever the tolerance
  // (abs:0.05 does not make 1.04 a cosine), but for the key's own values (keep_values).
  if (natural && !s->mistaken && (unit_kind(d.quantity(q).id.kind) || cosine_kind(d.quantity(q).id.kind))) {
    for (int i = 0; i < accepted.size(); ++i) {
      Interval& a = accepted[i];
      a = Interval(std::max(a.lo, -1.0 - slack(1)), std::min(a.hi, 1.0 + slack(1)));
      if (keep_values) a = hull(a, hull(Interval(value[i]), Interval(n.carried[q][i])));
    }
  }
  return accepted;
}

IntervalValue as_accepted(IntervalValue reach, const Value& value, const Tolerance& t) {
  for (int i = 0; i < reach.size(); ++i) {
    const double v = value[i];
    if (reach[i].lo > reach[i].hi) continue;  // nothing the problem allows: nothing accepted
    reach[i] = t.mode == Tolerance::Mode::Rounding ? widen(written(reach[i], t.digits), slack(v))
                                                   : widen(reach[i], half_width(t, v) + slack(v));
  }
  return reach;
}

void join(IntervalValue& a, const IntervalValue& b) {
  if (a.kind != b.kind) return;
  for (int i = 0; i < a.size(); ++i) {
    if (b[i].lo <= b[i].hi) a[i] = hull(a[i], b[i]);  // an empty range (cut away whole) adds nothing
  }
}

bool within(const Value& v, const IntervalValue& r) {
  if (v.kind != r.kind) return false;
  for (int i = 0; i < v.size(); ++i) {
    if (!r[i].contains(v[i])) return false;
  }
  return true;
}

double width(const IntervalValue& r) {
  double w = 0;
  for (int i = 0; i < r.size(); ++i) w = std::max(w, r[i].hi - r[i].lo);
  return w;
}

}  // namespace shadestep
