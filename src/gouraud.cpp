#include "gouraud.h"

#include <fmt/format.h>

#include "illumination.h"
#include "interpolation.h"
#include "quantities.h"
#include "vertex_normals.h"

namespace shadestep {

double shade_gouraud(Derivation& d, const Problem& p) {
  for (const auto& name : p.edge_vertices()) {
    const std::string Nhat = vertex_normal(d, p, "gouraud", p.vertex(name));
    illuminate(d, p, {"gouraud", name, Nhat, named_symbol("\\hat{N}", name), "at vertex " + name},
               fmt::format("The illumination model gives the intensity at vertex {}.", name));
  }
  const auto& [Q, R] = p.point.edges;
  for (size_t i = 0; i < 2; ++i) {
    const EdgePoint& e = p.point.edges[i];
    const std::string ratio_words = e.from + e.name + "/" + e.from + e.to;
    interpolate(d, p.weights,
                {"gouraud.I_" + e.name, "gouraud",
                 fmt::format("{} lies on edge {}{} with {} = {}; its intensity is interpolated from "
                             "those at {} and {}.", e.name, e.from, e.to, ratio_words, e.ratio, e.from, e.to),
                 named_symbol("I", e.name), "gouraud.I_" + e.from, "gouraud.I_" + e.to, e.from, e.to,
                 quantities::ratio(i), ratio_words, i == 0});
  }
  const std::string& P = p.point.name;
  const std::string span_words = Q.name + P + "/" + Q.name + R.name;
  interpolate(d, p.weights,
              {"gouraud.I_" + P, "gouraud",
               fmt::format("{} lies on the scan line {}{} with {} = {}; its intensity is interpolated "
                           "from those at {} and {}.", P, Q.name, R.name, span_words, p.point.span_ratio,
                           Q.name, R.name),
               named_symbol("I", P), "gouraud.I_" + Q.name, "gouraud.I_" + R.name, Q.name, R.name,
               quantities::span_ratio, span_words});
  return d.carried("gouraud.I_" + P).s;
}

}  // namespace shadestep
