// Linear interpolation along an edge or a scan line, under either weight convention.
#pragma once

#include <string>

#include "derivation.h"
#include "spec.h"

namespace shadestep {

// One interpolated step: between the quantities `from` and `to` (at the points named
// from_name and to_name) by the ratio `ratio`, which is from_name→point over the span.
struct Interpolation {
  std::string id, technique, title, symbol;
  std::string from, to;            // the ids of the end values
  std::string from_name, to_name;  // "A", "B"
  std::string ratio;               // the id of the ratio, e.g. given.u
  std::string ratio_words;         // "AQ/AB"
  bool explain_convention = false; // say once, at the first interpolation, which end gets which weight
};

// Adds the step
//   linear: (1 − u) from + u to      (the point moves from `from` to `to` as u goes 0 → 1)
//   notes:  u from + (1 − u) to      (as the notes and Rogers write it)
// and, under notes when explain_convention is set, a remark saying which end gets which
// weight, so that no reader takes the notes' formula for plain linear interpolation.
void interpolate(Derivation& d, Weights weights, const Interpolation& what);

}  // namespace shadestep
