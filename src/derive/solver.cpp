#include "derive/solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "derive/flat.h"
#include "derive/gouraud.h"
#include "derive/phong.h"
#include "derive/givens.h"
#include "derive/vertex_normals.h"
#include "problem/error.h"
#include "problem/suggest.h"
#include "text/quote.h"
#include "text/rich_text.h"

namespace shadestep {

namespace q = quantities;

Problem apply_options(Problem p, const SolveOptions& o) {
  if (o.decimals) p.decimals = *o.decimals;
  if (o.carry) p.carry = *o.carry;
  if (o.weights) p.weights = *o.weights;
  return p;
}

namespace {

QuantityId given(DerivationBuilder& b, Kind kind, std::string symbol, Value v, int light = 0) {
  return b.given({Technique::Given, kind, Place::None, "", light}, std::move(symbol), v);
}

// The data of the problem, bound as given quantities, then the unit light and eye vectors.
Givens derive_given(DerivationBuilder& b, const Problem& p) {
  ExprPool& e = b.e();
  Givens g;
  for (const auto& f : p.faces) {
    const StepId N{Technique::Given, Kind::N, Place::Face, f.name};
    if (f.given != Face::Given::Vertices) {
      g.normal[f.name] = b.given(N, named_symbol("N", f.name), Value::vector(f.normal));
      continue;
    }
    // Newell's method: N = Σ P_i × P_(i+1), twice the polygon's vector area.
    std::vector<QuantityId> corners;
    for (size_t i = 0; i < f.corners.size(); ++i) {
      const StepId corner{Technique::Given, Kind::Corner, Place::Face, f.name, 0, static_cast<int>(i + 1)};
      corners.push_back(b.given(corner, q::subscript("P", latex_name(f.name) + "," + std::to_string(i + 1)),
                                Value::vector(f.corners[i])));
    }
    std::vector<ExprId> terms;
    for (size_t i = 0; i < corners.size(); ++i) {
      terms.push_back(e.cross(e.ref(corners[i]), e.ref(corners[(i + 1) % corners.size()])));
    }
    g.normal[f.name] =
        b.step(N,
               fmt::format("The normal of polygon {} from its vertices, taken counter-clockwise as seen "
                           "from the front, by Newell's method: the sum of the cross products of "
                           "consecutive vertices.", f.name),
               named_symbol("N", f.name), e.add(terms));
  }
  for (const auto& v : p.vertices) {
    if (v.normal) {
      g.normal[v.name] =
          b.given({Technique::Given, Kind::N, Place::Vertex, v.name}, named_symbol("N", v.name), Value::vector(*v.normal));
    }
  }
  std::vector<QuantityId> L;
  for (size_t k = 0; k < p.lights.size(); ++k) {
    const std::string li = q::light_index(p, k);
    const int light = light_number(p.lights.size(), k);
    L.push_back(given(b, Kind::L, q::subscript("L", li), Value::vector(p.lights[k].direction), light));
    g.Il.push_back(given(b, Kind::Il, li.empty() ? "I_l" : "I_{l," + li + "}", p.lights[k].intensity, light));
  }
  g.specular = p.has_specular();
  g.blinn = p.specular == Specular::Blinn;
  const QuantityId V = p.viewer ? given(b, Kind::V, "V", Value::vector(*p.viewer)) : 0;
  g.Ia = given(b, Kind::Ia, "I_a", p.ambient);
  g.ka = given(b, Kind::ka, "k_a", p.material.ka);
  g.kd = given(b, Kind::kd, "k_d", p.material.kd);
  g.ks = given(b, Kind::ks, "k_s", p.material.ks);
  g.n = given(b, Kind::n, "n", Value::number(p.material.n));
  g.d = given(b, Kind::d, "d", Value::number(p.attenuation.d));
  g.K = given(b, Kind::K, "K", Value::number(p.attenuation.K));
  g.u = given(b, Kind::u, "u", Value::number(p.point.edges[0].ratio));
  g.w = given(b, Kind::w, "w", Value::number(p.point.edges[1].ratio));
  g.t = given(b, Kind::t, "t", Value::number(p.point.span_ratio));

  for (size_t k = 0; k < p.lights.size(); ++k) {
    g.Lhat.push_back(b.step({Technique::Given, Kind::Lhat, Place::None, "", light_number(p.lights.size(), k)},
                            p.lights.size() > 1
                                ? fmt::format("The unit vector towards light {}: its direction divided by its length.", k + 1)
                                : "The unit vector towards the light: its direction divided by its length.",
                            q::Lhat_symbol(p, k), e.unit(e.ref(L[k]))));
  }
  if (g.specular) {
    g.Vhat = b.step({Technique::Given, Kind::Vhat, Place::None, ""}, "The unit vector towards the eye, likewise.", "\\hat{V}",
                    e.unit(e.ref(V)));
  } else if (p.specular != Specular::None) {
    // Nothing is derived to be thrown away: without a specular term neither the eye nor
    // the reflected rays play a part.
    b.remark(fmt::format("{}: there is no specular term, so neither the direction of the eye nor the reflected "
                         "rays are needed.", math("k_s = 0")));
  }
  return g;
}

// The data the file wrote as expressions ("1/sqrt(3)") print rounded in the formulas, as
// results do; Given prints them as written.
void mark_written(DerivationBuilder& b, const Problem& p) {
  auto mark = [&](const StepId& id, const std::vector<std::string>& pointers) {
    const bool written = std::any_of(pointers.begin(), pointers.end(),
                                     [&](const std::string& ptr) { return p.has_expression(ptr); });
    if (const auto q = b.find(id); written && q) b.mark_written(*q);
  };
  auto given_id = [](Kind kind, int light = 0) { return StepId{Technique::Given, kind, Place::None, "", light}; };
  for (const auto& f : p.faces) {
    const StepId N{Technique::Given, Kind::N, Place::Face, f.name};
    if (f.given == Face::Given::Normal) mark(N, {f.pointer + "/normal"});
    if (f.given == Face::Given::Plane) mark(N, {f.pointer + "/plane/0", f.pointer + "/plane/1", f.pointer + "/plane/2"});
    for (size_t i = 0; i < f.corners.size(); ++i) {
      mark({Technique::Given, Kind::Corner, Place::Face, f.name, 0, static_cast<int>(i + 1)},
           {f.pointer + "/vertices/" + std::to_string(i)});
    }
  }
  for (const auto& v : p.vertices) mark({Technique::Given, Kind::N, Place::Vertex, v.name}, {v.pointer + "/normal"});
  for (size_t k = 0; k < p.lights.size(); ++k) {
    const int light = light_number(p.lights.size(), k);
    mark(given_id(Kind::L, light), {p.lights[k].pointer + "/direction"});
    mark(given_id(Kind::Il, light), {p.lights[k].pointer + "/intensity"});
  }
  mark(given_id(Kind::V), {"/viewer"});
  mark(given_id(Kind::Ia), {"/ambient"});
  mark(given_id(Kind::ka), {"/material/ka"});
  mark(given_id(Kind::kd), {"/material/kd"});
  mark(given_id(Kind::ks), {"/material/ks"});
  mark(given_id(Kind::n), {"/material/n"});
  mark(given_id(Kind::d), {"/attenuation/d"});
  mark(given_id(Kind::K), {"/attenuation/K"});
  mark(given_id(Kind::u), {p.point.edges[0].pointer + "/ratio"});
  mark(given_id(Kind::w), {p.point.edges[1].pointer + "/ratio"});
  mark(given_id(Kind::t), {p.point.pointer + "/span_ratio"});
}

}  // namespace

Derivation solve(const Problem& problem, const SolveOptions& options) {
  const Problem p = apply_options(problem, options);
  DerivationBuilder b(p.decimals, p.carry);
  b.set_title(p.title);
  b.bind(options.bound);
  b.set_rewrite(mistake_rewrite(options.mistake));
  const Givens g = derive_given(b, p);
  mark_written(b, p);
  for (Technique t : p.techniques) {
    switch (t) {
      case Technique::Flat: b.result(t, shade_flat(b, p, g)); break;
      case Technique::Gouraud: b.result(t, shade_gouraud(b, p, g)); break;
      case Technique::Phong: b.result(t, shade_phong(b, p, g)); break;
      case Technique::Given: break;
    }
  }
  Derivation d = std::move(b).build();
  for (const auto& s : d.steps()) {
    const Value& v = d.value(s);
    for (int i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        throw InputError(p.file, "", fmt::format("step {} has no finite value", d.name(s)));
      }
    }
  }
  return d;
}

std::string resolve_step_id(const std::string& written, const Derivation& d, const std::string& point_name) {
  std::string id = written;
  if (written == "flat" || written == "gouraud" || written == "phong") id = written + ".I_" + point_name;
  return d.find_step(id) ? id : "";
}

std::vector<std::string> validate_checking(const Problem& p, const Derivation& key) {
  std::vector<std::string> ids, required;
  for (const auto& s : key.steps()) ids.push_back(key.name(s));
  if (p.checking.required) {
    for (const auto& w : *p.checking.required) {
      const std::string id = resolve_step_id(w.id, key, p.point.name);
      if (id.empty()) {
        throw InputError(p.file, w.pointer, fmt::format("there is no step {}{}", quote(w.id), did_you_mean(w.id, ids)));
      }
      if (std::find(required.begin(), required.end(), id) != required.end()) {
        throw InputError(p.file, w.pointer, fmt::format("step {} is listed twice", quote(id)));
      }
      required.push_back(id);
    }
  } else {
    for (const auto& [t, q] : key.results()) required.push_back(key.quantity(q).name);
  }
  std::map<std::string, double> marks;
  for (const auto& id : required) marks[id] = 1;
  for (const auto& [w, m] : p.checking.weights) {
    const std::string id = resolve_step_id(w.id, key, p.point.name);
    if (!marks.count(id)) {
      throw InputError(p.file, w.pointer,
                       fmt::format("{} is not a required step{}", quote(w.id), did_you_mean(w.id, required)));
    }
    marks[id] = m;
  }
  double total = 0;
  for (const auto& [id, m] : marks) total += m;
  if (total <= 0) throw InputError(p.file, p.checking.weights_pointer, "the required steps carry no marks at all");
  return required;
}

}  // namespace shadestep
