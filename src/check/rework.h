// A derivation worked again on other numbers: the trees of a derivation solved once (its
// shape) evaluated with a student's answers bound in, carried exactly or rounded as by
// hand, without solving again. Marking a class needs the same few shapes (the key, and the
// key with each mistake) worked on every student's numbers.
#pragma once

#include <optional>
#include <vector>

#include "derive/derivation.h"

namespace shadestep {

// The numbers of each quantity of a derivation, by QuantityId, as Quantity holds them.
struct Numbers {
  std::vector<Value> value, carried;
  std::vector<char> bound;
  // By QuantityId, what a bound quantity's number stands for: half a unit of the last place
  // written, per component (0.005 for 2.46, which stands for every number in [2.455, 2.465]);
  // null where none. It points into the student's answers, which outlive it. Empty for a
  // derivation on no one's numbers.
  std::vector<const Value*> spread;
};

// A derivation's own numbers.
Numbers numbers_of(const Derivation& d);

// The numbers the solver would give shape's problem with bound[q] (by shape's QuantityId;
// null where nothing is bound) in place of its steps' values, carried as `carry` says
// (rounded to `decimals` under displayed): each step's tree evaluated in order, as the
// builder does. Nothing when one of the shape's choices (Choice) would go the other way on
// those numbers, or a value is not finite: then only the solver can say what follows.
// spread[q], where given, is what bound[q] stands for: Numbers::spread, moved in.
std::optional<Numbers> rework(const Derivation& shape, const std::vector<const Value*>& bound, Carry carry,
                              int decimals, std::vector<const Value*> spread = {});

}  // namespace shadestep
