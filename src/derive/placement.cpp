#include "derive/placement.h"

#include <fmt/format.h>

#include "derive/vertex_normals.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

namespace {

namespace q = quantities;

QuantityId given_number(DerivationBuilder& b, const Problem& p, Kind kind, Place place, const std::string& at,
                        const std::string& symbol, double value, const std::string& pointer) {
  return bind(b, p, {Technique::Given, kind, place, at}, symbol, Value::number(value), {pointer});
}

void say_weights_are_linear(DerivationBuilder& b, const Problem& p, bool say) {
  if (!p.notes_weights_ignored || !say) return;
  b.remark(
      "The notes' weights convention does not apply here: the coordinates fix the weight of each end, and the "
      "interpolations below are the linear ones they give.");
}

void place_on_screen(DerivationBuilder& b, const Problem& p, const SamplePoint& s, ShadedPoint& g, bool say_linear) {
  ExprPool& e = b.e();
  const std::string screen = s.pointer + "/screen/";
  std::map<std::string, std::pair<QuantityId, QuantityId>> at;  // x and y of each vertex
  for (size_t i = 0; i < 3; ++i) {
    const std::string& v = s.triangle[i];
    const std::string ptr = screen + v;
    // A vertex has one place on the screen, bound for the first point that gives it.
    const auto x = b.find({Technique::Given, Kind::x, Place::Vertex, v});
    const auto y = b.find({Technique::Given, Kind::y, Place::Vertex, v});
    at[v] = {x ? *x : given_number(b, p, Kind::x, Place::Vertex, v, named_symbol("x", v), s.screen[i][0], ptr + "/0"),
             y ? *y : given_number(b, p, Kind::y, Place::Vertex, v, named_symbol("y", v), s.screen[i][1], ptr + "/1")};
  }
  const QuantityId xP = given_number(b, p, Kind::x, Place::Point, s.name, named_symbol("x", s.name), s.screen_P[0],
                                     screen + s.name + "/0");
  const QuantityId yP = given_number(b, p, Kind::y, Place::Point, s.name, named_symbol("y", s.name), s.screen_P[1],
                                     screen + s.name + "/1");
  QuantityId x[2];
  for (size_t i = 0; i < 2; ++i) {
    const EdgePoint& edge = s.edges[i];
    const auto [xU, yU] = at.at(edge.from);
    const auto [xL, yL] = at.at(edge.to);
    const std::string side = i == 0 ? "left" : "right";
    const std::string ratio = quantities::ratio_symbol(p, s, i == 0 ? "u" : "w");
    const QuantityId u =
        b.step({Technique::Screen, Kind::u, Place::EdgePoint, edge.name},
               fmt::format(
                   "The scan line through {0}, {1}, meets edge {2}{3} on the {4} at {5}. How far {5} is from {2} along "
                   "the edge is how far the scan line is below {2}, over the edge's height: {6}.",
                   s.name, math(named_symbol("y", s.name) + " = " + format_given(s.screen_P[1])), edge.from, edge.to,
                   side, edge.name,
                   math(ratio + " = " + latex_name(edge.from) + latex_name(edge.name) + "/" + latex_name(edge.from) +
                        latex_name(edge.to))),
               ratio, e.div(e.sub(e.ref(yU), e.ref(yP)), e.sub(e.ref(yU), e.ref(yL))));
    (i == 0 ? g.u : g.w) = u;
    if (i == 0) {
      // The notes write the interpolation in the coordinates themselves; it is the same one.
      const std::string U = latex_name(edge.from), L = latex_name(edge.to), X = latex_name(edge.name);
      b.remark(fmt::format(
          "Then {}, so an interpolation along the edge is the notes' {}.",
          math("1 - " + ratio + " = \\frac{y_{" + X + "} - y_{" + L + "}}{y_{" + U + "} - y_{" + L + "}}"),
          math("I_{" + X + "} = \\frac{y_{" + X + "} - y_{" + L + "}}{y_{" + U + "} - y_{" + L + "}} I_{" + U +
               "} + \\frac{y_{" + U + "} - y_{" + X + "}}{y_{" + U + "} - y_{" + L + "}} I_{" + L + "}")));
    }
    x[i] = b.step({Technique::Screen, Kind::x, Place::EdgePoint, edge.name},
                  fmt::format("Where {} is on the scan line: the same fraction of the way from {} to {} in x.",
                              edge.name, edge.from, edge.to),
                  named_symbol("x", edge.name), e.add({e.ref(xU), e.mul({e.ref(u), e.sub(e.ref(xL), e.ref(xU))})}));
  }
  const StepId t{Technique::Screen, Kind::t, Place::Point, s.name};
  const std::string t_symbol = quantities::ratio_symbol(p, s, "t");
  const std::string& Q = s.edges[0].name;
  const std::string& R = s.edges[1].name;
  if (b.greater(x[1], x[0])) {
    g.t = b.step(
        t, fmt::format("How far {} is from {} along the scan line, over the length of the span {}{}.", s.name, Q, Q, R),
        t_symbol, e.div(e.sub(e.ref(xP), e.ref(x[0])), e.sub(e.ref(x[1]), e.ref(x[0]))));
  } else {
    g.t = b.step(
        t, fmt::format("{} and {} meet at a vertex, where {} is, so the span has no length and t = 0.", Q, R, s.name),
        t_symbol, e.num(0));
  }
  say_weights_are_linear(b, p, say_linear);
}

// P = αA + βB + γC: the weights are given data, and each technique interpolates with them in
// one step (interpolation.h), so nothing here is a step.
void place_by_weights(DerivationBuilder& b, const Problem& p, const SamplePoint& s, ShadedPoint& g) {
  static const char* const kGreek[] = {"\\alpha", "\\beta", "\\gamma"};
  const bool centroid = s.barycentric[0] == 1.0 / 3 && s.barycentric[1] == 1.0 / 3 && s.barycentric[2] == 1.0 / 3;
  for (size_t i = 0; i < 3; ++i) {
    // With several points each has weights of its own: α_P, and the data's id names P too.
    const std::string at = p.several_points ? s.name + "_" + s.triangle[i] : s.triangle[i];
    g.weight[i] =
        bind(b, p, {Technique::Given, Kind::Bary, Place::Vertex, at}, quantities::ratio_symbol(p, s, kGreek[i]),
             Value::number(s.barycentric[i]), {s.pointer + "/barycentric/" + s.triangle[i]});
    if (centroid) b.mark_written(*g.weight[i]);  // 1/3, shown rounded
  }
}

}  // namespace

ShadedPoint place_point(DerivationBuilder& b, const Problem& p, const SamplePoint& s, bool say_linear) {
  ShadedPoint g;
  g.point = &s;
  // Coordinates fix the weight of each end: such a point is interpolated linearly.
  g.weights = s.placement == Placement::Ratios ? p.weights : Weights::Linear;
  switch (s.placement) {
    case Placement::Screen:
      place_on_screen(b, p, s, g, say_linear);
      break;
    case Placement::Barycentric:
      place_by_weights(b, p, s, g);
      g.say_linear = say_linear;  // said at the interpolation in one step, the first step that uses the weights
      break;
    case Placement::Ratios: {
      // With several points each has its own ratios: given.u_P, printed u_P.
      const std::string at = p.several_points ? s.name : "";
      const Place place = p.several_points ? Place::Point : Place::None;
      auto ratio = [&](Kind kind, const char* symbol, double value, const std::string& pointer) {
        return bind(b, p, {Technique::Given, kind, place, at}, quantities::ratio_symbol(p, s, symbol),
                    Value::number(value), {pointer});
      };
      g.u = ratio(Kind::u, "u", s.edges[0].ratio, s.edges[0].pointer + "/ratio");
      g.w = ratio(Kind::w, "w", s.edges[1].ratio, s.edges[1].pointer + "/ratio");
      g.t = ratio(Kind::t, "t", s.span_ratio, s.pointer + "/span_ratio");
      break;
    }
  }
  return g;
}

}  // namespace shadestep
