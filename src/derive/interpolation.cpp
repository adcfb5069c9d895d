#include "derive/interpolation.h"

#include <fmt/format.h>

#include <algorithm>

#include "derive/vertex_normals.h"
#include "text/rich_text.h"

namespace shadestep {

QuantityId interpolate(DerivationBuilder& b, Weights weights, const Interpolation& w) {
  ExprPool& e = b.e();
  const bool notes = weights == Weights::Notes;
  const ExprId u = e.ref(w.ratio), one_minus_u = e.sub(e.num(1), e.ref(w.ratio));
  const QuantityId q =
      b.step(w.id, w.title, w.symbol,
             e.add({e.mul({notes ? u : one_minus_u, e.ref(w.from)}), e.mul({notes ? one_minus_u : u, e.ref(w.to)})}));
  if (notes && w.explain_convention) {
    b.remark(
        fmt::format("This is the notes' formula: it gives {0} the weight {2} and {1} the weight 1 − {2}, the reverse "
                    "of plain linear interpolation, which gives {0} the weight 1 − {2} so that the value is {0}'s "
                    "when the point is at {0}. Every interpolation here follows the notes in the same way.",
                    w.from_name, w.to_name, w.ratio_words));
  }
  return q;
}

QuantityId interpolate_along_scan_line(DerivationBuilder& b, const ShadedPoint& at, const ScanLine& line) {
  const SamplePoint& s = *at.point;
  const EdgePoint &Q = s.edges[0], &R = s.edges[1];
  auto at_vertex = [&](const std::string& v) { return vertex_value(b.so_far(), line.technique, line.at_vertex, v); };
  QuantityId ends[2];
  for (size_t i = 0; i < 2; ++i) {
    const EdgePoint& edge = s.edges[i];
    const std::string ratio_words = edge.from + edge.name + "/" + edge.from + edge.to;
    // With several points, each point's part of the section begins by naming it.
    const std::string lead = i == 0 && at.first_lit_for ? "For " + s.name + ": " : "";
    ends[i] = interpolate(b, at.weights,
                          {{line.technique, line.at_point, Place::EdgePoint, edge.name},
                           lead + line.edge_title(edge, ratio_words),
                           named_symbol(line.symbol, edge.name),
                           at_vertex(edge.from),
                           at_vertex(edge.to),
                           edge.from,
                           edge.to,
                           *(i == 0 ? at.u : at.w),
                           ratio_words,
                           i == 0 && at.index == 0});
  }
  const std::string& P = s.name;
  const std::string span_words = Q.name + P + "/" + Q.name + R.name;
  return interpolate(b, at.weights,
                     {{line.technique, line.at_point, Place::Point, P},
                      line.span_title(span_words),
                      named_symbol(line.symbol, P),
                      ends[0],
                      ends[1],
                      Q.name,
                      R.name,
                      *at.t,
                      span_words});
}

QuantityId interpolate_by_weights(DerivationBuilder& b, const Problem& p, const ShadedPoint& at,
                                  const ByWeights& what) {
  ExprPool& e = b.e();
  const SamplePoint& s = *at.point;
  std::vector<ExprId> terms;
  for (size_t i = 0; i < 3; ++i) {
    terms.push_back(
        e.mul({e.ref(*at.weight[i]), e.ref(vertex_value(b.so_far(), what.technique, what.at_vertex, s.triangle[i]))}));
  }
  static const char* const kGreek[] = {"\\alpha", "\\beta", "\\gamma"};
  std::string sum = latex_name(s.name) + " = ";
  for (size_t i = 0; i < 3; ++i) {
    sum += (i ? " + " : "") + quantities::ratio_symbol(p, s, kGreek[i]) + " " + latex_name(s.triangle[i]);
  }
  // With several points, each point's part of the section begins by naming it.
  const std::string lead = at.first_lit_for ? "For " + s.name + ": " : "";
  const QuantityId q =
      b.step({what.technique, what.at_point, Place::Point, s.name}, concat({lead, what.before, math(sum), what.after}),
             named_symbol(what.symbol, s.name), e.add(terms));
  if (at.say_linear && p.notes_weights_ignored) {
    b.remark(
        "The notes' weights convention does not apply here: the barycentric weights are those of the vertices "
        "themselves, and this interpolation is the linear one they give.");
  }
  return q;
}

QuantityId vertex_value(const Derivation& d, Technique technique, Kind kind, const std::string& v) {
  if (const auto found = d.find(StepId{technique, kind, Place::Vertex, v})) return *found;
  return *d.find(StepId{Technique::Given, kind, Place::Vertex, v});
}

std::string found_for(const ShadedPoint& at, const std::vector<std::string>& vertices) {
  if (!at.first_lit_for) return "";
  std::vector<std::string> earlier;
  for (const auto& v : vertices) {
    const std::string& first = at.first_lit_for->at(v);
    if (first != at.point->name && std::find(earlier.begin(), earlier.end(), first) == earlier.end()) {
      earlier.push_back(first);
    }
  }
  return earlier.empty() ? "" : ", found for " + and_list(earlier);
}

}  // namespace shadestep
