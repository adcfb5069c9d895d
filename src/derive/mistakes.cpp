#include "derive/mistakes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

namespace {

// ---- what the explanations read ------------------------------------------------------

// "$I_{Q} = 4.49$": a quantity's symbol and a value as the derivation prints it.
std::string equals(const Derivation& d, QuantityId q, const Value& v) {
  return math(d.quantity(q).symbol + " = " + d.display(v));
}

// The value of node x of d's pool, over d's carried values.
Value value_of(const Derivation& d, ExprId x) {
  return evaluate<double>(d.pool(), x, [&d](QuantityId q) { return d.carried(q); });
}

// Every step that q's value is computed from, q included, through any depth.
std::vector<QuantityId> depends_on(const Derivation& d, QuantityId q) {
  std::vector<QuantityId> out, todo{q};
  while (!todo.empty()) {
    const QuantityId at = todo.back();
    todo.pop_back();
    const Step* s = d.step_of(at);
    if (!s || std::find(out.begin(), out.end(), at) != out.end()) continue;
    out.push_back(at);
    for (QuantityId r : references(d.pool(), s->formula)) todo.push_back(r);
  }
  return out;
}

// The nodes of f (in pool p) for which pick(node) holds, outermost first.
template <class Pick>
void find_nodes(const ExprPool& p, ExprId f, const Pick& pick, std::vector<ExprId>& out) {
  if (pick(p.node(f))) out.push_back(f);
  for (size_t i = 0; i < p.node(f).count; ++i) find_nodes(p, p.arg(f, i), pick, out);
}

std::string n_is(const Derivation& key) {
  const auto n = key.find("given.n");
  return math("n = " + fmt::format("{}", key.carried(*n).num()));
}

// What an explanation reads: the key, the derivation worked with the mistake, and the steps
// of it built with the mistake that the step asked about depends on (never empty).
struct Made {
  const char* summary;  // the entry's summary, for a sentence without numbers
  const Derivation& key;
  const Derivation& wrong;
  const std::vector<const Step*>& steps;
  const std::vector<Value>* carried;  // wrong's carried values worked on a student's numbers, if given
  QuantityId asked;                   // the step asked about, in wrong

  // The key's own step of the same id as a made one, whose tree holds the numbers to quote.
  const Step* key_step(const Step* s) const { return key.find_step(wrong.name(*s)); }
  // The symbols of the made steps, as a list in words.
  std::string symbols() const {
    std::vector<std::string> out;
    for (const Step* s : steps) out.push_back(math(wrong.quantity(*s).symbol));
    return and_list(out);
  }
};

// The names and lengths of the vectors x of the key's x/|x| steps made unnormalised.
void unit_lengths(const Made& made, int extra_decimals, std::vector<std::string>& names,
                  std::vector<std::string>& lengths) {
  const Derivation& key = made.key;
  for (const Step* s : made.steps) {
    const Step* k = made.key_step(s);
    if (!k) continue;
    const ExprPool& p = key.pool();
    const ExprId of = p.arg(k->formula, 0), len = p.arg(k->formula, 1);  // x/|x|
    const std::string symbol = p.node(of).op == Op::Ref ? key.quantity(p.node(of).ref).symbol : "N";
    names.push_back(math(symbol));
    lengths.push_back(math("\\left|" + symbol +
                           "\\right| = " + format_fixed(value_of(key, len).num(), key.decimals() + extra_decimals)));
  }
}

// The cosines the key's clamps of kind gate act on: a negative R·V (Max0), or a light's N·L ≤ 0 (IfLit).
std::vector<std::string> clamped_cosines(const Made& made, Op gate) {
  const Derivation& key = made.key;
  std::vector<std::string> cosines;
  for (const Step* s : made.steps) {
    const Step* k = made.key_step(s);
    if (!k) continue;
    std::vector<ExprId> clamps;
    active_clamps(
        key.pool(), k->formula, [&key](QuantityId q) { return key.carried(q); }, clamps);
    for (ExprId c : clamps) {
      const ExprId arg = key.pool().arg(c, 0);
      if (key.pool().node(c).op != gate || key.pool().node(arg).op != Op::Ref) continue;
      const std::string shown = equals(key, key.pool().node(arg).ref, value_of(key, arg));
      if (std::find(cosines.begin(), cosines.end(), shown) == cosines.end()) cosines.push_back(shown);
    }
  }
  return cosines;
}

// ---- each mistake: its rewrite of the trees and the sentence that explains it ----------

// x when e is x/|x| (a unit vector), else nothing.
std::optional<ExprId> unit_of(const ExprPool& e, ExprId f) {
  if (e.node(f).op != Op::Div) return std::nullopt;
  const ExprId x = e.arg(f, 0), len = e.arg(f, 1);
  if (e.node(len).op != Op::Length) return std::nullopt;
  const ExprId y = e.arg(len, 0);
  const bool same = x == y || (e.node(x).op == Op::Ref && e.node(y).op == Op::Ref && e.node(x).ref == e.node(y).ref);
  return same ? std::optional(x) : std::nullopt;
}

// f rebuilt bottom-up with each node passed through change(pool, node).
template <class Change>
ExprId transform(ExprPool& e, ExprId f, const Change& change) {
  const size_t count = e.node(f).count;
  std::vector<ExprId> args;
  bool changed = false;
  for (size_t i = 0; i < count; ++i) {
    const ExprId a = e.arg(f, i), t = transform(e, a, change);
    changed = changed || t != a;
    args.push_back(t);
  }
  return change(e, changed ? e.rebuild(f, args) : f);
}

bool is_interpolation(const StepId& id) {
  const bool interpolated = id.place == Place::EdgePoint || id.place == Place::Point;
  return interpolated && ((id.technique == Technique::Gouraud && id.kind == Kind::I) ||
                          (id.technique == Technique::Phong && id.kind == Kind::N));
}

ExprId unnormalized_normal(DerivationBuilder& b, const StepId& id, ExprId f) {
  // Vertex normals, flat's face normal and a single point's given normal; not the face
  // normals summed under unit-sum, nor the interpolated normal at P (that is no-renormalize).
  const bool given_normal =
      id.place == Place::Vertex || id.technique == Technique::Flat || id.technique == Technique::Lighting;
  if (id.kind != Kind::Nhat || !given_normal) return f;
  return unit_of(b.e(), f).value_or(f);
}

// When the step asked about is a reflected ray that points the key's way but is not of unit
// length (R = 2(N̂·L)N̂ − L with L not divided by its length is |L| R̂, as the notes' R is
// written without being unit): the sentence that says so, after a space; else "".
std::string reflection_not_unit(const Made& made) {
  const Quantity& q = made.wrong.quantity(made.asked);
  if (q.id.kind != Kind::R) return "";
  const auto k = made.key.find(q.name);
  if (!k) return "";
  // On the key's numbers, as the other sentences quote them: the message depends on the mistake
  // alone, so that a quiz's feedback for a whole range is the same (moodle_bank.cpp).
  const Value &made_R = made.wrong.carried(made.asked), &key_R = made.key.carried(*k);
  if (!made_R.is_vector() || !key_R.is_vector()) return "";
  const Vec3 theirs = made_R.vec(), right = key_R.vec();
  const double length_theirs = length(theirs), length_right = length(right);
  const double close = 0.5 * std::pow(10.0, -made.key.decimals());
  if (length_theirs < 1e-9 || length_right < 1e-9) return "";
  const bool same_way = length(theirs / length_theirs - right / length_right) < close;
  if (!same_way || std::fabs(length_theirs - length_right) < close) return "";
  return fmt::format(
      " So your {} points the right way but is not a unit vector, {}: the reflected ray must be worked from "
      "unit vectors.",
      math(q.symbol), math("\\left|" + q.symbol + "\\right| = " + format_fixed(length_theirs, made.key.decimals())));
}

// The sentence for each of the three unnormalised vectors: the normal, V and L.
std::string explain_unnormalized(const Made& made) {
  std::vector<std::string> names, lengths;
  unit_lengths(made, 0, names, lengths);
  const bool one = names.size() == 1;
  return fmt::format("You used {} without dividing {} by {} length{}, {}.{}", and_list(names), one ? "it" : "them",
                     one ? "its" : "their", one ? "" : "s", and_list(lengths), reflection_not_unit(made));
}

ExprId unnormalized_view(DerivationBuilder& b, const StepId& id, ExprId f) {
  return id.kind == Kind::Vhat ? unit_of(b.e(), f).value_or(f) : f;
}

// L/|L| for a light at infinity, or L/d at a point, d being |L| as a step of its own.
ExprId unnormalized_light(DerivationBuilder& b, const StepId& id, ExprId f) {
  if (id.kind != Kind::Lhat) return f;
  if (const auto x = unit_of(b.e(), f)) return *x;
  return b.e().node(f).op == Op::Div ? b.e().arg(f, 0) : f;
}

ExprId no_renormalize(DerivationBuilder& b, const StepId& id, ExprId f) {
  const bool at_point = id.technique == Technique::Phong && id.kind == Kind::Nhat && id.place == Place::Point;
  return at_point ? unit_of(b.e(), f).value_or(f) : f;
}

std::string explain_no_renormalize(const Made& made) {
  std::vector<std::string> names, lengths;
  unit_lengths(made, 2, names, lengths);
  return fmt::format(
      "You used the interpolated normal {} without dividing it by its length, {}: an average of "
      "unit vectors is shorter than a unit vector, so it must be normalised again.",
      and_list(names), and_list(lengths));
}

// u a + (1 − u) b becomes (1 − u) a + u b, and the other way round.
ExprId swapped_weights(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  if (!is_interpolation(id) || e.node(f).op != Op::Add || e.node(f).count != 2) return f;
  const ExprId first = e.arg(f, 0), second = e.arg(f, 1);
  const ExprId wa = e.arg(first, 0), a = e.arg(first, 1), wb = e.arg(second, 0), to = e.arg(second, 1);
  return e.add({e.mul({wb, a}), e.mul({wa, to})});
}

std::string explain_swapped_weights(const Made& made) {
  return fmt::format(
      "You interchanged the weights of the two ends in the interpolation of {}: each end got the "
      "weight that belongs to the other.",
      made.symbols());
}

// The ambient term, or the ambient step where the terms are steps of their own, leaves the sum.
ExprId missing_ambient(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  if (id.kind != Kind::I) return f;
  if (e.node(f).op == Op::AsColour) {  // the sum of a problem in colour
    const ExprId inner = missing_ambient(b, id, e.arg(f, 0));
    return inner == e.arg(f, 0) ? f : e.as_colour(inner);
  }
  if (e.node(f).op != Op::Add) return f;
  std::vector<ExprId> kept;
  for (size_t i = 0; i < e.node(f).count; ++i) {
    if (e.node(e.arg(f, i)).role != Role::Ambient) kept.push_back(e.arg(f, i));
  }
  if (kept.size() == e.node(f).count) return f;
  return kept.empty() ? e.num(0) : e.add(kept);
}

std::string explain_missing_ambient(const Made& made) {
  const Derivation& key = made.key;
  for (const Step* s : made.steps) {
    const Step* k = made.key_step(s);
    std::vector<ExprId> ambient;
    if (k)
      find_nodes(
          key.pool(), k->formula, [](const Node& n) { return n.role == Role::Ambient; }, ambient);
    if (!ambient.empty()) {
      return fmt::format("You left out the ambient term {}.",
                         math("I_a k_a = " + key.display(value_of(key, ambient[0]))));
    }
  }
  return std::string("You ") + made.summary + ".";
}

ExprId reflection_sign(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  if (id.kind != Kind::R || e.node(f).op != Op::Sub) return f;
  return e.sub(e.arg(f, 1), e.arg(f, 0));
}

std::string explain_reflection_sign(const Made&) {
  return fmt::format("You took {}, which points into the surface; the reflected ray is {}.",
                     math("\\hat{R} = \\hat{L} - 2(\\hat{N} \\cdot \\hat{L})\\hat{N}"),
                     math("\\hat{R} = 2(\\hat{N} \\cdot \\hat{L})\\hat{N} - \\hat{L}"));
}

// k_s max(0, R·V)^n becomes k_s max(0, R·V) (N·H likewise), wherever the specular term is.
ExprId missing_exponent(DerivationBuilder& b, const StepId&, ExprId f) {
  return transform(b.e(), f, [](ExprPool& e, ExprId x) {
    const bool power_of_clamp = e.node(x).op == Op::Pow && e.node(e.arg(x, 0)).op == Op::Max0;
    return power_of_clamp ? e.arg(x, 0) : x;
  });
}

std::string explain_missing_exponent(const Made& made) {
  return fmt::format("You used {} in place of {}, with {}.", math("\\hat{R} \\cdot \\hat{V}"),
                     math("(\\hat{R} \\cdot \\hat{V})^{n}"), n_is(made.key));
}

ExprId unclamped_specular(DerivationBuilder& b, const StepId&, ExprId f) {
  return transform(b.e(), f, [](ExprPool& e, ExprId x) { return e.node(x).op == Op::Max0 ? e.arg(x, 0) : x; });
}

std::string explain_unclamped_specular(const Made& made) {
  return fmt::format(
      "You raised a negative {} to the power {}; when the reflected ray points away from the eye "
      "the specular term is left out.",
      and_list(clamped_cosines(made, Op::Max0)), n_is(made.key));
}

// The specular term no longer waits for the light to be in front.
ExprId specular_behind(DerivationBuilder& b, const StepId&, ExprId f) {
  return transform(b.e(), f, [](ExprPool& e, ExprId x) {
    const bool gate = e.node(x).op == Op::IfLit && e.node(x).role == Role::Specular;
    return gate ? e.arg(x, 1) : x;
  });
}

std::string explain_specular_behind(const Made& made) {
  return fmt::format(
      "You kept the specular term of a light behind the surface, where {}: such a light adds "
      "neither diffuse nor specular light.",
      and_list(clamped_cosines(made, Op::IfLit)));
}

// R·V becomes N·H with Blinn's H = (L + V)/|L + V|, written down as a step of its own.
ExprId halfway_vector(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  if (id.kind != Kind::RdotV || e.node(f).op != Op::Dot || e.node(e.arg(f, 0)).op != Op::Ref) return f;
  const ExprId V = e.arg(f, 1);
  const ExprId R = b.formula_of(e.node(e.arg(f, 0)).ref);  // 2(N·L)N − L
  const ExprId N = e.arg(e.arg(R, 0), 2), L = e.arg(R, 1);
  // One Ĥ serves the whole problem when L̂ and V̂ are the same everywhere; with a point light
  // or the eye's position each point has its own.
  auto given = [&](ExprId x) {
    return e.node(x).op == Op::Ref && b.so_far().quantity(e.node(x).ref).id.technique == Technique::Given;
  };
  const StepId H_id = given(L) && given(V) ? StepId{Technique::Given, Kind::H, Place::None, "", id.light}
                                           : StepId{id.technique, Kind::H, id.place, id.at, id.light};
  std::optional<QuantityId> H = b.find(H_id);
  if (!H) {
    const ExprId sum = e.add({L, V});
    H = b.step(H_id, "The unit vector halfway between the light and the eye.",
               id.light ? fmt::format("\\hat{{H}}_{{{}}}", id.light) : "\\hat{H}", e.div(sum, e.length(sum)));
  }
  return e.dot(N, e.ref(*H));
}

std::string explain_halfway_vector(const Made&) {
  return fmt::format("You used Blinn's {} with {} in place of {}: the Phong model uses the reflected ray.",
                     math("\\hat{N} \\cdot \\hat{H}"),
                     math("\\hat{H} = \\frac{\\hat{L} + \\hat{V}}{\\left|\\hat{L} + \\hat{V}\\right|}"),
                     math("\\hat{R} \\cdot \\hat{V}"));
}

ExprId interpolated_intensity(DerivationBuilder& b, const StepId& id, ExprId f) {
  if (id.technique != Technique::Phong || id.kind != Kind::I || id.place != Place::Point) return f;
  const auto gouraud = b.find({Technique::Gouraud, Kind::I, Place::Point, id.at});
  return gouraud ? b.e().ref(*gouraud) : f;
}

std::string explain_interpolated_intensity(const Made& made) {
  const ExprId f = made.steps.at(0)->formula;
  const QuantityId g = made.wrong.pool().node(f).ref;
  return fmt::format(
      "You interpolated intensities, which is Gouraud shading ({} by Gouraud); Phong shading "
      "interpolates the normals and applies the illumination model at the point itself.",
      equals(made.wrong, g, made.carried ? (*made.carried)[g] : made.wrong.carried(g)));
}

// Blinn's N·H becomes Phong's R·V, with R = 2(N·L)N − L written down as a step of its own:
// the halfway-vector mistake the other way round. Ĥ stays a step (the student may still
// work it out); only the cosine the specular term raises to the power n changes.
ExprId phong_for_blinn(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  if (id.kind != Kind::NdotH || e.node(f).op != Op::Dot || e.node(e.arg(f, 1)).op != Op::Ref) return f;
  const QuantityId H = e.node(e.arg(f, 1)).ref;
  const ExprId halfway = b.formula_of(H);  // (L + V)/|L + V|
  if (e.node(halfway).op != Op::Div || e.node(e.arg(halfway, 0)).op != Op::Add) return f;
  const ExprId N = e.arg(f, 0), L = e.arg(e.arg(halfway, 0), 0), V = e.arg(e.arg(halfway, 0), 1);
  const std::optional<QuantityId> NdotL = b.find({id.technique, Kind::NdotL, id.place, id.at, id.light});
  if (!NdotL) return f;
  const StepId R_id{id.technique, Kind::R, id.place, id.at, id.light};
  std::optional<QuantityId> R = b.find(R_id);
  if (!R) {
    std::string symbol = b.so_far().quantity(H).symbol;  // \hat{H}_{A}, \hat{H}_{A,2}
    if (const size_t at = symbol.find("\\hat{H}"); at != std::string::npos) symbol.replace(at, 7, "\\hat{R}");
    R = b.step(R_id, "The reflected ray, as Phong's model has it: the light vector mirrored about the normal.", symbol,
               e.sub(e.mul({e.num(2), e.ref(*NdotL), N}), L));
  }
  return e.dot(e.ref(*R), V);
}

std::string explain_phong_for_blinn(const Made&) {
  return fmt::format(
      "You used Phong's {} with {} in place of {}: this problem asks for Blinn's model, whose specular "
      "term uses the halfway vector {}.",
      math("\\hat{R} \\cdot \\hat{V}"), math("\\hat{R} = 2(\\hat{N} \\cdot \\hat{L})\\hat{N} - \\hat{L}"),
      math("\\hat{N} \\cdot \\hat{H}"),
      math("\\hat{H} = \\frac{\\hat{L} + \\hat{V}}{\\left|\\hat{L} + \\hat{V}\\right|}"));
}

// A length worked out for one vector, used again for another, as a student who writes "likewise"
// does: V̂ = V/|L| (L the direction of the first light at infinity, worked out just before), and
// with a point light, L̂ at each later vertex divided by the distance found at the first vertex
// (d_A used for L_B and L_C, as if the light were as far from every vertex).
ExprId wrong_length(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  const Derivation& d = b.so_far();
  if (id.kind == Kind::Vhat && unit_of(e, f)) {
    for (const Quantity& q : d.quantities()) {  // by name: no arithmetic on a QuantityId
      if (q.id.technique == Technique::Given && q.id.kind == Kind::L)
        return e.div(e.arg(f, 0), e.length(e.ref(*d.find(q.name))));
    }
    return f;
  }
  const bool at_vertex = id.kind == Kind::Lhat && id.place == Place::Vertex;
  if (!at_vertex || e.node(f).op != Op::Div || e.node(e.arg(f, 1)).op != Op::Ref) return f;
  for (const Step& s : d.steps()) {  // the first vertex's distance to this light
    const StepId& at = d.quantity(s).id;
    if (at.technique == id.technique && at.kind == Kind::Dist && at.place == Place::Vertex && at.light == id.light) {
      return at.at == id.at ? f : e.div(e.arg(f, 0), e.ref(s.quantity));
    }
  }
  return f;
}

// |L| = 1.73 or d_A = 3.61: a length in a formula of d (a Length node, or the Ref of a distance step).
std::string length_shown(const Derivation& d, ExprId len, int decimals) {
  const ExprPool& p = d.pool();
  const std::string value = format_fixed(value_of(d, len).num(), decimals);
  if (p.node(len).op == Op::Ref) return math(d.quantity(p.node(len).ref).symbol + " = " + value);
  const ExprId of = p.arg(len, 0);
  const std::string symbol = p.node(of).op == Op::Ref ? d.quantity(p.node(of).ref).symbol : "x";
  return math("\\left|" + symbol + "\\right| = " + value);
}

std::string explain_wrong_length(const Made& made) {
  std::vector<std::string> said;
  for (const Step* s : made.steps) {
    const Step* k = made.key_step(s);
    if (!k) continue;
    const ExprPool &wp = made.wrong.pool(), &kp = made.key.pool();
    if (wp.node(s->formula).op != Op::Div || kp.node(k->formula).op != Op::Div) continue;
    const ExprId of = kp.arg(k->formula, 0);
    const std::string symbol = kp.node(of).op == Op::Ref ? made.key.quantity(kp.node(of).ref).symbol : "x";
    said.push_back(fmt::format("{} by {} in place of {}", math(symbol),
                               length_shown(made.wrong, wp.arg(s->formula, 1), made.key.decimals()),
                               length_shown(made.key, kp.arg(k->formula, 1), made.key.decimals())));
  }
  if (said.empty()) return std::string("You ") + made.summary + ".";
  return fmt::format("You divided {}: a unit vector is a vector divided by its own length, never by another vector's.",
                     and_list(said));
}

// At each vertex of the polygon being shaded, its normal in place of the sum of the normals of
// every polygon that meets there (the unit normals under unit-sum), so that every vertex gets
// the same unit normal, the polygon's own. A vertex whose normal is given is left as it is.
ExprId face_normal_at_vertices(DerivationBuilder& b, const StepId& id, ExprId f) {
  ExprPool& e = b.e();
  const bool shaded = id.technique == Technique::Gouraud || id.technique == Technique::Phong;
  if (!shaded || id.kind != Kind::N || id.place != Place::Vertex || b.polygon().empty()) return f;
  if (e.node(f).op != Op::Add) return f;  // one polygon meets there: its normal is the vertex's
  for (size_t i = 0; i < e.node(f).count; ++i) {
    const ExprId term = e.arg(f, i);
    if (e.node(term).op != Op::Ref) continue;
    const StepId& of = b.so_far().quantity(e.node(term).ref).id;
    if (of.place == Place::Face && of.at == b.polygon()) return term;
  }
  return f;
}

std::string explain_face_normal_at_vertices(const Made& made) {
  std::string polygon, meet;  // "at A, polygons 2 and 3; at B, …"
  std::vector<std::string> vertices;
  for (const Step* s : made.steps) {
    const Step* k = made.key_step(s);
    const ExprPool &wp = made.wrong.pool(), &kp = made.key.pool();
    if (!k || wp.node(s->formula).op != Op::Ref || kp.node(k->formula).op != Op::Add) continue;
    polygon = made.wrong.quantity(wp.node(s->formula).ref).id.at;
    const std::string& vertex = made.wrong.quantity(*s).id.at;
    vertices.push_back(vertex);
    std::vector<std::string> faces;
    for (size_t i = 0; i < kp.node(k->formula).count; ++i) {
      const ExprId term = kp.arg(k->formula, i);
      if (kp.node(term).op == Op::Ref) faces.push_back(made.key.quantity(kp.node(term).ref).id.at);
    }
    meet += fmt::format("{}at {}, polygons {}", meet.empty() ? "" : "; ", vertex, and_list(faces));
  }
  if (vertices.empty()) return std::string("You ") + made.summary + ".";
  return fmt::format(
      "You used the normal of polygon {} itself at {} {} in place of the vertex normal{}: the normal at a vertex "
      "adds the normals of every polygon that meets there ({}), so that the shading is smooth across the edges.",
      polygon, vertices.size() == 1 ? "vertex" : "vertices", and_list(vertices), vertices.size() == 1 ? "" : "s", meet);
}

// One entry per mistake, read by everything that names, makes or explains one.
struct Entry {
  Mistake mistake;
  const char* code;     // printed in reports
  const char* summary;  // one sentence without numbers
  Rewrite rewrite;
  std::string (*explain)(const Made&);
};

const Entry kEntries[] = {
    {Mistake::UnnormalizedNormal, "unnormalized-normal",
     "used a face or vertex normal without dividing it by its length", unnormalized_normal, explain_unnormalized},
    {Mistake::UnnormalizedView, "unnormalized-view", "used V without dividing it by its length", unnormalized_view,
     explain_unnormalized},
    {Mistake::UnnormalizedLight, "unnormalized-light", "used L without dividing it by its length", unnormalized_light,
     explain_unnormalized},
    {Mistake::SwappedWeights, "swapped-weights",
     "interchanged the weights u and 1 − u of the two ends of an interpolation", swapped_weights,
     explain_swapped_weights},
    {Mistake::MissingAmbient, "missing-ambient", "left out the ambient term I_a k_a", missing_ambient,
     explain_missing_ambient},
    {Mistake::ReflectionSign, "reflection-sign", "took R = L − 2(N·L)N, the reflection with the wrong sign",
     reflection_sign, explain_reflection_sign},
    {Mistake::MissingExponent, "missing-exponent", "used R·V instead of (R·V)^n", missing_exponent,
     explain_missing_exponent},
    {Mistake::UnclampedSpecular, "unclamped-specular",
     "raised a negative R·V to the power n instead of dropping the specular term", unclamped_specular,
     explain_unclamped_specular},
    {Mistake::SpecularBehind, "specular-behind",
     "kept the specular term of a light behind the surface (N·L ≤ 0), which adds nothing", specular_behind,
     explain_specular_behind},
    {Mistake::HalfwayVector, "halfway-vector", "used Blinn's N·H with H = (L+V)/|L+V| in place of R·V", halfway_vector,
     explain_halfway_vector},
    {Mistake::InterpolatedIntensity, "interpolated-intensity",
     "answered Phong shading with interpolated intensities (the Gouraud value)", interpolated_intensity,
     explain_interpolated_intensity},
    {Mistake::NoRenormalize, "no-renormalize", "used the interpolated Phong normal without renormalising it",
     no_renormalize, explain_no_renormalize},
    {Mistake::PhongForBlinn, "phong-for-blinn",
     "used Phong's R·V with R = 2(N·L)N − L where the problem asks for Blinn's N·H", phong_for_blinn,
     explain_phong_for_blinn},
    {Mistake::WrongLength, "wrong-length",
     "divided a vector by another vector's length (V by |L|, or L at a vertex by the distance from another vertex)",
     wrong_length, explain_wrong_length},
    {Mistake::FaceNormalAtVertices, "face-normal-at-vertices",
     "used the polygon's own normal at every vertex in place of the vertex normals", face_normal_at_vertices,
     explain_face_normal_at_vertices},
};

const Entry* entry(Mistake m) {
  for (const auto& e : kEntries) {
    if (e.mistake == m) return &e;
  }
  return nullptr;
}

}  // namespace

const std::vector<Mistake>& all_mistakes() {
  static const std::vector<Mistake> all = [] {
    std::vector<Mistake> v;
    for (const auto& e : kEntries) v.push_back(e.mistake);
    return v;
  }();
  return all;
}

std::string mistake_code(Mistake m) {
  const Entry* e = entry(m);
  return e ? e->code : "none";
}

std::string mistake_summary(Mistake m) {
  const Entry* e = entry(m);
  return e ? e->summary : "";
}

Rewrite mistake_rewrite(Mistake m) {
  const Entry* e = entry(m);
  return e ? e->rewrite : nullptr;
}

std::string explain_mistake(Mistake m, const Derivation& key, const Derivation& wrong, QuantityId id,
                            const std::vector<Value>* carried) {
  std::vector<const Step*> made;  // the steps built with the mistake that id depends on
  for (QuantityId dep : depends_on(wrong, id)) {
    const Step* s = wrong.step_of(dep);
    if (s->mistaken) made.push_back(s);
  }
  std::sort(made.begin(), made.end());
  // Only a changed branch (say, a specular term now dropped) links id to the mistake.
  if (made.empty()) return "You " + mistake_summary(m) + ".";
  const Entry* e = entry(m);
  return e ? e->explain({e->summary, key, wrong, made, carried, id}) : "";
}

}  // namespace shadestep
