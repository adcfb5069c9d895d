#include "derive/solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>

#include "derive/flat.h"
#include "derive/givens.h"
#include "derive/gouraud.h"
#include "derive/phong.h"
#include "derive/placement.h"
#include "derive/scanlines.h"
#include "derive/single_point.h"
#include "derive/vertex_normals.h"
#include "problem/error.h"
#include "problem/suggest.h"
#include "problem/technique_info.h"
#include "text/quote.h"
#include "text/rich_text.h"

namespace shadestep {

namespace q = quantities;

Problem apply_options(Problem p, const SolveOptions& o) {
  if (o.decimals) p.decimals = *o.decimals;
  if (o.carry) p.carry = *o.carry;
  if (o.weights) {
    // The coordinates fix the weights of a point they place (the solver decides per point).
    const auto located = [](const SamplePoint& s) { return s.placement != Placement::Ratios; };
    const bool any = std::any_of(p.points.begin(), p.points.end(), located);
    const bool all = std::all_of(p.points.begin(), p.points.end(), located);
    p.weights = all ? Weights::Linear : *o.weights;
    p.notes_weights_ignored = any && *o.weights == Weights::Notes;
  }
  return p;
}

namespace {

QuantityId given(DerivationBuilder& b, const Problem& p, Kind kind, std::string symbol, Value v,
                 const std::string& pointer, int light = 0) {
  return bind(b, p, {Technique::Given, kind, Place::None, "", light}, std::move(symbol), v, {pointer});
}

// The position of vertex v, given data bound once (a face's named corner, or where the model needs it).
QuantityId vertex_position(DerivationBuilder& b, const Problem& p, const Vertex& v) {
  const StepId id{Technique::Given, Kind::Pos, Place::Vertex, v.name};
  if (const auto found = b.find(id)) return *found;
  return bind(b, p, id, q::position_symbol(latex_name(v.name)), Value::vector(*v.position), {v.pointer + "/position"});
}

// The faces whose normals a technique reads: flat shading the face of each point, Gouraud
// and Phong the faces at a vertex the points' edges end at that takes its normal from them.
// Worked out once: a mesh may have thousands of faces, each at several vertices.
// Sorted, each once, for binary_search.
std::vector<std::string_view> faces_whose_normal_is_read(const Problem& p) {
  std::vector<std::string_view> read;
  for (Technique t : p.techniques) {
    if (t == Technique::Flat) {
      for (const SamplePoint& s : p.points) read.push_back(s.face);
    } else if (t == Technique::Gouraud || t == Technique::Phong) {
      for (const auto& name : p.edge_vertices()) {
        const Vertex& v = p.vertex(name);
        if (!v.normal) read.insert(read.end(), v.faces.begin(), v.faces.end());
      }
    }
  }
  std::sort(read.begin(), read.end());
  read.erase(std::unique(read.begin(), read.end()), read.end());
  return read;
}

// The normals given: each polygon's (from its vertices by Newell's method, where a technique
// reads it), the vertices' own, and a single point's.
void bind_normals(DerivationBuilder& b, const Problem& p, Givens& g) {
  ExprPool& e = b.e();
  // What only faces given by their corners need, made when there are some.
  const bool by_corners =
      std::any_of(p.faces.begin(), p.faces.end(), [](const Face& f) { return f.given == Face::Given::Vertices; });
  const std::vector<std::string_view> read =
      by_corners ? faces_whose_normal_is_read(p) : std::vector<std::string_view>{};
  const q::CornerSymbols corner_symbol = by_corners ? q::CornerSymbols(p) : q::CornerSymbols();
  for (const auto& f : p.faces) {
    const StepId N{Technique::Given, Kind::N, Place::Face, f.name};
    if (f.given != Face::Given::Vertices) {
      const std::string at = f.pointer + (f.given == Face::Given::Normal ? "/normal" : "/plane");
      g.normal[f.name] =
          f.given == Face::Given::Normal
              ? bind(b, p, N, named_symbol("N", f.name), Value::vector(f.normal), {at})
              : bind(b, p, N, named_symbol("N", f.name), Value::vector(f.normal), {at + "/0", at + "/1", at + "/2"});
      continue;
    }
    if (!std::binary_search(read.begin(), read.end(), std::string_view(f.name)))
      continue;  // Given lists its corners; nothing is worked from them
    // Newell's method: N = Σ P_i × P_(i+1), twice the polygon's vector area.
    std::vector<QuantityId> corners;
    for (size_t i = 0; i < f.corners.size(); ++i) {
      if (!f.corner_vertices.empty()) {  // a named vertex: its position, bound once
        corners.push_back(vertex_position(b, p, p.vertex(f.corner_vertices[i])));
        continue;
      }
      const StepId corner{Technique::Given, Kind::Corner, Place::Face, f.name, 0, static_cast<int>(i + 1)};
      corners.push_back(bind(b, p, corner, corner_symbol(f, i), Value::vector(f.corners[i]),
                             {f.pointer + "/vertices/" + std::to_string(i)}));
    }
    std::vector<ExprId> terms;
    for (size_t i = 0; i < corners.size(); ++i) {
      terms.push_back(e.cross(e.ref(corners[i]), e.ref(corners[(i + 1) % corners.size()])));
    }
    g.normal[f.name] =
        b.step(N,
               fmt::format("The normal of polygon {} from its vertices{}, taken counter-clockwise as seen "
                           "from the front, by Newell's method: the sum of the cross products of "
                           "consecutive vertices.",
                           f.name, f.corner_vertices.empty() ? "" : " " + and_list(f.corner_vertices)),
               named_symbol("N", f.name), e.add(terms));
  }
  for (const auto& v : p.vertices) {
    if (v.normal) {
      g.normal[v.name] = bind(b, p, {Technique::Given, Kind::N, Place::Vertex, v.name}, named_symbol("N", v.name),
                              Value::vector(*v.normal), {v.pointer + "/normal"});
    }
  }
  if (p.single_point()) {
    const std::string& P = p.point.name;
    g.normal[P] = bind(b, p, {Technique::Given, Kind::N, Place::Point, P}, named_symbol("N", P),
                       Value::vector(*p.point.normal), {"/point/normal"});
  }
}

// The positions of the point and of the vertices, where a point light or the eye needs them.
void bind_positions(DerivationBuilder& b, const Problem& p, Givens& g) {
  if (p.needs_positions().empty()) return;
  if (p.single_point()) {
    g.position[p.point.name] =
        bind(b, p, {Technique::Given, Kind::Pos, Place::Point, p.point.name},
             q::position_symbol(latex_name(p.point.name)), Value::vector(*p.point.position), {"/point/position"});
  }
  for (const auto& name : p.edge_vertices()) g.position[name] = vertex_position(b, p, p.vertex(name));
}

// Each light's direction (at infinity) or position, and intensity; returns the directions
// (none for a point light).
std::vector<MaybeQuantity> bind_lights(DerivationBuilder& b, const Problem& p, Givens& g) {
  std::vector<MaybeQuantity> L;
  for (size_t k = 0; k < p.lights.size(); ++k) {
    const Light& l = p.lights[k];
    const std::string li = q::light_index(p, k);
    const int light = light_number(p.lights.size(), k);
    if (l.at_infinity()) {
      L.push_back(
          given(b, p, Kind::L, q::subscript("L", li), Value::vector(l.direction), l.pointer + "/direction", light));
      g.light_position.emplace_back();
    } else {
      L.emplace_back();
      g.light_position.push_back(given(b, p, Kind::LightPos, q::light_position_symbol(p, k), Value::vector(*l.position),
                                       l.pointer + "/position", light));
    }
    g.Il.push_back(
        given(b, p, Kind::Il, li.empty() ? "I_l" : "I_{l," + li + "}", l.intensity, l.pointer + "/intensity", light));
  }
  return L;
}

// The intensities the problem gives at the vertices of P's edges, in place of lighting them;
// in a problem in colour a number applies to every channel.
void bind_intensities(DerivationBuilder& b, const Problem& p) {
  for (const auto& name : p.edge_vertices()) {
    const Vertex& v = p.vertex(name);
    if (!v.intensity) continue;
    const Value I = p.colour() && v.intensity->is_number()
                        ? Value::colour({(*v.intensity)[0], (*v.intensity)[0], (*v.intensity)[0]})
                        : *v.intensity;
    bind(b, p, {Technique::Given, Kind::I, Place::Vertex, name}, named_symbol("I", name), I,
         {v.pointer + "/intensity"});
  }
}

// The ambient light, the material's constants and the attenuation's (none when nothing is lit).
void bind_constants(DerivationBuilder& b, const Problem& p, Givens& g) {
  if (!p.lit) return;
  g.Ia = given(b, p, Kind::Ia, "I_a", p.ambient, "/ambient");
  g.ka = given(b, p, Kind::ka, "k_a", p.material.ka, "/material/ka");
  g.kd = given(b, p, Kind::kd, "k_d", p.material.kd, "/material/kd");
  g.ks = given(b, p, Kind::ks, "k_s", p.material.ks, "/material/ks");
  g.n = given(b, p, Kind::n, "n", Value::number(p.material.n), "/material/n");
  const Attenuation& a = p.attenuation;
  if (a.form == Attenuation::Form::None) return;  // the light term is I_l itself
  if (a.form == Attenuation::Form::Notes) {
    g.d = given(b, p, Kind::d, "d", Value::number(a.d), "/attenuation/d");
    g.K = given(b, p, Kind::K, "K", Value::number(a.K), "/attenuation/K");
  } else {
    g.a0 = given(b, p, Kind::a0, "a_0", Value::number(a.a0), "/attenuation/a0");
    g.a1 = given(b, p, Kind::a1, "a_1", Value::number(a.a1), "/attenuation/a1");
    g.a2 = given(b, p, Kind::a2, "a_2", Value::number(a.a2), "/attenuation/a2");
  }
}

// The unit vectors towards each light at infinity and towards the eye given by its direction.
void unit_vectors(DerivationBuilder& b, const Problem& p, Givens& g, const std::vector<MaybeQuantity>& L,
                  MaybeQuantity V) {
  ExprPool& e = b.e();
  for (size_t k = 0; k < p.lights.size(); ++k) {
    if (!p.lights[k].at_infinity()) {  // its direction depends on the point: found there
      g.Lhat.emplace_back();
      continue;
    }
    g.Lhat.push_back(
        b.step({Technique::Given, Kind::Lhat, Place::None, "", light_number(p.lights.size(), k)},
               p.lights.size() > 1
                   ? fmt::format("The unit vector towards light {}: its direction divided by its length.", k + 1)
                   : "The unit vector towards the light: its direction divided by its length.",
               q::Lhat_symbol(p, k), e.unit(e.ref(*L[k]))));
  }
  if (g.specular) {
    if (V) {  // the eye at infinity
      const bool likewise =
          std::any_of(p.lights.begin(), p.lights.end(), [](const Light& l) { return l.at_infinity(); });
      g.Vhat = b.step({Technique::Given, Kind::Vhat, Place::None, ""},
                      likewise ? "The unit vector towards the eye, likewise."
                               : "The unit vector towards the eye: its direction divided by its length.",
                      "\\hat{V}", e.unit(e.ref(*V)));
    }
  } else if (p.specular != Specular::None && p.lit) {
    // Nothing is derived to be thrown away: without a specular term neither the eye nor
    // the reflected rays play a part.
    b.remark(
        fmt::format("{}: there is no specular term, so neither the direction of the eye nor the reflected "
                    "rays are needed.",
                    math("k_s = 0")));
  }
}

// The data of the problem, bound as given quantities, then the unit light and eye vectors.
Givens derive_given(DerivationBuilder& b, const Problem& p) {
  Givens g;
  bind_normals(b, p, g);
  bind_positions(b, p, g);
  const std::vector<MaybeQuantity> L = bind_lights(b, p, g);
  g.specular = p.has_specular();
  g.blinn = p.specular == Specular::Blinn;
  MaybeQuantity V;  // the eye's direction, when it is at infinity
  if (p.viewer) V = given(b, p, Kind::V, "V", Value::vector(*p.viewer), "/viewer");
  if (p.eye && g.specular) g.eye = given(b, p, Kind::Eye, q::eye_position_symbol(), Value::vector(*p.eye), "/eye");
  bind_constants(b, p, g);
  bind_intensities(b, p);
  if (!p.single_point()) {   // the ratios u, w and t that place each point on the polygon
    bool say_linear = true;  // once, at the first point placed by coordinates
    for (const auto& s : p.points) {
      g.points.push_back(place_point(b, p, s, say_linear));
      g.points.back().index = g.points.size() - 1;
      say_linear = say_linear && s.placement == Placement::Ratios;
    }
  }
  unit_vectors(b, p, g, L, V);
  return g;
}

// With several points: which earlier point each one's flat shading is the same as (the same
// polygon, and, when the model needs positions, the same vertices to take the centroid of),
// and the point each vertex is first lit for (first_lit_for, which each point then refers to).
void share_work(const Problem& p, Givens& g, std::map<std::string, std::string>& first_lit_for) {
  if (g.points.size() < 2) return;
  std::map<std::pair<std::string, std::vector<std::string>>, std::string> flat_done;
  for (ShadedPoint& at : g.points) {
    std::vector<std::string> vertices = p.edge_vertices(*at.point);
    for (const auto& v : vertices) first_lit_for.emplace(v, at.point->name);
    std::sort(vertices.begin(), vertices.end());
    if (g.position.empty()) vertices.clear();  // the model is the same all over the polygon
    const auto [it, added] = flat_done.emplace(std::make_pair(at.point->face, vertices), at.point->name);
    if (!added) at.flat_as = it->second;
  }
  for (ShadedPoint& at : g.points) at.first_lit_for = &first_lit_for;
}

}  // namespace

Derivation solve(const Problem& problem, const SolveOptions& options) {
  const Problem p = apply_options(problem, options);
  DerivationBuilder b(p.decimals, p.carry);
  b.set_title(p.title);
  b.bind(options.bound);
  b.set_rewrite(mistake_rewrite(options.mistake), mistake_rewrite(options.also));
  Givens g = derive_given(b, p);
  std::map<std::string, std::string> first_lit_for;
  share_work(p, g, first_lit_for);
  for (Technique t : p.techniques) {
    if (t == Technique::Lighting) b.result(t, shade_lighting(b, p, g));
    for (const ShadedPoint& at : g.points) {  // each point in turn; what they share is derived once
      b.set_polygon(at.point->face);
      switch (t) {
        case Technique::Flat:
          b.result(t, shade_flat(b, p, g, at));
          break;
        case Technique::Gouraud:
          b.result(t, shade_gouraud(b, p, g, at));
          break;
        case Technique::Phong:
          b.result(t, shade_phong(b, p, g, at));
          break;
        case Technique::Lighting:
        case Technique::Given:
        case Technique::Screen:
        case Technique::Barycentric:
        case Technique::Scan:
          break;
      }
    }
  }
  derive_scan_lines(b, p, g, options.max_pixels);  // the incremental method, when asked for
  b.set_several_points(p.several_points);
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

namespace {

// The technique a bare alias names ("gouraud"), or Given for anything else.
Technique technique_of(const std::string& alias) {
  for (const TechniqueInfo& t : kTechniques) {
    if (t.result && alias == t.name) return t.technique;
  }
  return Technique::Given;
}

}  // namespace

std::string resolve_step_id(const std::string& written, const Derivation& d, const std::string& point_name) {
  std::string id = written;
  if (technique_of(written) != Technique::Given) {
    if (d.several_points()) return "";  // which point's? The id must say: gouraud.I_G
    id = written + ".I_" + point_name;
  }
  return d.find_step(id) ? id : "";
}

std::vector<std::string> validate_checking(const Problem& p, const Derivation& key) {
  std::vector<std::string> ids, required;
  for (const auto& s : key.steps()) ids.push_back(key.name(s));
  if (p.checking.required) {
    for (const auto& w : *p.checking.required) {
      const std::string id = resolve_step_id(w.id, key, p.point.name);
      if (id.empty() && key.several_points() && key.result(technique_of(w.id))) {
        throw InputError(p.file, w.pointer,
                         fmt::format("the problem has several points, so name the point: {}",
                                     quote(key.quantity(*key.result(technique_of(w.id))).name)));
      }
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
