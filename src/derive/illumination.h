// The Phong illumination model at one point, as derivation steps.
#pragma once

#include <string>

#include "derive/derivation.h"
#include "derive/givens.h"
#include "problem/spec.h"

namespace shadestep {

// Where the model is applied: the technique and the point ("A", "P"), the unit normal
// there, and how the sentences name the place ("at vertex A").
struct LitPoint {
  Technique technique;
  Place place;
  std::string label;          // the id's point: "A" gives gouraud.I_A
  QuantityId normal;          // the step holding the unit normal
  std::string normal_symbol;  // its symbol, "\\hat{N}_{A}"
  std::string where;          // "at vertex A"
  MaybeQuantity position{};   // where the point is, when a point light or the eye's position needs it
};

// Adds N̂·L̂, R̂ and R̂·V̂ for each light, then the intensity
//   I = I_a k_a + Σ I_l/(d+K) [k_d (N̂·L̂) + k_s (R̂·V̂)^n],
// or f I_l [...] with f = 1/(a0 + a1 d + a2 d²) for a point light at distance d. For a point
// light it first adds L = p_light − p, d = |L| and L̂ = L/d at the point, and for an eye
// position V = p_eye − p and V̂.
// The clamps are nodes of the tree: each light's terms are zero where N̂·L̂ ≤ 0 (the light
// is behind the surface: no R̂ is derived for it there), and (R̂·V̂)^n becomes max(0, R̂·V̂)^n
// (a reflection pointing away from the eye). The sentences saying which terms a clamp
// took out are read from the tree. With k_s = 0 there is no specular term and no R̂.
// Returns the intensity step.
QuantityId illuminate(DerivationBuilder& b, const Problem& p, const Givens& g, const LitPoint& at,
                      const std::string& title);

}  // namespace shadestep
