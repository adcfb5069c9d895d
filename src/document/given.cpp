#include "document/given.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "derive/derivation.h"
#include "derive/givens.h"
#include "derive/vertex_normals.h"
#include "problem/technique_info.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "text/rich_text.h"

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

// The number the file wrote as a string at pointer/i, if any. Most files write none, and
// then no pointer is made.
const WrittenNumber* written_at(const Problem& p, const std::string& pointer, int i) {
  if (p.written.empty()) return nullptr;
  return p.written_at(pointer + "/" + std::to_string(i));
}

// The number at pointer (or pointer/i) as the problem wrote it, appended: the expression
// typeset, or the decimal.
void append_written(std::string& out, const WrittenNumber* w, double x) {
  if (w)
    out += w->exact.latex;
  else
    append_given(out, x);
}

// Whether the number at pointer (count 1), or any of pointer/0 … pointer/count−1, was
// written as an expression.
bool any_expression(const Problem& p, const std::string& pointer, int count) {
  if (p.written.empty()) return false;
  if (count == 1) return p.has_expression(pointer);
  for (int i = 0; i < count; ++i) {
    if (p.has_expression(pointer + "/" + std::to_string(i))) return true;
  }
  return false;
}

// " = 0.5" or " \approx 0.577" after a datum written as an expression (the `count` values
// at pointer, laid out by layout), appended; nothing when it was written with decimals alone.
template <class Layout>
void append_value_after(std::string& out, const Problem& p, const std::string& pointer, const double* values, int count,
                        Layout layout) {
  if (!any_expression(p, pointer, count)) return;
  const int places = std::max(p.decimals, kMinValuePlaces);
  bool exact = true;
  std::vector<std::string> shown;
  for (int i = 0; i < count; ++i) {
    auto [text, is_exact] = value_shown(values[i], places);
    shown.push_back(text);
    exact = exact && is_exact;
  }
  out += exact ? " = " : " \\approx ";
  out += layout(shown);
}

std::string tuple(const std::vector<std::string>& c) { return "(" + c[0] + ", " + c[1] + ", " + c[2] + ")"; }

// Whether latex has a sum or difference outside any brackets, so that it needs brackets
// as a factor: (1 + 2)\hat{i}.
bool has_top_level_sum(const std::string& latex) {
  int depth = 0;
  for (size_t i = 0; i < latex.size(); ++i) {
    const char c = latex[i];
    if (c == '{' || c == '(')
      ++depth;
    else if (c == '}' || c == ')')
      --depth;
    else if (depth == 0 && i > 0 && (c == '+' || c == '-') && latex[i - 1] == ' ')
      return true;
  }
  return false;
}

// A component of a vector as written, ready to stand before its unit vector.
std::string vector_component(const WrittenNumber* w, double x) {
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

// A given vector as written, then its value when it was written with expressions, appended:
// L = \sin 60^\circ\,\hat{i} + \cos 60^\circ\,\hat{k} \approx 0.866\hat{i} + 0.5\hat{k}.
void append_given_vector(std::string& out, const Problem& p, const std::string& pointer, const Vec3& v) {
  const std::string c[3] = {vector_component(written_at(p, pointer, 0), v.x),
                            vector_component(written_at(p, pointer, 1), v.y),
                            vector_component(written_at(p, pointer, 2), v.z)};
  append_vector_latex(out, {c[0], c[1], c[2]}, true);
  const double values[] = {v.x, v.y, v.z};
  append_value_after(out, p, pointer, values, 3,
                     [](const std::vector<std::string>& shown) { return vector_latex(shown, true); });
}

// A number or a point (x, y, z) or colour (r, g, b) as the problem wrote it, then its value
// likewise, appended.
void append_given_number(std::string& out, const Problem& p, const std::string& pointer, double x) {
  append_written(out, p.written.empty() ? nullptr : p.written_at(pointer), x);
  append_value_after(out, p, pointer, &x, 1, [](const std::vector<std::string>& shown) { return shown[0]; });
}

void append_given_triple(std::string& out, const Problem& p, const std::string& pointer, const double (&v)[3]) {
  for (int i = 0; i < 3; ++i) {
    out += i == 0 ? "(" : ", ";
    append_written(out, written_at(p, pointer, i), v[i]);
  }
  out += ')';
  append_value_after(out, p, pointer, v, 3, tuple);
}

void append_given_number(std::string& out, const Problem& p, const std::string& pointer, const Value& v) {
  if (v.is_number()) return append_given_number(out, p, pointer, v[0]);
  append_given_triple(out, p, pointer, {v[0], v[1], v[2]});
}

// "symbol = " and the datum at pointer, as a math span.
template <class Datum>
std::string given_math(const std::string& symbol, const Problem& p, const std::string& pointer, const Datum& datum) {
  std::string latex = symbol;
  latex += " = ";
  if constexpr (std::is_same_v<Datum, Vec3>)
    append_given_vector(latex, p, pointer, datum);
  else
    append_given_number(latex, p, pointer, datum);
  return math(latex);
}

// A point's position "(x, y, z)" as written, as a math span after "symbol = ".
std::string point_math(const std::string& symbol, const Problem& p, const std::string& pointer, const Vec3& v) {
  std::string latex = symbol;
  latex += " = ";
  append_given_triple(latex, p, pointer, {v.x, v.y, v.z});
  return math(latex);
}

std::string given_number(const Problem& p, const std::string& pointer, double x) {
  std::string out;
  append_given_number(out, p, pointer, x);
  return out;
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
    return (
        fmt::format("On the screen (x to the right, y upwards) the triangle has its vertices {}, and {}{} is at {}.",
                    and_list(places), P, in_face,
                    math("(" + given_number(p, at + "/0", s.screen_P[0]) + ", " +
                         given_number(p, at + "/1", s.screen_P[1]) + ")")));
  }
  if (s.placement == Placement::Barycentric) {
    const auto& w = s.barycentric;
    if (w[0] == 1.0 / 3 && w[1] == 1.0 / 3 && w[2] == 1.0 / 3) {
      return (
          fmt::format("{}{} is the centroid of the triangle {}{}{}: {}.", P, in_face, tri[0], tri[1], tri[2],
                      math(latex_name(P) + " = " + sym("\\alpha") + " " + latex_name(tri[0]) + " + " + sym("\\beta") +
                           " " + latex_name(tri[1]) + " + " + sym("\\gamma") + " " + latex_name(tri[2]) + ", \\ " +
                           sym("\\alpha") + " = " + sym("\\beta") + " = " + sym("\\gamma") + " = \\frac{1}{3}")));
    } else {
      static const char* const kGreek[] = {"\\alpha", "\\beta", "\\gamma"};
      std::vector<std::string> weights;
      for (size_t i = 0; i < 3; ++i) {
        weights.push_back(math(sym(kGreek[i]) + " = " + given_number(p, s.pointer + "/barycentric/" + tri[i], w[i])));
      }
      return (
          fmt::format("{}{} is the point {} of the triangle, with {}.", P, in_face,
                      math(latex_name(P) + " = " + sym("\\alpha") + " " + latex_name(tri[0]) + " + " + sym("\\beta") +
                           " " + latex_name(tri[1]) + " + " + sym("\\gamma") + " " + latex_name(tri[2])),
                      and_list(weights)));
    }
  }
  // u = AQ/AB = 0.25
  auto ratio = [&](const std::string& symbol, const std::string& a, const std::string& b, const std::string& c,
                   const std::string& pointer, double value) {
    const std::string A = latex_name(a);
    std::string latex = concat({symbol, " = ", A, latex_name(b), "/", A, latex_name(c), " = "});
    append_given_number(latex, p, pointer, value);
    return math(latex);
  };
  // Given intensities need no polygon: then P lies on the scan line alone.
  const std::string polygon = s.face.empty() ? std::string(" lies") : concat({" lies in polygon ", s.face, ","});
  return concat({P, polygon, " on the scan line through ", Q.name, " on edge ", Q.from, Q.to, " and ", R.name,
                 " on edge ", R.from, R.to, ": ", ratio(sym("u"), Q.from, Q.name, Q.to, Q.pointer + "/ratio", Q.ratio),
                 ", ", ratio(sym("w"), R.from, R.name, R.to, R.pointer + "/ratio", R.ratio), ", ",
                 ratio(sym("t"), Q.name, P, R.name, s.pointer + "/span_ratio", s.span_ratio), "."});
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
    s += s.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    s += mag;
    s += kVar[i];
  }
  if (d != 0) {
    auto [negative, mag] = term(3, d);
    s += negative ? " - " : " + ";
    s += mag;
  }
  s += " = 0";
  return s;
}

std::string describe_precision(const Problem& p) {
  const std::string places = p.decimals == 1 ? "1 decimal place" : fmt::format("{} decimal places", p.decimals);
  return p.carry == Carry::Exact
             ? fmt::format("Numbers are shown rounded to {}; each step uses the earlier results at full precision.",
                           places)
             : fmt::format(
                   "Numbers are rounded to {}, and each step uses the earlier results as rounded, as in a "
                   "hand calculation.",
                   places);
}

namespace {
void describe_illumination(const Problem& p, std::vector<std::string>& out);
}  // namespace

std::vector<std::string> describe_given(const Problem& p) {
  std::vector<std::string> out;
  out.reserve(p.faces.size() + p.vertices.size() + p.lights.size() + p.points.size() + 4);
  if (p.single_point()) {
    const std::string& P = p.point.name;
    const std::string at =
        p.point.position
            ? concat({", at ",
                      point_math(quantities::position_symbol(latex_name(P)), p, "/point/position", *p.point.position),
                      ","})
            : "";
    out.push_back(concat({"At the point ", P, at, " the surface has the normal ",
                          given_math(named_symbol("N", P), p, "/point/normal", *p.point.normal), "."}));
  }
  const quantities::CornerSymbols corner_symbol(p);
  for (const auto& f : p.faces) {
    const std::string N = named_symbol("N", f.name);
    switch (f.given) {
      case Face::Given::Normal:
        out.push_back(
            concat({"Polygon ", f.name, " has the normal ", given_math(N, p, f.pointer + "/normal", f.normal), "."}));
        break;
      case Face::Given::Plane: {
        const std::string plane = f.pointer + "/plane";
        std::array<std::string, 4> coefficients;
        for (int i = 0; i < 4; ++i) {
          if (const WrittenNumber* w = written_at(p, plane, i)) coefficients[i] = w->exact.latex;
        }
        // The normal is the plane's first three numbers, so it is written as they are.
        out.push_back(
            concat({"Polygon ", f.name, " lies in the plane ", math(plane_latex(f.normal, f.plane_d, coefficients)),
                    ", so its normal is ", given_math(N, p, plane, f.normal), "."}));
        break;
      }
      case Face::Given::Vertices: {
        if (!f.corner_vertices.empty()) {  // named vertices, whose positions the vertices' sentences give
          out.push_back(concat({"Polygon ", f.name, " has the vertices ", and_list(f.corner_vertices),
                                ", counter-clockwise seen from the front."}));
          break;
        }
        std::string corners;
        for (size_t i = 0; i < f.corners.size(); ++i) {
          // Each corner its own span, and a line may end before any of them.
          corners += std::string(i ? "," : "") + list_break() + " " +
                     point_math(corner_symbol(f, i), p, f.pointer + "/vertices/" + std::to_string(i), f.corners[i]);
        }
        out.push_back(
            concat({"Polygon ", f.name, " has the vertices", corners, ", counter-clockwise seen from the front."}));
        break;
      }
    }
  }
  for (const auto& v : p.vertices) {
    const std::string at = v.position ? concat({", at ",
                                                point_math(quantities::position_symbol(latex_name(v.name)), p,
                                                           v.pointer + "/position", *v.position),
                                                ","})
                                      : "";
    if (v.intensity) {
      out.push_back(concat({"At vertex ", v.name, at, " the intensity is given: ",
                            given_math(named_symbol("I", v.name), p, v.pointer + "/intensity", *v.intensity), "."}));
    } else if (v.normal) {
      out.push_back(concat({"Vertex ", v.name, at, " has the normal ",
                            given_math(named_symbol("N", v.name), p, v.pointer + "/normal", *v.normal), "."}));
    } else if (v.faces.size() == 1) {
      out.push_back(concat({"Vertex ", v.name, at, " belongs to polygon ", v.faces[0], " only."}));
    } else {
      const std::string_view comma_less =
          at.empty() ? std::string_view() : std::string_view(at).substr(0, at.size() - 1);
      out.push_back(concat({"Polygons ", and_list(v.faces), " meet at vertex ", v.name, comma_less, "."}));
    }
  }
  if (p.lit) describe_illumination(p, out);
  if (p.colour()) {
    out.push_back(
        concat({p.lit ? "Intensities and coefficients" : "Intensities",
                " in brackets are given per channel, (red, green, blue); a single number applies to all three."}));
  }
  if (p.single_point()) return out;  // no polygon, so no scan line
  for (const auto& s : p.points) out.push_back(describe_point(p, s));
  return out;
}

namespace {

// The lights, the eye, the ambient light, the material and the attenuation, a sentence each.
void describe_illumination(const Problem& p, std::vector<std::string>& out) {
  for (size_t k = 0; k < p.lights.size(); ++k) {
    const std::string li = quantities::light_index(p, k);
    const std::string I = li.empty() ? "I_l" : "I_{l," + li + "}";
    const Light& l = p.lights[k];
    const std::string where = l.at_infinity()
                                  ? "at infinity in the direction " + given_math(quantities::subscript("L", li), p,
                                                                                 l.pointer + "/direction", l.direction)
                                  : "a point light at " + point_math(quantities::light_position_symbol(p, k), p,
                                                                     l.pointer + "/position", *l.position);
    out.push_back(
        concat({p.lights.size() > 1 ? "Light " + std::to_string(k + 1) + " is" : std::string("The light is"), " ",
                where, ", with intensity ", given_math(I, p, l.pointer + "/intensity", l.intensity), "."}));
  }
  if (p.viewer) out.push_back(concat({"The eye is in the direction ", given_math("V", p, "/viewer", *p.viewer), "."}));
  if (p.eye)
    out.push_back(concat({"The eye is at ", point_math(quantities::eye_position_symbol(), p, "/eye", *p.eye), "."}));
  std::vector<std::string> material{given_math("k_a", p, "/material/ka", p.material.ka),
                                    given_math("k_d", p, "/material/kd", p.material.kd)};
  if (p.specular != Specular::None) {
    material.push_back(given_math("k_s", p, "/material/ks", p.material.ks));
    material.push_back(given_math("n", p, "/material/n", p.material.n));
  }
  const Attenuation& a = p.attenuation;
  std::string attenuation;  // none given: nothing to say, and nothing divides the light
  if (a.form == Attenuation::Form::Notes) {
    attenuation = concat({"; the attenuation is ", given_math("d", p, "/attenuation/d", a.d), ", ",
                          given_math("K", p, "/attenuation/K", a.K)});
  } else if (a.form == Attenuation::Form::Distance) {
    attenuation =
        concat({"; the light fades with the distance d to it by the factor ",
                math(a.clamp ? "f = \\min\\left(1, \\frac{1}{a_0 + a_1 d + a_2 d^{2}}\\right)"
                             : "f = \\frac{1}{a_0 + a_1 d + a_2 d^{2}}"),
                a.clamp ? " (never more than 1)" : "", ", where ",
                and_list({given_math("a_0", p, "/attenuation/a0", a.a0), given_math("a_1", p, "/attenuation/a1", a.a1),
                          given_math("a_2", p, "/attenuation/a2", a.a2)})});
  }
  out.push_back(concat({"The ambient light is ", given_math("I_a", p, "/ambient", p.ambient), "; the material has ",
                        and_list(material), attenuation, "."}));
}

// How a polygon's vertex normals and interpolations are made, where that changes the answer.
void append_interpolation_conventions(std::string& s, const Problem& p) {
  const bool averaged =
      std::any_of(p.vertices.begin(), p.vertices.end(), [](const Vertex& v) { return !v.faces.empty(); });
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
                      XA = quantities::subscript("X", latex_name(Q.from)),
                      XB = quantities::subscript("X", latex_name(Q.to));
    s += " Interpolate any quantity X as " +
         math(p.weights == Weights::Linear ? XQ + " = (1 - u) " + XA + " + u " + XB
                                           : XQ + " = u " + XA + " + (1 - u) " + XB) +
         ", and likewise along the other edge and the scan line.";
  }
}

// The specular term the problem takes, when it is not Phong's, and the parts of the
// intensity asked for.
void append_illumination_conventions(std::string& s, const Problem& p) {
  if (p.specular == Specular::Blinn) {
    s += " Take the specular term by Blinn's halfway vector, " + math("(\\hat{N} \\cdot \\hat{H})^{n}") + " with " +
         math("\\hat{H} = \\frac{\\hat{L} + \\hat{V}}{\\left|\\hat{L} + \\hat{V}\\right|}") + ".";
  } else if (p.specular == Specular::None) {
    s += " There is no specular term: the light is ambient and diffuse only.";
  }
  if (!p.components) return;
  s += p.specular == Specular::None ? " Give the ambient and diffuse parts of "
                                    : " Give the ambient, diffuse and specular parts of ";
  s += p.single_point() ? "the intensity as well as their sum." : "each intensity as well as their sum.";
}

// What to calculate: at the point by the illumination model, or at each point by each technique.
void append_calculate(std::string& s, const Problem& p) {
  const char* places = p.decimals == 1 ? "" : "s";
  if (p.single_point()) {
    s += fmt::format(" Calculate the intensity at {} by the illumination model, to {} decimal place{}.", p.point.name,
                     p.decimals, places);
    return;
  }
  std::vector<std::string> names;
  for (Technique t : p.techniques) names.push_back(technique_info(t).adjective);
  std::vector<std::string> points;
  for (const auto& pt : p.points) points.push_back(pt.name);
  s += fmt::format(" Calculate the intensity at {} by {} shading, to {} decimal place{}.", and_list(points),
                   and_list(names), p.decimals, places);
}

}  // namespace

std::string compose_statement(const Problem& p) { return compose_statement(p, describe_given(p)); }

// The one composed statement, for a polygon and a single point alike: the data, the
// conventions that change the answer, and what to calculate.
std::string compose_statement(const Problem& p, const std::vector<std::string>& given) {
  std::string s;
  for (const auto& sentence : given) s += (s.empty() ? "" : " ") + sentence;
  if (!p.single_point()) append_interpolation_conventions(s, p);  // a single point has nothing to interpolate
  append_illumination_conventions(s, p);
  append_calculate(s, p);
  return s;
}

}  // namespace shadestep
