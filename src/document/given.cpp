#include "document/given.h"

#include <fmt/format.h>

#include <algorithm>

#include "derive/derivation.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "derive/givens.h"
#include "text/rich_text.h"
#include "derive/vertex_normals.h"

namespace shadestep {

namespace {

std::string given_vector(const Vec3& v) {
  return vector_latex({format_given(v.x), format_given(v.y), format_given(v.z)}, true);
}

// A number as the problem wrote it, or a colour as (r, g, b).
std::string given_number(const Value& v) {
  if (v.is_number()) return format_given(v[0]);
  return "(" + format_given(v[0]) + ", " + format_given(v[1]) + ", " + format_given(v[2]) + ")";
}

std::string point_latex(const Vec3& v) {
  return fmt::format("({}, {}, {})", format_given(v.x), format_given(v.y), format_given(v.z));
}

}  // namespace

std::string plane_latex(const Vec3& normal, double d) {
  static const char* const kVar[] = {"x", "y", "z"};
  std::string s;
  for (int i = 0; i < 3; ++i) {
    const double c = normal[i];
    if (c == 0) continue;
    std::string mag = format_given(std::fabs(c));
    if (mag == "1") mag.clear();
    s += (s.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ")) + mag + kVar[i];
  }
  if (d != 0) s += (d < 0 ? " - " : " + ") + format_given(std::fabs(d));
  return s + " = 0";
}

std::string describe_precision(const Problem& p) {
  const std::string places = p.decimals == 1 ? "1 decimal place" : fmt::format("{} decimal places", p.decimals);
  return p.carry == Carry::Exact
             ? fmt::format("Numbers are shown rounded to {}; each step uses the earlier results at full precision.", places)
             : fmt::format("Numbers are rounded to {}, and each step uses the earlier results as rounded, as in a "
                           "hand calculation.", places);
}

std::vector<std::string> describe_given(const Problem& p) {
  std::vector<std::string> out;
  if (p.single_point()) {
    const std::string& P = p.point.name;
    const std::string at =
        p.point.position ? ", at " + math(quantities::position_symbol(latex_name(P)) + " = " + point_latex(*p.point.position)) + ","
                         : "";
    out.push_back(fmt::format("At the point {}{} the surface has the normal {}.", P, at,
                              math(named_symbol("N", P) + " = " + given_vector(*p.point.normal))));
  }
  for (const auto& f : p.faces) {
    const std::string N = named_symbol("N", f.name);
    switch (f.given) {
      case Face::Given::Normal:
        out.push_back(fmt::format("Polygon {} has the normal {}.", f.name, math(N + " = " + given_vector(f.normal))));
        break;
      case Face::Given::Plane:
        out.push_back(fmt::format("Polygon {} lies in the plane {}, so its normal is {}.", f.name,
                                  math(plane_latex(f.normal, f.plane_d)), math(N + " = " + given_vector(f.normal))));
        break;
      case Face::Given::Vertices: {
        std::string corners;
        for (size_t i = 0; i < f.corners.size(); ++i) {
          // Each corner its own span, and a line may end before any of them.
          corners += std::string(i ? "," : "") + list_break() + " " + math(quantities::subscript("P", latex_name(f.name) + "," + std::to_string(i + 1)) +
                                            " = " + point_latex(f.corners[i]));
        }
        out.push_back(fmt::format("Polygon {} has the vertices{}, counter-clockwise seen from the front.", f.name, corners));
        break;
      }
    }
  }
  for (const auto& v : p.vertices) {
    const std::string at =
        v.position ? ", at " + math(quantities::position_symbol(latex_name(v.name)) + " = " + point_latex(*v.position)) + ","
                   : "";
    if (v.normal) {
      out.push_back(fmt::format("Vertex {}{} has the normal {}.", v.name, at,
                                math(named_symbol("N", v.name) + " = " + given_vector(*v.normal))));
    } else {
      out.push_back(v.faces.size() == 1
                        ? fmt::format("Vertex {}{} belongs to polygon {} only.", v.name, at, v.faces[0])
                        : fmt::format("Polygons {} meet at vertex {}{}.", and_list(v.faces), v.name,
                                      at.empty() ? "" : at.substr(0, at.size() - 1)));
    }
  }
  for (size_t k = 0; k < p.lights.size(); ++k) {
    const std::string li = quantities::light_index(p, k);
    const std::string I = li.empty() ? "I_l" : "I_{l," + li + "}";
    const Light& l = p.lights[k];
    const std::string where =
        l.at_infinity() ? "at infinity in the direction " + math(quantities::subscript("L", li) + " = " + given_vector(l.direction))
                        : "a point light at " + math(quantities::light_position_symbol(p, k) + " = " + point_latex(*l.position));
    out.push_back(fmt::format("{} {}, with intensity {}.",
                              p.lights.size() > 1 ? fmt::format("Light {} is", k + 1) : std::string("The light is"),
                              where, math(I + " = " + given_number(l.intensity))));
  }
  if (p.viewer) out.push_back(fmt::format("The eye is in the direction {}.", math("V = " + given_vector(*p.viewer))));
  if (p.eye) out.push_back(fmt::format("The eye is at {}.", math(std::string(quantities::eye_position_symbol()) + " = " + point_latex(*p.eye))));
  std::vector<std::string> material{math("k_a = " + given_number(p.material.ka)),
                                    math("k_d = " + given_number(p.material.kd))};
  if (p.specular != Specular::None) {
    material.push_back(math("k_s = " + given_number(p.material.ks)));
    material.push_back(math("n = " + format_given(p.material.n)));
  }
  const Attenuation& a = p.attenuation;
  const std::string attenuation =
      a.form == Attenuation::Form::Notes
          ? fmt::format("the attenuation is {}, {}", math("d = " + format_given(a.d)), math("K = " + format_given(a.K)))
          : fmt::format("the light fades with the distance d to it by the factor {}{}, where {}",
                        math(a.clamp ? "f = \\min\\left(1, \\frac{1}{a_0 + a_1 d + a_2 d^{2}}\\right)"
                                     : "f = \\frac{1}{a_0 + a_1 d + a_2 d^{2}}"),
                        a.clamp ? " (never more than 1)" : "",
                        and_list({math("a_0 = " + format_given(a.a0)), math("a_1 = " + format_given(a.a1)),
                                  math("a_2 = " + format_given(a.a2))}));
  out.push_back(fmt::format("The ambient light is {}; the material has {}; {}.", math("I_a = " + given_number(p.ambient)),
                            and_list(material), attenuation));
  if (p.colour()) {
    out.push_back("Intensities and coefficients in brackets are given per channel, (red, green, blue); a single "
                  "number applies to all three.");
  }
  if (p.single_point()) return out;  // no polygon, so no scan line
  const auto& [Q, R] = p.point.edges;
  const std::string& P = p.point.name;
  auto ratio = [](const std::string& symbol, const std::string& a, const std::string& b, const std::string& c,
                  double value) {
    return math(fmt::format("{} = {}/{} = {}", symbol, latex_name(a) + latex_name(b), latex_name(a) + latex_name(c),
                            format_given(value)));
  };
  out.push_back(fmt::format("{} lies in polygon {}, on the scan line through {} on edge {}{} and {} on edge {}{}: {}, {}, {}.",
                            P, p.point.face, Q.name, Q.from, Q.to, R.name, R.from, R.to,
                            ratio("u", Q.from, Q.name, Q.to, Q.ratio), ratio("w", R.from, R.name, R.to, R.ratio),
                            ratio("t", Q.name, P, R.name, p.point.span_ratio)));
  return out;
}

namespace {

// The question about a single point: its data, the specular convention, and what to
// calculate; nothing to interpolate.
std::string compose_point_statement(const Problem& p) {
  std::string s;
  for (const auto& sentence : describe_given(p)) s += (s.empty() ? "" : " ") + sentence;
  if (p.specular == Specular::Blinn) {
    s += " Take the specular term by Blinn's halfway vector, " + math("(\\hat{N} \\cdot \\hat{H})^{n}") + " with " +
         math("\\hat{H} = \\frac{\\hat{L} + \\hat{V}}{\\left|\\hat{L} + \\hat{V}\\right|}") + ".";
  } else if (p.specular == Specular::None) {
    s += " There is no specular term: the light is ambient and diffuse only.";
  }
  if (p.components) {
    s += p.specular == Specular::None ? " Give the ambient and diffuse parts of the intensity as well as their sum."
                                      : " Give the ambient, diffuse and specular parts of the intensity as well as their sum.";
  }
  return s + fmt::format(" Calculate the intensity at {} by the illumination model, to {} decimal place{}.", p.point.name,
                         p.decimals, p.decimals == 1 ? "" : "s");
}

}  // namespace

std::string compose_statement(const Problem& p) {
  if (p.single_point()) return compose_point_statement(p);
  std::string s;
  for (const auto& sentence : describe_given(p)) s += (s.empty() ? "" : " ") + sentence;
  const bool averaged = std::any_of(p.vertices.begin(), p.vertices.end(), [](const Vertex& v) { return !v.normal; });
  if (averaged) {
    s += p.vertex_normals == VertexNormals::Sum
             ? " Take the normal at a vertex as the sum of the normals of the polygons that meet there."
             : " Take the normal at a vertex as the sum of the unit normals of the polygons that meet there.";
  }
  // The weights change the answer, so the question says which end gets u.
  const auto& Q = p.point.edges[0];
  const std::string XQ = quantities::subscript("X", latex_name(Q.name)), XA = quantities::subscript("X", latex_name(Q.from)),
                    XB = quantities::subscript("X", latex_name(Q.to));
  s += " Interpolate any quantity X as " +
       math(p.weights == Weights::Linear ? XQ + " = (1 - u) " + XA + " + u " + XB : XQ + " = u " + XA + " + (1 - u) " + XB) +
       ", and likewise along the other edge and the scan line.";
  if (p.specular == Specular::Blinn) {
    s += " Take the specular term by Blinn's halfway vector, " +
         math("(\\hat{N} \\cdot \\hat{H})^{n}") + " with " +
         math("\\hat{H} = \\frac{\\hat{L} + \\hat{V}}{\\left|\\hat{L} + \\hat{V}\\right|}") + ".";
  } else if (p.specular == Specular::None) {
    s += " There is no specular term: the light is ambient and diffuse only.";
  }
  if (p.components) s += " Give the ambient, diffuse and specular parts of each intensity as well as their sum.";
  std::vector<std::string> names;
  for (Technique t : p.techniques) names.push_back(t == Technique::Flat ? "flat" : t == Technique::Gouraud ? "Gouraud" : "Phong");
  s += fmt::format(" Calculate the intensity at {} by {} shading, to {} decimal place{}.", p.point.name, and_list(names),
                   p.decimals, p.decimals == 1 ? "" : "s");
  return s;
}

}  // namespace shadestep
