#include "derive/illumination.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "problem/error.h"
#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

namespace q = quantities;

namespace {

std::string light_words(int light) { return light == 0 ? "the light" : fmt::format("light {}", light); }

// The sentences for the terms the clamps of step q took out, read from its tree; each
// cosine is explained once (`said`), though the diffuse and the specular part both stop at it.
void explain_clamps(DerivationBuilder& b, const Givens& g, QuantityId q, const std::string& where,
                    std::vector<QuantityId>& said) {
  const Derivation& d = b.so_far();
  const ExprPool& e = d.pool();
  std::vector<ExprId> clamps;
  active_clamps(
      e, d.step_of(q)->formula, [&d](QuantityId r) { return d.carried(r); }, clamps);
  for (ExprId c : clamps) {
    const ExprId arg = e.arg(c, 0);
    if (e.node(arg).op != Op::Ref) continue;  // a clamp of something not derived: no sentence
    const QuantityId ref = e.node(arg).ref;
    if (std::find(said.begin(), said.end(), ref) != said.end()) continue;
    said.push_back(ref);
    const Quantity& cosine = d.quantity(ref);
    const double value = cosine.carried.num();
    const std::string shown = format_fixed(value, d.decimals());
    if (e.node(c).op == Op::IfLit) {
      // At exactly 0 the light falls along the surface: it grazes it, and is not behind it.
      const bool grazes = value == 0;
      b.remark(fmt::format("{}: {} {} the surface {}, so it adds {} light.",
                           math(cosine.symbol + (grazes ? " = 0" : " = " + shown + " \\le 0")),
                           light_words(cosine.id.light), grazes ? "grazes" : "is behind", where,
                           g.specular ? "neither diffuse nor specular" : "no diffuse"));
    } else {
      const std::string why =
          g.blinn ? "the halfway vector of " + light_words(cosine.id.light) + " points into the surface"
                  : "the reflected ray of " + light_words(cosine.id.light) + " points away from the eye";
      b.remark(fmt::format("{}: {}, so its specular term is 0.", math(cosine.symbol + " = " + shown + " < 0"), why));
    }
  }
}

// A vector from the point to a light or the eye that is not a vector: the two are in one place.
void require_apart(DerivationBuilder& b, const Problem& p, QuantityId v, const std::string& pointer,
                   const std::string& what, const std::string& where) {
  if (!b.has_length(v)) {
    throw InputError(p.file, pointer, fmt::format("{} is {}, so it has no direction from there", what, where));
  }
}

}  // namespace

namespace {

// The steps of the illumination model at one point: the direction of the eye, then each
// light's direction, cosines and factor, then the intensity, the sum of the terms.
class ModelSteps {
 public:
  ModelSteps(DerivationBuilder& b, const Problem& p, const Givens& g, const LitPoint& at)
      : b_(b), p_(p), g_(g), at_(at), e_(b.e()), point_(latex_name(at.label)), colour_(p.colour()), Vhat_(g.Vhat) {}

  // With components, each term of the model is a step of its own and the intensity their sum.
  ExprId term_step(Kind kind, int light, const std::string& sub, const std::string& words, ExprId formula) {
    const std::string li = light ? "," + std::to_string(light) : "";
    const QuantityId q = b_.step(id(kind, light), fmt::format("The {} {}.", words, at_.where),
                                 "I^{\\mathrm{" + sub + "}}_{" + point_ + li + "}", in_colour(formula));
    explain_clamps(b_, g_, q, at_.where, said_);
    return e_.ref(q);
  }
  void eye_direction();
  void say_if_eye_behind();
  void light_terms(size_t k, std::vector<ExprId>& terms);
  QuantityId intensity(const std::string& title, const std::vector<ExprId>& terms) {
    const QuantityId I = b_.step(id(Kind::I, 0), title, q::subscript("I", point_), in_colour(e_.add(terms)));
    explain_clamps(b_, g_, I, at_.where, said_);
    return I;
  }

 private:
  // The direction of light k from the point: the problem's for a light at infinity, else from its position.
  struct Direction {
    QuantityId L;
    std::string symbol;
    MaybeQuantity distance{};  // to a point light
  };
  Direction light_direction(size_t k, int light, const std::string& words, const std::string& sub);
  ExprId specular_cosine(QuantityId L, QuantityId NdotL, bool lit, int light, const std::string& words,
                         const std::string& sub);
  ExprId light_factor(size_t k, int light, MaybeQuantity distance, const std::string& words, const std::string& sub);

  StepId id(Kind kind, int light) const { return StepId{at_.technique, kind, at_.place, at_.label, light}; }
  // In a problem in colour every intensity is one, even where all its factors are numbers.
  ExprId in_colour(ExprId f) { return colour_ ? e_.as_colour(f) : f; }

  DerivationBuilder& b_;
  const Problem& p_;
  const Givens& g_;
  const LitPoint& at_;
  ExprPool& e_;
  const std::string point_;
  const bool colour_;
  MaybeQuantity Vhat_;
  std::string Vsym_ = "\\hat{V}";
  std::vector<QuantityId> said_;  // the cosines whose clamps a remark has explained
};

// Where the eye is: a direction for the whole problem, or a position, seen from this point.
void ModelSteps::eye_direction() {
  Vhat_ = g_.Vhat;
  if (!g_.specular || !g_.eye) return;
  const QuantityId V = b_.step(
      id(Kind::V, 0), fmt::format("The vector {} towards the eye: the eye's position less the point's.", at_.where),
      q::subscript("V", point_), e_.sub(e_.ref(*g_.eye), e_.ref(*at_.position)));
  require_apart(b_, p_, V, "/eye", "the eye", "at " + at_.label + " itself");
  Vsym_ = q::subscript("\\hat{V}", point_);
  Vhat_ = b_.step(id(Kind::Vhat, 0), "The unit vector towards the eye: that vector divided by its length.", Vsym_,
                  e_.unit(e_.ref(V)));
}

// An eye behind the surface (N̂·V̂ < 0) sees the polygon's back: said, as the model does not
// notice it. For the words only: nothing derived depends on it.
void ModelSteps::say_if_eye_behind() {
  if (!g_.specular || !Vhat_) return;
  const Value& N = b_.so_far().carried(at_.normal);
  const Value& V = b_.so_far().carried(*Vhat_);
  const double NdotV = N[0] * V[0] + N[1] * V[1] + N[2] * V[2];
  if (!(NdotV < 0)) return;
  b_.remark(fmt::format(
      "{}: the eye is behind the surface {}, so it sees the polygon's back; the model is worked "
      "all the same, as the problem asks.",
      math(at_.normal_symbol + " \\cdot " + Vsym_ + " = " + format_fixed(NdotV, b_.so_far().decimals()) + " < 0"),
      at_.where));
}

ModelSteps::Direction ModelSteps::light_direction(size_t k, int light, const std::string& words,
                                                  const std::string& sub) {
  if (p_.lights[k].at_infinity()) return {*g_.Lhat[k], q::Lhat_symbol(p_, k)};
  // A point light: its direction and distance differ from point to point.
  const QuantityId Lvec =
      b_.step(id(Kind::L, light),
              fmt::format("The vector {} towards {}: the light's position less the point's.", at_.where, words),
              q::subscript("L", sub), e_.sub(e_.ref(*g_.light_position[k]), e_.ref(*at_.position)));
  require_apart(b_, p_, Lvec, p_.lights[k].pointer + "/position", words, "at " + at_.label + " itself");
  const QuantityId distance = b_.step(
      id(Kind::Dist, light), fmt::format("The distance from {} to {}: the length of that vector.", at_.label, words),
      q::subscript(q::distance_symbol(p_), sub), e_.length(e_.ref(Lvec)));
  const std::string Lsym = q::subscript("\\hat{L}", sub);
  const QuantityId L = b_.step(id(Kind::Lhat, light),
                               fmt::format("The unit vector towards {}: that vector divided by the distance.", words),
                               Lsym, e_.div(e_.ref(Lvec), e_.ref(distance)));
  return {L, Lsym, distance};
}

// The cosine the specular term raises to the power n: N̂·Ĥ (Blinn) or R̂·V̂ (Phong). Steps of
// their own only when the light is in front.
ExprId ModelSteps::specular_cosine(QuantityId L, QuantityId NdotL, bool lit, int light, const std::string& words,
                                   const std::string& sub) {
  if (g_.blinn) {
    // Blinn: Ĥ = (L̂ + V̂)/|L̂ + V̂|, halfway between the light and the eye, and N̂·Ĥ.
    const ExprId halfway = e_.unit(e_.add({e_.ref(L), e_.ref(*Vhat_)}));
    if (!lit) return e_.dot(e_.ref(at_.normal), halfway);
    const QuantityId H = b_.step(
        id(Kind::H, light),
        fmt::format("Blinn's halfway vector {}: the unit vector halfway between the directions of {} and the eye.",
                    at_.where, words),
        q::subscript("\\hat{H}", sub), halfway);
    return e_.ref(b_.step(
        id(Kind::NdotH, light),
        fmt::format("The cosine of the angle between the normal and the halfway vector {}.", at_.where),
        at_.normal_symbol + " \\cdot " + q::subscript("\\hat{H}", sub), e_.dot(e_.ref(at_.normal), e_.ref(H)), true));
  }
  // Phong: R̂ = 2(N̂·L̂)N̂ − L̂, the light mirrored about the normal, and R̂·V̂.
  const std::string Rsym = q::subscript("\\hat{R}", sub);
  const ExprId mirrored = e_.sub(e_.mul({e_.num(2), e_.ref(NdotL), e_.ref(at_.normal)}), e_.ref(L));
  if (!lit) return e_.dot(mirrored, e_.ref(*Vhat_));
  const QuantityId R =
      b_.step(id(Kind::R, light),
              fmt::format("The direction in which {} is reflected {}: the light vector mirrored about the normal.",
                          words, at_.where),
              Rsym, mirrored);
  return e_.ref(b_.step(
      id(Kind::RdotV, light),
      fmt::format("The cosine of the angle between the reflected ray and the direction of the eye {}.", at_.where),
      Rsym + " \\cdot " + Vsym_, e_.dot(e_.ref(R), e_.ref(*Vhat_)), true));
}

// What light k brings to the point: I_l itself when the problem gives no attenuation,
// I_l/(d + K) as the notes have it, or f I_l with Hearn and Baker's attenuation by the
// distance, capped at 1 when the problem says so.
ExprId ModelSteps::light_factor(size_t k, int light, MaybeQuantity distance, const std::string& words,
                                const std::string& sub) {
  if (p_.attenuation.form == Attenuation::Form::None) return e_.ref(g_.Il[k]);
  if (p_.attenuation.form == Attenuation::Form::Notes)
    return e_.div(e_.ref(g_.Il[k]), e_.add({e_.ref(*g_.d), e_.ref(*g_.K)}));
  const Attenuation& a = p_.attenuation;
  const ExprId d = e_.ref(distance.value());
  const ExprId f = e_.div(
      e_.num(1), e_.add({e_.ref(*g_.a0), e_.mul({e_.ref(*g_.a1), d}), e_.mul({e_.ref(*g_.a2), e_.pow(d, e_.num(2))})}));
  const QuantityId fq = b_.step(id(Kind::f, light),
                                fmt::format("The attenuation of {} over the distance {}{}.", words,
                                            math(q::subscript("d", sub)), a.clamp ? ", never more than 1" : ""),
                                q::subscript("f", sub), a.clamp ? e_.min1(f) : f);
  const double dv = b_.so_far().carried(*distance).num(), unclamped = 1 / (a.a0 + a.a1 * dv + a.a2 * dv * dv);
  if (a.clamp && unclamped > 1) {
    b_.remark(fmt::format("The formula gives more than 1 ({}), so the factor is capped at 1.",
                          format_fixed(unclamped, b_.so_far().decimals())));
  }
  return e_.mul({e_.ref(fq), e_.ref(g_.Il[k])});
}

// Light k's diffuse and specular terms, added to terms.
void ModelSteps::light_terms(size_t k, std::vector<ExprId>& terms) {
  const int light = light_number(p_.lights.size(), k);
  const std::string li = q::light_index(p_, k), words = light_words(light);
  const std::string sub = point_ + (li.empty() ? "" : "," + li);
  const Direction L = light_direction(k, light, words, sub);
  const QuantityId NdotL =
      b_.step(id(Kind::NdotL, light),
              fmt::format("The cosine of the angle between the normal and the direction of {} {}.", words, at_.where),
              at_.normal_symbol + " \\cdot " + L.symbol, e_.dot(e_.ref(at_.normal), e_.ref(L.L)), true);
  // Each term waits for the light to be in front: behind the surface it adds nothing, and
  // nothing is derived for it (the tree keeps the cosine only inside the term it zeroes).
  const bool lit = b_.positive(NdotL);
  const ExprId diffuse = e_.with_role(e_.if_lit(e_.ref(NdotL), e_.mul({e_.ref(g_.kd), e_.ref(NdotL)})), Role::Diffuse);
  std::optional<ExprId> specular;
  if (g_.specular) {
    const ExprId cosine = specular_cosine(L.L, NdotL, lit, light, words, sub);
    specular = e_.with_role(e_.if_lit(e_.ref(NdotL), e_.mul({e_.ref(g_.ks), e_.pow(e_.max0(cosine), e_.ref(g_.n))})),
                            Role::Specular);
  }
  const ExprId factor = light_factor(k, light, L.distance, words, sub);
  if (p_.components) {
    terms.push_back(term_step(Kind::Diffuse, light, "diff", "diffuse part of " + words, e_.mul({factor, diffuse})));
    if (specular) {
      terms.push_back(
          term_step(Kind::Specular, light, "spec", "specular part of " + words, e_.mul({factor, *specular})));
    }
  } else {
    std::vector<ExprId> reflected{diffuse};
    if (specular) reflected.push_back(*specular);
    terms.push_back(e_.mul({factor, e_.bracket(e_.add(reflected))}));
  }
}

}  // namespace

QuantityId illuminate(DerivationBuilder& b, const Problem& p, const Givens& g, const LitPoint& at,
                      const std::string& title) {
  if (!at.position && !p.needs_positions().empty()) throw std::logic_error("no position for the point " + at.label);
  ModelSteps steps(b, p, g, at);
  ExprPool& e = b.e();
  // An eye behind the surface is said after the normal, or after the direction of an eye
  // whose position is given; before the parts of the intensity either way.
  if (!g.eye) steps.say_if_eye_behind();
  const ExprId ambient = e.mul({e.ref(g.Ia), e.ref(g.ka)});
  std::vector<ExprId> terms{e.with_role(
      p.components ? steps.term_step(Kind::Ambient, 0, "amb", "ambient part of the intensity", ambient) : ambient,
      Role::Ambient)};
  steps.eye_direction();
  if (g.eye) steps.say_if_eye_behind();
  for (size_t k = 0; k < p.lights.size(); ++k) steps.light_terms(k, terms);
  return steps.intensity(title, terms);
}

}  // namespace shadestep
