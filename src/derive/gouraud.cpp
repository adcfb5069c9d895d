#include "derive/gouraud.h"

#include <fmt/format.h>

#include <algorithm>

#include "derive/illumination.h"
#include "derive/interpolation.h"
#include "derive/vertex_normals.h"
#include "text/rich_text.h"

namespace shadestep {

namespace {

// A ratio in a sentence: as the file wrote it when that was an expression (2/3 typeset), or
// as its step shows it when it was found from screen coordinates or weights.
std::string ratio_text(const DerivationBuilder& b, const Problem& p, const SamplePoint& s, const std::string& pointer,
                       double ratio, QuantityId step) {
  if (s.placement != Placement::Ratios) return b.so_far().display(b.so_far().carried(step));
  const WrittenNumber* w = p.written_at(pointer);
  return w && !w->plain ? math(w->exact.latex) : fmt::format("{}", ratio);
}

}  // namespace

QuantityId shade_gouraud(DerivationBuilder& b, const Problem& p, const Givens& g, const ShadedPoint& at) {
  for (const auto& name : p.edge_vertices(*at.point)) {
    if (b.find({Technique::Gouraud, Kind::I, Place::Vertex, name})) continue;  // lit for an earlier point
    if (p.vertex(name).intensity) continue;                                    // given (given.I_A), not lit
    const QuantityId Nhat = vertex_normal(b, p, g, Technique::Gouraud, p.vertex(name));
    illuminate(b, p, g,
               {Technique::Gouraud, Place::Vertex, name, Nhat, named_symbol("\\hat{N}", name), "at vertex " + name,
                g.position_of(name)},
               fmt::format("The illumination model gives the intensity at vertex {}.", name));
  }
  const SamplePoint& s = *at.point;
  if (s.placement == Placement::Barycentric) {  // in one step, as textbooks write it
    const auto& T = s.triangle;
    return interpolate_by_weights(
        b, p, at,
        {Technique::Gouraud, Kind::I, Kind::I, "I", "",
         fmt::format(", so its intensity is the same weighting of the intensities at {}, {} and {}{}.", T[0], T[1],
                     T[2], found_for(at, {T[0], T[1], T[2]}))});
  }
  const EdgePoint &Q = s.edges[0], &R = s.edges[1];
  const std::string& P = s.name;
  const ScanLine intensities{
      Technique::Gouraud,
      Kind::I,
      Kind::I,
      "I",
      [&](const EdgePoint& e, const std::string& ratio_words) {
        return fmt::format(
            "{} lies on edge {}{} with {} = {}; its intensity is interpolated from those at {} and {}{}.", e.name,
            e.from, e.to, ratio_words, ratio_text(b, p, s, e.pointer + "/ratio", e.ratio, *(&e == &Q ? at.u : at.w)),
            e.from, e.to, found_for(at, e.from, e.to));
      },
      [&](const std::string& span_words) {
        return fmt::format(
            "{} lies on the scan line {}{} with {} = {}; its intensity is interpolated from those at "
            "{} and {}.",
            P, Q.name, R.name, span_words, ratio_text(b, p, s, s.pointer + "/span_ratio", s.span_ratio, *at.t), Q.name,
            R.name);
      }};
  return interpolate_along_scan_line(b, at, intensities);
}

}  // namespace shadestep
