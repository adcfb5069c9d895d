#include "document/given.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "derive/derivation.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "derive/givens.h"
#include "text/rich_text.h"
#include "derive/vertex_normals.h"

namespace shadestep {

namespace {

// How many places Given shows an expression's value to: enough to tell 1/√3 from 0.58.
constexpr int kMinValuePlaces = 3;

// The value of an expression as Given shows it after it, and whether it is that value
// exactly: cos 60° = 0.5, but 1/√3 ≈ 0.577 (0.2 · 0.2 is 0.04, not 0.04000000000000001).
std::pair<std::string, bool> value_shown(double x, int places) {
  const double rounded = round_to(x, places);
  if (std::fabs(rounded - x) > 1e-12 * std::max(1.0, std::fabs(x))) return {format_fixed(x, places), false};
  return {format_given(rounded), true};
}

// The number at pointer as the problem wrote it: the expression typeset, or the decimal.
std::string written(const Problem& p, const std::string& pointer, double x) {
  const WrittenNumber* w = p.written_at(pointer);
  return w ? w->exact.latex : format_given(x);
}

// " = 0.5" or " \approx 0.577" after a datum written as an expression (from values), or
// nothing when it was written with decimals alone.
std::string value_after(const Problem& p, const std::vector<std::string>& pointers, const std::vector<double>& values,
                        const std::function<std::string(const std::vector<std::string>&)>& layout) {
  if (std::none_of(pointers.begin(), pointers.end(), [&](const std::string& at) { return p.has_expression(at); })) return "";
  const int places = std::max(p.decimals, kMinValuePlaces);
  bool exact = true;
  std::vector<std::string> shown;
  for (double x : values) {
    auto [text, is_exact] = value_shown(x, places);
    shown.push_back(text);
    exact = exact && is_exact;
  }
  return (exact ? " = " : " \\approx ") + layout(shown);
}

std::string tuple(const std::vector<std::string>& c) { return "(" + c[0] + ", " + c[1] + ", " + c[2] + ")"; }

// The pointers of the three components of the vector or colour at pointer.
std::vector<std::string> components(const std::string& pointer) {
  return {pointer + "/0", pointer + "/1", pointer + "/2"};
}

// Whether latex has a sum or difference outside any brackets, so that it needs brackets
// as a factor: (1 + 2)\hat{i}.
bool has_top_level_sum(const std::string& latex) {
  int depth = 0;
  for (size_t i = 0; i < latex.size(); ++i) {
    const char c = latex[i];
    if (c == '{' || c == '(') ++depth;
    else if (c == '}' || c == ')') --depth;
    else if (depth == 0 && i > 0 && (c == '+' || c == '-') && latex[i - 1] == ' ') return true;
  }
  return false;
}

// A component of a vector as written, ready to stand before its unit vector.
std::string vector_component(const Problem& p, const std::string& pointer, double x) {
  const WrittenNumber* w = p.written_at(pointer);
  if (!w) return format_given(x);
  std::string latex = w->exact.latex;
  if (w->plain) return latex;
  if (has_top_level_sum(latex)) {
    latex = latex.find("\\frac") != std::string::npos ? "\\left(" + latex + "\\right)" : "(" + latex + ")";
  }
  // \cos 60^\circ\,\hat{k}: a thin space, so the unit vector is not read as part of the angle.
  const std::string degree = "^\\circ";
  if (latex.size() >= degree.size() && latex.compare(latex.size() - degree.size(), degree.size(), degree) == 0) {
    latex += "\\,";
  }
  return latex;
}

// A given vector as written, then its value when it was written with expressions:
// L = \sin 60^\circ\,\hat{i} + \cos 60^\circ\,\hat{k} \approx 0.866\hat{i} + 0.5\hat{k}.
std::string given_vector(const Problem& p, const std::string& pointer, const Vec3& v) {
  std::vector<std::string> c;
  for (int i = 0; i < 3; ++i) c.push_back(vector_component(p, pointer + "/" + std::to_string(i), v[i]));
  return vector_latex(c, true) + value_after(p, components(pointer), {v.x, v.y, v.z}, [](const std::vector<std::string>& shown) {
           return vector_latex(shown, true);
         });
}

// A number as the problem wrote it, or a colour as (r, g, b), then its value likewise.
std::string given_number(const Problem& p, const std::string& pointer, const Value& v) {
  if (v.is_number()) {
    return written(p, pointer, v[0]) + value_after(p, {pointer}, {v[0]}, [](const auto& shown) { return shown[0]; });
  }
  std::vector<std::string> c;
  for (int i = 0; i < 3; ++i) c.push_back(written(p, pointer + "/" + std::to_string(i), v[i]));
  return tuple(c) + value_after(p, components(pointer), {v[0], v[1], v[2]}, tuple);
}

std::string given_number(const Problem& p, const std::string& pointer, double x) {
  return given_number(p, pointer, Value::number(x));
}

std::string point_latex(const Problem& p, const std::string& pointer, const Vec3& v) {
  std::vector<std::string> c;
  for (int i = 0; i < 3; ++i) c.push_back(written(p, pointer + "/" + std::to_string(i), v[i]));
  return tuple(c) + value_after(p, components(pointer), {v.x, v.y, v.z}, tuple);
}

// Where a point of the polygon is: by its ratios, on the screen, or by barycentric weights.
std::string describe_point(const Problem& p, const SamplePoint& s) {
  const auto& [Q, R] = s.edges;
  const std::string& P = s.name;
  const std::string in_face = s.face.empty() ? "" : fmt::format(" (in polygon {})", s.face);
  const auto& tri = s.triangle;
  // With several points each has weights and ratios of its own: alpha_P, u_P.
  auto sym = [&](const std::string& base) { return quantities::ratio_symbol(p, s, base); };
  if (s.placement == Placement::Screen) {
    std::vector<std::string> places;
    for (size_t i = 0; i < 3; ++i) {
      const std::string at = s.pointer + "/screen/" + tri[i];
      places.push_back(fmt::format("{} at {}", tri[i],
                                   math("(" + given_number(p, at + "/0", s.screen[i][0]) + ", " +
                                        given_number(p, at + "/1", s.screen[i][1]) + ")")));
    }
    const std::string at = s.pointer + "/screen/" + P;
    return (fmt::format("On the screen (x to the right, y upwards) the triangle has its vertices {}, and {}{} is at {}.",
                              and_list(places), P, in_face,
                              math("(" + given_number(p, at + "/0", s.screen_P[0]) + ", " +
                                   given_number(p, at + "/1", s.screen_P[1]) + ")")));
  }
  if (s.placement == Placement::Barycentric) {
    const auto& w = s.barycentric;
    if (w[0] == 1.0 / 3 && w[1] == 1.0 / 3 && w[2] == 1.0 / 3) {
      return (fmt::format("{}{} is the centroid of the triangle {}{}{}: {}.", P, in_face, tri[0], tri[1], tri[2],
                                math(latex_name(P) + " = " + sym("\\alpha") + " " + latex_name(tri[0]) + " + " + sym("\\beta") + " " +
                                     latex_name(tri[1]) + " + " + sym("\\gamma") + " " + latex_name(tri[2]) + ", \\ " +
                                     sym("\\alpha") + " = " + sym("\\beta") + " = " + sym("\\gamma") + " = \\frac{1}{3}")));
    } else {
      static const char* const kGreek[] = {"\\alpha", "\\beta", "\\gamma"};
      std::vector<std::string> weights;
      for (size_t i = 0; i < 3; ++i) {
        weights.push_back(math(sym(kGreek[i]) + " = " +
                               given_number(p, s.pointer + "/barycentric/" + tri[i], w[i])));
      }
      return (fmt::format("{}{} is the point {} of the triangle, with {}.", P, in_face,
                                math(latex_name(P) + " = " + sym("\\alpha") + " " + latex_name(tri[0]) + " + " + sym("\\beta") + " " +
                                     latex_name(tri[1]) + " + " + sym("\\gamma") + " " + latex_name(tri[2])),
                                and_list(weights)));
    }
  }
  auto ratio = [&](const std::string& symbol, const std::string& a, const std::string& b, const std::string& c,
                   const std::string& pointer, double value) {
    return math(fmt::format("{} = {}/{} = {}", symbol, latex_name(a) + latex_name(b), latex_name(a) + latex_name(c),
                            given_number(p, pointer, value)));
  };
  return (fmt::format("{} lies in polygon {}, on the scan line through {} on edge {}{} and {} on edge {}{}: {}, {}, {}.",
                            P, s.face, Q.name, Q.from, Q.to, R.name, R.from, R.to,
                            ratio(sym("u"), Q.from, Q.name, Q.to, Q.pointer + "/ratio", Q.ratio),
                            ratio(sym("w"), R.from, R.name, R.to, R.pointer + "/ratio", R.ratio),
                            ratio(sym("t"), Q.name, P, R.name, s.pointer + "/span_ratio", s.span_ratio)));
}


}  // namespace

std::string plane_latex(const Vec3& normal, double d, const std::array<std::string, 4>& written) {
  static const char* const kVar[] = {"x", "y", "z"};
  // A coefficient as written: its sign apart, and in brackets when it is a sum.
  auto term = [&](int i, double c) -> std::pair<bool, std::string> {
    if (written[i].empty()) return {c < 0, format_given(std::fabs(c))};
    std::string latex = written[i];
    if (latex[0] == '-' && !has_top_level_sum(latex)) return {true, latex.substr(1)};
    if (has_top_level_sum(latex) || latex[0] == '-' || latex[0] == '+') {
      latex = latex.find("\\frac") != std::string::npos ? "\\left(" + latex + "\\right)" : "(" + latex + ")";
    }
    return {false, latex};
  };
  std::string s;
  for (int i = 0; i < 3; ++i) {
    const double c = normal[i];
    if (c == 0) continue;
    auto [negative, mag] = term(i, c);
    if (mag == "1") mag.clear();
    s += (s.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ")) + mag + kVar[i];
  }
  if (d != 0) {
    auto [negative, mag] = term(3, d);
    s += (negative ? " - " : " + ") + mag;
  }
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
        p.point.position ? ", at " + math(quantities::position_symbol(latex_name(P)) + " = " + point_latex(p, "/point/position", *p.point.position)) + ","
                         : "";
    out.push_back(fmt::format("At the point {}{} the surface has the normal {}.", P, at,
                              math(named_symbol("N", P) + " = " + given_vector(p, "/point/normal", *p.point.normal))));
  }
  for (const auto& f : p.faces) {
    const std::string N = named_symbol("N", f.name);
    switch (f.given) {
      case Face::Given::Normal:
        out.push_back(fmt::format("Polygon {} has the normal {}.", f.name, math(N + " = " + given_vector(p, f.pointer + "/normal", f.normal))));
        break;
      case Face::Given::Plane: {
        const std::string plane = f.pointer + "/plane";
        std::array<std::string, 4> coefficients;
        for (size_t i = 0; i < 4; ++i) {
          const WrittenNumber* w = p.written_at(plane + "/" + std::to_string(i));
          if (w) coefficients[i] = w->exact.latex;
        }
        // The normal is the plane's first three numbers, so it is written as they are.
        out.push_back(fmt::format("Polygon {} lies in the plane {}, so its normal is {}.", f.name,
                                  math(plane_latex(f.normal, f.plane_d, coefficients)),
                                  math(N + " = " + given_vector(p, plane, f.normal))));
        break;
      }
      case Face::Given::Vertices: {
        std::string corners;
        for (size_t i = 0; i < f.corners.size(); ++i) {
          // Each corner its own span, and a line may end before any of them.
          corners += std::string(i ? "," : "") + list_break() + " " + math(quantities::subscript("P", latex_name(f.name) + "," + std::to_string(i + 1)) +
                                            " = " + point_latex(p, f.pointer + "/vertices/" + std::to_string(i), f.corners[i]));
        }
        out.push_back(fmt::format("Polygon {} has the vertices{}, counter-clockwise seen from the front.", f.name, corners));
        break;
      }
    }
  }
  for (const auto& v : p.vertices) {
    const std::string at =
        v.position ? ", at " + math(quantities::position_symbol(latex_name(v.name)) + " = " + point_latex(p, v.pointer + "/position", *v.position)) + ","
                   : "";
    if (v.normal) {
      out.push_back(fmt::format("Vertex {}{} has the normal {}.", v.name, at,
                                math(named_symbol("N", v.name) + " = " + given_vector(p, v.pointer + "/normal", *v.normal))));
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
        l.at_infinity() ? "at infinity in the direction " + math(quantities::subscript("L", li) + " = " + given_vector(p, l.pointer + "/direction", l.direction))
                        : "a point light at " + math(quantities::light_position_symbol(p, k) + " = " + point_latex(p, l.pointer + "/position", *l.position));
    out.push_back(fmt::format("{} {}, with intensity {}.",
                              p.lights.size() > 1 ? fmt::format("Light {} is", k + 1) : std::string("The light is"),
                              where, math(I + " = " + given_number(p, l.pointer + "/intensity", l.intensity))));
  }
  if (p.viewer) out.push_back(fmt::format("The eye is in the direction {}.", math("V = " + given_vector(p, "/viewer", *p.viewer))));
  if (p.eye) {
    out.push_back(fmt::format("The eye is at {}.",
                              math(std::string(quantities::eye_position_symbol()) + " = " + point_latex(p, "/eye", *p.eye))));
  }
  std::vector<std::string> material{math("k_a = " + given_number(p, "/material/ka", p.material.ka)),
                                    math("k_d = " + given_number(p, "/material/kd", p.material.kd))};
  if (p.specular != Specular::None) {
    material.push_back(math("k_s = " + given_number(p, "/material/ks", p.material.ks)));
    material.push_back(math("n = " + given_number(p, "/material/n", p.material.n)));
  }
  const Attenuation& a = p.attenuation;
  const std::string attenuation =
      a.form == Attenuation::Form::Notes
          ? fmt::format("the attenuation is {}, {}", math("d = " + given_number(p, "/attenuation/d", a.d)),
                        math("K = " + given_number(p, "/attenuation/K", a.K)))
          : fmt::format("the light fades with the distance d to it by the factor {}{}, where {}",
                        math(a.clamp ? "f = \\min\\left(1, \\frac{1}{a_0 + a_1 d + a_2 d^{2}}\\right)"
                                     : "f = \\frac{1}{a_0 + a_1 d + a_2 d^{2}}"),
                        a.clamp ? " (never more than 1)" : "",
                        and_list({math("a_0 = " + given_number(p, "/attenuation/a0", a.a0)),
                                  math("a_1 = " + given_number(p, "/attenuation/a1", a.a1)),
                                  math("a_2 = " + given_number(p, "/attenuation/a2", a.a2))}));
  out.push_back(fmt::format("The ambient light is {}; the material has {}; {}.",
                            math("I_a = " + given_number(p, "/ambient", p.ambient)), and_list(material), attenuation));
  if (p.colour()) {
    out.push_back("Intensities and coefficients in brackets are given per channel, (red, green, blue); a single "
                  "number applies to all three.");
  }
  if (p.single_point()) return out;  // no polygon, so no scan line
  for (const auto& s : p.points) out.push_back(describe_point(p, s));
  return out;
}

namespace {

// The question about a single point: its data, the specular convention, and what to
// calculate; nothing to interpolate.
std::string compose_point_statement(const Problem& p, const std::vector<std::string>& given) {
  std::string s;
  for (const auto& sentence : given) s += (s.empty() ? "" : " ") + sentence;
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

std::string compose_statement(const Problem& p) { return compose_statement(p, describe_given(p)); }

std::string compose_statement(const Problem& p, const std::vector<std::string>& given) {
  if (p.single_point()) return compose_point_statement(p, given);
  std::string s;
  for (const auto& sentence : given) s += (s.empty() ? "" : " ") + sentence;
  const bool averaged = std::any_of(p.vertices.begin(), p.vertices.end(), [](const Vertex& v) { return !v.normal; });
  if (averaged) {
    s += p.vertex_normals == VertexNormals::Sum
             ? " Take the normal at a vertex as the sum of the normals of the polygons that meet there."
             : " Take the normal at a vertex as the sum of the unit normals of the polygons that meet there.";
  }
  // The weights change the answer, so the question says which end gets u; coordinates and
  // barycentric weights fix them.
  const auto ratios = std::find_if(p.points.begin(), p.points.end(),
                                   [](const SamplePoint& s) { return s.placement == Placement::Ratios; });
  if (ratios != p.points.end()) {
    const auto& Q = ratios->edges[0];
    const std::string XQ = quantities::subscript("X", latex_name(Q.name)),
                      XA = quantities::subscript("X", latex_name(Q.from)), XB = quantities::subscript("X", latex_name(Q.to));
    s += " Interpolate any quantity X as " +
         math(p.weights == Weights::Linear ? XQ + " = (1 - u) " + XA + " + u " + XB : XQ + " = u " + XA + " + (1 - u) " + XB) +
         ", and likewise along the other edge and the scan line.";
  }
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
  std::vector<std::string> points;
  for (const auto& pt : p.points) points.push_back(pt.name);
  s += fmt::format(" Calculate the intensity at {} by {} shading, to {} decimal place{}.", and_list(points), and_list(names),
                   p.decimals, p.decimals == 1 ? "" : "s");
  return s;
}

}  // namespace shadestep
