// Where P is on its polygon when the problem gives its screen coordinates or barycentric
// weights: the ratios u = AQ/AB, w and t = QP/QR as steps, found from them.
#pragma once

#include "derive/derivation.h"
#include "derive/givens.h"
#include "problem/spec.h"

namespace shadestep {

// Binds the coordinates or weights and adds the steps screen.u_Q, screen.x_Q, screen.u_R,
// screen.x_R and screen.t_P (or barycentric.u_Q, .u_R and .t_P); sets g.u, g.w and g.t to
// them. For a point placed by its ratios it binds them as given data.
void place_point(DerivationBuilder& b, const Problem& p, Givens& g);

}  // namespace shadestep
