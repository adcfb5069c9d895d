#include "derive/flat.h"

#include <fmt/format.h>

#include "derive/illumination.h"
#include "derive/vertex_normals.h"

namespace shadestep {

QuantityId shade_flat(DerivationBuilder& b, const Problem& p, const Givens& g) {
  const std::string& P = p.point.name;
  const Face& face = p.face(p.point.face);
  ExprPool& e = b.e();
  const QuantityId Nhat =
      b.step({Technique::Flat, Kind::Nhat, Place::Point, P},
             fmt::format("{} lies in polygon {}, so flat shading uses the unit normal of polygon {} "
                         "for every point of it.", P, face.name, face.name),
             named_symbol("\\hat{N}", face.name), e.unit(e.ref(g.normal.at(face.name))));
  LitPoint at{Technique::Flat, Place::Point, P, Nhat, named_symbol("\\hat{N}", face.name), "on polygon " + face.name};
  if (!g.position.empty()) {
    // The light's or the eye's direction changes over the polygon: flat shading takes it at
    // one place, the centroid of the vertices P lies between.
    const std::vector<std::string> vertices = p.edge_vertices();
    std::vector<ExprId> sum;
    std::string listed;
    for (size_t i = 0; i < vertices.size(); ++i) {
      sum.push_back(e.ref(g.position.at(vertices[i])));
      listed += (i == 0 ? "" : i + 1 == vertices.size() ? " and " : ", ") + vertices[i];
    }
    at.position = b.step({Technique::Flat, Kind::Pos, Place::Point, P},
                         fmt::format("The directions of the light and the eye change over the polygon, so flat shading "
                                     "evaluates the model once, at the centroid of {} (the ends of the edges that {} and {} lie "
                                     "on).", listed, p.point.edges[0].name, p.point.edges[1].name),
                         quantities::position_symbol(latex_name(P)),
                         e.div(e.add(sum), e.num(static_cast<double>(vertices.size()))));
    at.where = "at the centroid of polygon " + face.name;
  }
  return illuminate(b, p, g, at,
                    fmt::format("The illumination model gives the intensity of polygon {}; flat shading paints "
                                "all of it, {} included, with this one value.", face.name, P));
}

}  // namespace shadestep
