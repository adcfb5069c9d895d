#include "derive/point_model.h"

#include "derive/solver.h"
#include "text/numbers.h"

namespace shadestep {

namespace {

Derivation single_point(const Problem& p, const std::string& point, const Vec3& normal,
                        const std::optional<Vec3>& position, Carry carry) {
  Problem s = p;
  s.faces.clear();
  s.vertices.clear();
  s.techniques = {Technique::Lighting};
  s.point = SamplePoint{};
  s.point.name = point;
  s.point.normal = normal;
  s.point.position = position;
  s.points = {s.point};
  s.several_points = false;
  s.carry = carry;
  s.components = false;
  s.checking = Checking{};
  s.written.clear();
  return solve(s);
}

}  // namespace

PointModel::PointModel(const Problem& p, const std::string& point, const Vec3& nhat0, const std::optional<Vec3>& pos0,
                       Carry carry)
    : d_(single_point(p, point, nhat0, pos0, carry)), rounded_(carry == Carry::Displayed) {
  const std::string& P = point;
  nhat_ = *d_.find(StepId{Technique::Lighting, Kind::Nhat, Place::Point, P});
  first_ = d_.index(*d_.step_of(nhat_)) + 1;
  if (pos0) position_ = *d_.find(StepId{Technique::Given, Kind::Pos, Place::Point, P});
  result_ = *d_.result(Technique::Lighting);
  for (const auto& q : d_.quantities()) values_.push_back(q.carried);
}

Value PointModel::at(const Vec3& nhat, const Vec3* pos) {
  values_[nhat_] = Value::vector(nhat);
  if (position_) values_[*position_] = Value::vector(*pos);
  const auto lookup = [this](QuantityId q) { return values_[q]; };
  const std::vector<Step>& steps = d_.steps();
  for (size_t i = first_; i < steps.size(); ++i) {
    Value v = without_noise(evaluate<double>(d_.pool(), steps[i].formula, lookup));  // as the builder does
    if (rounded_) {
      for (int c = 0; c < v.size(); ++c) v[c] = round_to(v[c], d_.decimals());
    }
    values_[steps[i].quantity] = v;
  }
  return values_[result_];
}

}  // namespace shadestep
