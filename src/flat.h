// Flat shading: one intensity per polygon, from its own normal; for the problem's point, as derivation steps.
#pragma once

#include "derivation.h"
#include "spec.h"

namespace shadestep {

// Adds the flat.* steps; returns the intensity at the point.
double shade_flat(Derivation& d, const Problem& p);

}  // namespace shadestep
