// The given quantities every technique reads, bound once by the solver, and the symbols
// the techniques share.
#pragma once

#include <algorithm>
#include <array>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "derive/derivation.h"
#include "problem/spec.h"
#include "text/latex.h"

namespace shadestep {

// One point of the polygon as the techniques shade it: where it is, the ratios that place it,
// and the weights its interpolations follow (the linear ones for a point placed by coordinates).
struct ShadedPoint {
  const SamplePoint* point = nullptr;
  size_t index = 0;             // its place among the points
  MaybeQuantity u{}, w{}, t{};  // AQ/AB, BR/BC, QP/QR: given, or found from where P is (placement.h)
  // P = αA + βB + γC (barycentric or centroid): the weights, given, in the order of
  // point->triangle; the techniques interpolate in one step with them, and u, w, t are none.
  std::array<MaybeQuantity, 3> weight{};
  bool say_linear = false;  // its interpolations say that the notes' weights do not apply
  Weights weights = Weights::Linear;
  // With several points: the point each vertex was first lit for, so that a later point can
  // say whose work it reuses; null for the first point and for a problem of one point.
  const std::map<std::string, std::string>* first_lit_for = nullptr;
  // The point whose flat shading this one shares (the same polygon), or "".
  std::string flat_as;
};

struct Givens {
  std::vector<MaybeQuantity> Lhat;            // per light: the unit vector towards it (none for a point light)
  std::vector<QuantityId> Il;                 // per light: its intensity
  std::vector<MaybeQuantity> light_position;  // per light: where a point light is (none for a light at infinity)
  MaybeQuantity Vhat{};                       // the unit vector towards the eye at infinity (with a specular term)
  MaybeQuantity eye{};                        // or the eye's position
  QuantityId Ia = 0, ka = 0, kd = 0, ks = 0, n = 0;
  MaybeQuantity d{}, K{}, a0{}, a1{}, a2{};    // attenuation: by d + K, or by the distance to a point light
  std::map<std::string, QuantityId> position;  // a vertex's position, where the problem needs positions
  std::vector<ShadedPoint> points;             // the points of the polygon, in the order of the problem
  std::map<std::string, QuantityId> normal;    // a face's normal (given or by Newell) or a vertex's given normal
  bool specular = true;                        // a specular term, not zero in every channel
  bool blinn = false;                          // the specular term by Blinn's halfway vector

  // The position of vertex `name` (or of the single point), or none when the problem needs none.
  MaybeQuantity position_of(const std::string& name) const {
    const auto it = position.find(name);
    return it == position.end() ? std::nullopt : MaybeQuantity(it->second);
  }
};

// Binds a datum of the problem, read from the numbers at `pointers` (a vector's pointer covers
// its three numbers). Data the file wrote as expressions ("1/sqrt(3)") print rounded in the
// formulas, as results do; Given prints them as written.
inline QuantityId bind(DerivationBuilder& b, const Problem& p, const StepId& id, std::string symbol, Value v,
                       std::initializer_list<std::string> pointers) {
  const QuantityId q = b.given(id, std::move(symbol), v);
  if (std::any_of(pointers.begin(), pointers.end(), [&](const std::string& at) { return p.has_expression(at); })) {
    b.mark_written(q);
  }
  return q;
}

namespace quantities {

// The symbol of a ratio that places point s: "u", or "u_{P}" when the problem has several points.
inline std::string ratio_symbol(const Problem& p, const SamplePoint& s, const std::string& base) {
  return p.several_points ? base + "_{" + latex_name(s.name) + "}" : base;
}

// ",k" inside a subscript, or "_k" on a bare symbol, when there are several lights.
inline std::string light_index(const Problem& p, size_t k) { return p.lights.size() > 1 ? std::to_string(k + 1) : ""; }
inline std::string subscript(const std::string& base, const std::string& sub) {
  return sub.empty() ? base : base + "_{" + sub + "}";
}
inline std::string Lhat_symbol(const Problem& p, size_t k) { return subscript("\\hat{L}", light_index(p, k)); }
// Where a point is, a point light is and the eye is: p_A, p_light, p_eye.
inline std::string position_symbol(const std::string& latex_point) { return "\\mathbf{p}_{" + latex_point + "}"; }
inline std::string light_position_symbol(const Problem& p, size_t k) {
  const std::string li = light_index(p, k);
  return position_symbol(li.empty() ? "\\mathrm{light}" : "\\mathrm{light}," + li);
}
inline const char* eye_position_symbol() { return "\\mathbf{p}_{\\mathrm{eye}}"; }
// The symbols of the corners of faces given by their vertices: the vertex's name when a
// vertex of the problem is at that corner (the first such), else C_1, C_2, … (C_{top,1} when
// several faces are given by their corners), so that no corner is written like the point P.
// Made once per problem: a mesh of thousands of faces asks it of every corner.
class CornerSymbols {
 public:
  CornerSymbols() = default;  // for a problem with no such face
  explicit CornerSymbols(const Problem& p)
      : several_(std::count_if(p.faces.begin(), p.faces.end(),
                               [](const Face& g) { return g.given == Face::Given::Vertices; }) > 1) {
    for (const Vertex& v : p.vertices) {
      if (v.position) at_.emplace(std::array{v.position->x, v.position->y, v.position->z}, &v.name);
    }
  }
  std::string operator()(const Face& f, size_t i) const {
    const Vec3& c = f.corners[i];
    if (const auto v = at_.find(std::array{c.x, c.y, c.z}); v != at_.end()) return latex_name(*v->second);
    return "C_{" + (several_ ? latex_name(f.name) + "," : std::string()) + std::to_string(i + 1) + "}";
  }

 private:
  bool several_ = false;
  std::map<std::array<double, 3>, const std::string*> at_;  // a position: the first vertex there
};
// The distance from a point to a point light: d_P, as Hearn and Baker's f(d) has it, but r_P
// when the problem gives the notes' constants d and K, so that their d is never read as it.
inline const char* distance_symbol(const Problem& p) {
  return p.attenuation.form == Attenuation::Form::Notes ? "r" : "d";
}

}  // namespace quantities

}  // namespace shadestep
