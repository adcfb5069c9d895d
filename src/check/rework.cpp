#include "check/rework.h"

#include <algorithm>
#include <cmath>

#include "text/numbers.h"

namespace shadestep {

Numbers numbers_of(const Derivation& d) {
  Numbers n;
  const size_t count = d.quantities().size();
  n.value.reserve(count);
  n.carried.reserve(count);
  n.bound.reserve(count);
  for (const Quantity& q : d.quantities()) {
    n.value.push_back(q.value);
    n.carried.push_back(q.carried);
    n.bound.push_back(q.bound);
  }
  return n;
}

std::optional<Numbers> rework(const Derivation& shape, const std::vector<const Value*>& bound, Carry carry,
                              int decimals, std::vector<const Value*> spread) {
  const size_t count = shape.quantities().size();
  Numbers n;
  n.value.resize(count);
  n.carried.resize(count);
  n.bound.assign(count, 0);
  const auto lookup = [&n](QuantityId r) -> const Value& { return n.carried[r]; };
  // Each choice is tested as soon as what it looks at is worked out, so that numbers which
  // take one the other way (a student's, on a shape solved for another's) stop there; the
  // solver records them in about that order, and any left are tested at the end.
  const std::vector<Choice>& choices = shape.choices();
  size_t next = 0;
  for (QuantityId q = 0; q < count; ++q) {
    for (; next < choices.size() && std::max(choices[next].a, choices[next].b) < q; ++next) {
      if (!holds(choices[next], n.carried)) return std::nullopt;
    }
    const Quantity& quantity = shape.quantity(q);
    if (quantity.given) {  // data: never bound, never rounded
      n.value[q] = n.carried[q] = quantity.value;
      continue;
    }
    const Value v = without_noise(evaluate<double>(shape.pool(), shape.step_of(q)->formula, lookup));
    for (int i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) return std::nullopt;  // the solver refuses it
    }
    n.value[q] = v;
    if (bound[q]) {
      n.carried[q] = *bound[q];
      n.bound[q] = 1;
    } else {
      n.carried[q] = v;
      if (carry == Carry::Displayed) {
        for (int i = 0; i < v.size(); ++i) n.carried[q][i] = round_to(v[i], decimals);
      }
    }
  }
  for (; next < choices.size(); ++next) {
    if (!holds(choices[next], n.carried)) return std::nullopt;
  }
  n.spread = std::move(spread);
  return n;
}

}  // namespace shadestep
