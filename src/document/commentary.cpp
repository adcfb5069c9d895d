#include "document/commentary.h"

#include "problem/technique_info.h"

namespace shadestep {

std::string lighting_heading(const Problem& p) { return "The light at " + p.point.name; }

std::string lighting_intro(const Problem& p) {
  const bool several = p.lights.size() > 1;
  const std::string reflected = p.has_specular() ? "diffuse and specular reflection" : "diffuse reflection";
  return "The illumination model is applied at " + p.point.name +
         ", with the unit normal there: the ambient "
         "light, and the " +
         reflected + " of " + (several ? "each light" : "the light") + ".";
}

std::string shading_intro(const Problem& p, Technique t) {
  if (t != Technique::Gouraud || !p.given_intensities()) return technique_info(t).intro;
  // Gouraud's: flat shading, if asked too, still lights P's polygon.
  return "Gouraud shading (intensity interpolation) interpolates the intensities at the vertices linearly over the "
         "polygon. Here the problem gives them, so Gouraud shading applies the illumination model nowhere.";
}

std::string shading_drawback(const Problem& p, Technique t) {
  if (t != Technique::Gouraud || !p.given_intensities()) return technique_info(t).drawback;
  // The row's remark speaks of the illumination model at the vertices and of averaged normals:
  // here nothing is lit and there are no normals, so only what interpolation itself does is said.
  return "Gouraud shading removes the jumps at the edges, but Mach bands remain where the rate of change of the "
         "intensity jumps from one polygon to the next. Inside a polygon the interpolated intensity lies between the "
         "least and the greatest given at its vertices: nothing between the vertices is brighter than the brightest "
         "of them.";
}

}  // namespace shadestep
