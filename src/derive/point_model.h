// The illumination model at any point of a surface, fast: the derivation of the light at a
// single point with the problem's lights, eye and material, solved once, and its steps'
// own formulas evaluated again for each unit normal and position. The clamps are nodes of
// those formulas, so a light behind the surface or a reflection away from the eye drops
// out at each point as in a derivation solved there.
#pragma once

#include <optional>
#include <vector>

#include "derive/derivation.h"
#include "problem/spec.h"

namespace shadestep {

class PointModel {
 public:
  // Solved first at point `point`'s unit normal nhat0 (and position pos0, when the problem
  // needs positions), where the derivation found the model to work (phong.Nhat_P). Under
  // carry: displayed every step of the model is carried rounded, as in a derivation.
  PointModel(const Problem& p, const std::string& point, const Vec3& nhat0, const std::optional<Vec3>& pos0,
             Carry carry);

  // The intensity where the unit normal is nhat (used as it is, not normalised again) and
  // the point at *pos (null when the problem needs no positions).
  Value at(const Vec3& nhat, const Vec3* pos);

 private:
  Derivation d_;
  QuantityId nhat_ = 0, result_ = 0;
  MaybeQuantity position_;  // where the point is, when the problem needs positions
  size_t first_ = 0;        // the steps after the unit normal: those evaluated again
  bool rounded_ = false;
  std::vector<Value> values_;
};

}  // namespace shadestep
