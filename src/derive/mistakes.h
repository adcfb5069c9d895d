// The mistakes students make on shading problems. Each is a rewrite of the formulas it
// touches, registered beside the sentence that explains it: the solver builds the
// derivation with one rewrite switched on, so that the checker can recognise a wrong
// answer and name its cause.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "derive/derivation.h"

namespace shadestep {

enum class Mistake {
  None,
  UnnormalizedNormal,     // a face or vertex normal used without dividing by its length
  UnnormalizedView,       // V used without dividing by its length
  UnnormalizedLight,      // L used without dividing by its length
  SwappedWeights,         // u and 1 − u interchanged in an interpolation
  MissingAmbient,         // I_a k_a left out
  ReflectionSign,         // R = L − 2(N·L)N
  MissingExponent,        // R·V in place of (R·V)^n
  UnclampedSpecular,      // a negative R·V raised to the power n instead of dropping the term
  SpecularBehind,         // the specular term kept for a light behind the surface
  HalfwayVector,          // Blinn's N·H, H = (L+V)/|L+V|, in place of R·V
  InterpolatedIntensity,  // Phong answered with the Gouraud value
  NoRenormalize,          // the interpolated Phong normal used without renormalising it
  PhongForBlinn,          // Phong's R·V, R = 2(N·L)N − L, in place of Blinn's N·H
  WrongLength,            // a vector divided by a length worked out for another vector
  FaceNormalAtVertices,   // the polygon's own normal used at each of its vertices
};

// Every mistake but None, in the order the checker tries them (and names them on a tie).
const std::vector<Mistake>& all_mistakes();

// The stable code printed in reports: "unnormalized-view".
std::string mistake_code(Mistake m);

// One sentence, without numbers, saying what the mistake is.
std::string mistake_summary(Mistake m);

// The rewrite that makes the mistake (null for None).
Rewrite mistake_rewrite(Mistake m);

// The sentence a student reads when their value of step `id` matches the derivation
// `wrong`, worked with mistake m, with the numbers of the problem (from the key's trees).
// `carried`, when given, holds wrong's carried values in place of its own (its trees worked
// on a student's numbers).
std::string explain_mistake(Mistake m, const Derivation& key, const Derivation& wrong, QuantityId id,
                            const std::vector<Value>* carried = nullptr);

}  // namespace shadestep
