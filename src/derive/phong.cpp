#include "derive/phong.h"

#include <fmt/format.h>

#include "derive/illumination.h"
#include "derive/interpolation.h"
#include "derive/vertex_normals.h"
#include "problem/error.h"

namespace shadestep {

QuantityId shade_phong(DerivationBuilder& b, const Problem& p, const Givens& g, const ShadedPoint& at_point) {
  ExprPool& e = b.e();
  const SamplePoint& s = *at_point.point;
  for (const auto& name : p.edge_vertices(s)) {
    if (b.find({Technique::Phong, Kind::Nhat, Place::Vertex, name})) continue;  // found for an earlier point
    if (auto from_gouraud = b.find({Technique::Gouraud, Kind::Nhat, Place::Vertex, name})) {
      b.step({Technique::Phong, Kind::Nhat, Place::Vertex, name},
             fmt::format("The unit normal at vertex {} is the one found for Gouraud shading.", name),
             named_symbol("\\hat{N}", name), e.ref(*from_gouraud));
    } else {
      vertex_normal(b, p, g, Technique::Phong, p.vertex(name));
    }
  }
  const EdgePoint &Q = s.edges[0], &R = s.edges[1];
  const std::string& P = s.name;
  const bool by_weights = s.placement == Placement::Barycentric;  // in one step, as textbooks write it
  const auto& T = s.triangle;
  const ScanLine normals{
      Technique::Phong,
      Kind::Nhat,
      Kind::N,
      "N",
      [&](const EdgePoint& edge, const std::string&) {
        return fmt::format(
            "Phong shading interpolates normals, not intensities; the normal at {} comes from the unit "
            "normals at {} and {}{}.",
            edge.name, edge.from, edge.to, found_for(at_point, edge.from, edge.to));
      },
      [&](const std::string&) {
        return fmt::format("The normal at {} is interpolated along the scan line from those at {} and {}.", P, Q.name,
                           R.name);
      }};
  const QuantityId N = by_weights ? interpolate_by_weights(
                                        b, p, at_point,
                                        {Technique::Phong, Kind::Nhat, Kind::N, "N",
                                         "Phong shading interpolates normals, not intensities: with ",
                                         fmt::format(", the normal at {} is the same weighting of the unit normals at "
                                                     "{}, {} and {}{}.",
                                                     P, T[0], T[1], T[2], found_for(at_point, {T[0], T[1], T[2]}))})
                                  : interpolate_along_scan_line(b, at_point, normals);
  if (!b.has_length(N)) {
    throw InputError(p.file, s.pointer,
                     fmt::format("the interpolated Phong normal at {} has length 0, so it has no direction", P));
  }
  // An average of unit vectors is shorter than a unit vector whenever they differ: used as
  // it is, it would scale down N·L and R, and so darken the point.
  const QuantityId Nhat = b.step({Technique::Phong, Kind::Nhat, Place::Point, P},
                                 "An average of unit vectors is shorter than a unit vector, so the interpolated normal "
                                 "is normalised again before the illumination model uses it.",
                                 named_symbol("\\hat{N}", P), e.unit(e.ref(N)));
  LitPoint at{Technique::Phong, Place::Point, P, Nhat, named_symbol("\\hat{N}", P), "at " + P};
  if (!g.position.empty() && by_weights) {
    // Phong evaluates the model at P itself, so it needs where P is: the same weighting of the vertices' positions.
    std::vector<ExprId> terms;
    for (size_t i = 0; i < 3; ++i) terms.push_back(e.mul({e.ref(*at_point.weight[i]), e.ref(g.position.at(T[i]))}));
    at.position =
        b.step({Technique::Phong, Kind::Pos, Place::Point, P},
               fmt::format("Where {} is: the same weighting of the positions of {}, {} and {}.", P, T[0], T[1], T[2]),
               quantities::position_symbol(latex_name(P)), e.add(terms));
  } else if (!g.position.empty()) {
    // Phong evaluates the model at P itself, so it needs where P is: along the edges as the
    // ratios say, whichever end the weights convention names first.
    auto along = [&](const std::string& name, QuantityId from, QuantityId to, QuantityId ratio,
                     const std::string& words) {
      return b.step({Technique::Phong, Kind::Pos, name == P ? Place::Point : Place::EdgePoint, name}, words,
                    quantities::position_symbol(latex_name(name)),
                    e.add({e.ref(from), e.mul({e.ref(ratio), e.sub(e.ref(to), e.ref(from))})}));
    };
    auto edge_words = [](const EdgePoint& edge, const char* ratio) {
      return fmt::format("Where {0} is: the fraction {1} = {2}{0}/{2}{3} of the way from {2} to {3}.", edge.name, ratio,
                         edge.from, edge.to);
    };
    const QuantityId pQ = along(Q.name, g.position.at(Q.from), g.position.at(Q.to), *at_point.u, edge_words(Q, "u"));
    const QuantityId pR = along(R.name, g.position.at(R.from), g.position.at(R.to), *at_point.w, edge_words(R, "w"));
    at.position = along(
        P, pQ, pR, *at_point.t,
        fmt::format("Where {0} is: the fraction t = {1}{0}/{1}{2} of the way from {1} to {2}.", P, Q.name, R.name));
  }
  return illuminate(b, p, g, at, fmt::format("The illumination model, applied at {} itself, gives its intensity.", P));
}

}  // namespace shadestep
