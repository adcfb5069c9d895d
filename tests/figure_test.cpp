#include "render/figure.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "problem/spec.h"

using namespace shadestep;

namespace {

// A problem whose point lies on edges `first` and `second` (pairs of vertex names).
Problem problem_with_edges(const std::string& q_from, const std::string& q_to, double u, const std::string& r_from,
                           const std::string& r_to, double w, double t) {
  const auto doc = nlohmann::json::parse(R"({
    "title": "t", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]},
                 {"name": "C", "faces": ["1"]}, {"name": "D&<", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.1, "ks": 0.1, "n": 1},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "B", "to": "C", "ratio": 0.5}]}})");
  Problem p = parse_problem(doc, "test.json");
  p.point.edges[0] = {"Q", q_from, q_to, u, ""};
  p.point.edges[1] = {"R", r_from, r_to, w, ""};
  p.point.span_ratio = t;
  return p;
}

const FigurePoint& vertex(const FigureLayout& f, const std::string& name) {
  for (const auto& v : f.outline) {
    if (v.name == name) return v;
  }
  FAIL("no vertex " << name);
  throw;
}

double distance(const FigurePoint& a, const FigurePoint& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Every point of the figure by name: the vertices, Q, R and P.
std::vector<FigurePoint> named_points(const FigureLayout& f) {
  std::vector<FigurePoint> all = f.outline;
  for (const FigurePoint* p : {&f.Q, &f.R, &f.P}) all.push_back(*p);
  return all;
}

const FigurePoint& named(const std::vector<FigurePoint>& points, const std::string& name) {
  for (const auto& p : points) {
    if (p.name == name) return p;
  }
  FAIL("no point " << name);
  throw;
}

// The gap between two labels' boxes along x or y, negative when they overlap.
double label_gap(const FigureLabel& a, const FigureLabel& b) {
  const double gx = std::fabs(a.x - b.x) - (a.width + b.width) / 2;
  const double gy = std::fabs(a.y - b.y) - (a.height + b.height) / 2;
  return std::max(gx, gy);
}

// How far the point is from the label's box, 0 inside it.
double distance_to_label(const FigurePoint& p, const FigureLabel& l) {
  const double dx = std::max(std::fabs(p.x - l.x) - l.width / 2, 0.0);
  const double dy = std::max(std::fabs(p.y - l.y) - l.height / 2, 0.0);
  return std::hypot(dx, dy);
}

std::vector<std::vector<std::string>> label_names(const FigureLayout& f) {
  std::vector<std::vector<std::string>> out;
  for (const auto& l : f.labels) out.push_back(l.names);
  return out;
}

using Names = std::vector<std::vector<std::string>>;

}  // namespace

TEST_CASE("The figure puts Q, R and P at the problem's ratios and the scan line level", "[figure]") {
  const FigureLayout f = figure_layout(problem_with_edges("A", "B", 0.4, "B", "C", 0.7, 0.25));
  REQUIRE(f.outline.size() == 3);
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(distance(A, f.Q) / distance(A, B) == Approx(0.4).margin(1e-12));                       // AQ/AB
  CHECK(distance(B, f.R) / distance(B, C) == Approx(0.7).margin(1e-12));                       // BR/BC
  CHECK(distance(f.Q, f.P) / distance(f.Q, f.R) == Approx(0.25).margin(1e-12));                // QP/QR
  CHECK(distance(f.Q, f.P) + distance(f.P, f.R) == Approx(distance(f.Q, f.R)).margin(1e-12));  // P on QR
  CHECK(f.Q.y == Approx(f.R.y).margin(1e-12));
  CHECK(f.scan_y0 == Approx(f.Q.y).margin(1e-12));
  CHECK(f.scan_x0 < f.Q.x);
  CHECK(f.scan_x1 > f.R.x);
}

TEST_CASE("The figure keeps the ratios when the edges run towards the shared vertex", "[figure]") {
  // Q on BA and R on CB: both measured towards B.
  const FigureLayout f = figure_layout(problem_with_edges("B", "A", 0.3, "C", "B", 0.6, 0.5));
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(distance(B, f.Q) / distance(B, A) == Approx(0.3).margin(1e-12));
  CHECK(distance(C, f.R) / distance(C, B) == Approx(0.6).margin(1e-12));
  CHECK(f.Q.y == Approx(f.R.y).margin(1e-12));
}

TEST_CASE("Edges without a common vertex make a quadrilateral with a level scan line", "[figure]") {
  const FigureLayout f = figure_layout(problem_with_edges("A", "B", 0.2, "C", "D&<", 0.9, 0.5));
  REQUIRE(f.outline.size() == 4);
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C"), &D = vertex(f, "D&<");
  CHECK(distance(A, f.Q) / distance(A, B) == Approx(0.2).margin(1e-12));
  CHECK(distance(C, f.R) / distance(C, D) == Approx(0.9).margin(1e-12));
  CHECK(f.Q.y == Approx(f.R.y).margin(1e-12));
  // Around the outline A B D C: AB and CD are sides, not diagonals.
  CHECK(f.outline[0].name == "A");
  CHECK(f.outline[1].name == "B");
  CHECK(f.outline[2].name == "D&<");
  CHECK(f.outline[3].name == "C");
}

TEST_CASE("A ratio near a vertex gives up a level scan line rather than flatten the triangle", "[figure]") {
  const FigureLayout f = figure_layout(problem_with_edges("A", "B", 0.95, "B", "C", 0.9, 0.5));
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(std::fabs(B.y - A.y) == Approx(std::fabs(B.y - C.y)).margin(1e-12));
  CHECK(distance(A, f.Q) / distance(A, B) == Approx(0.95).margin(1e-12));
  CHECK(distance(B, f.R) / distance(B, C) == Approx(0.9).margin(1e-12));
}

TEST_CASE("Figure labels are escaped for XML and for LaTeX", "[figure]") {
  const FigureLayout f = figure_layout(problem_with_edges("A", "B", 0.5, "C", "D&<", 0.5, 0.5));
  const std::string svg = figure_svg(f);
  CHECK(svg.find(">D&amp;&lt;</text>") != std::string::npos);
  CHECK(svg.find("D&<") == std::string::npos);
  CHECK(svg.find("stroke-dasharray") != std::string::npos);
  const std::string tikz = figure_tikz(f);
  CHECK(tikz.find("{$\\text{D\\&\\textless{}}$}") != std::string::npos);
  CHECK(tikz.find("\\draw[dashed]") != std::string::npos);
}

TEST_CASE("A point on a vertex or on another point is labelled once, with both names", "[figure]") {
  // Q on AB, R on BC: B is the top of the triangle. A ratio of 0 puts Q on A, 1 on B.
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 0, "B", "C", 0.5, 0.5))) ==
        Names{{"Q", "A"}, {"B"}, {"C"}, {"R"}, {"P"}});
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 1, "B", "C", 0.5, 0.5))) ==
        Names{{"A"}, {"Q", "B"}, {"C"}, {"R"}, {"P"}});
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 0.5, "B", "C", 1, 0.5))) ==
        Names{{"A"}, {"B"}, {"R", "C"}, {"Q"}, {"P"}});
  // A span ratio of 0 puts P on Q, 1 on R.
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 0.5, "B", "C", 0.5, 0))) ==
        Names{{"A"}, {"B"}, {"C"}, {"P", "Q"}, {"R"}});
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 0.5, "B", "C", 0.5, 1))) ==
        Names{{"A"}, {"B"}, {"C"}, {"Q"}, {"P", "R"}});
  // Q and R both on B, and so P too.
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 1, "B", "C", 0, 0.5))) ==
        Names{{"A"}, {"P", "Q", "R", "B"}, {"C"}});
  // On the quadrilateral A B D C, Q on B and R on C, P on R.
  CHECK(label_names(figure_layout(problem_with_edges("A", "B", 1, "C", "D", 0, 1))) ==
        Names{{"A"}, {"Q", "B"}, {"D"}, {"P", "R", "C"}});
}

TEST_CASE("No label overlaps another or covers a point, whatever the ratios", "[figure]") {
  struct Edges {
    const char *q_from, *q_to, *r_from, *r_to;
  };
  const Edges shapes[] = {{"A", "B", "B", "C"},   // a triangle, both edges from A towards C
                          {"B", "A", "C", "B"},   // the same, measured towards B
                          {"A", "B", "C", "D"},   // a quadrilateral
                          {"A", "B", "A", "B"}};  // both points on one edge
  const double ratios[] = {0, 0.02, 0.5, 0.98, 1};
  for (const auto& e : shapes) {
    for (double u : ratios) {
      for (double w : ratios) {
        for (double t : ratios) {
          INFO(e.q_from << e.q_to << " at " << u << ", " << e.r_from << e.r_to << " at " << w << ", span " << t);
          const FigureLayout f = figure_layout(problem_with_edges(e.q_from, e.q_to, u, e.r_from, e.r_to, w, t));
          const std::vector<FigurePoint> points = named_points(f);
          // Each point is named in exactly one label, and a label names only points at one spot.
          for (const auto& p : points) {
            int times = 0;
            for (const auto& l : f.labels)
              times += static_cast<int>(std::count(l.names.begin(), l.names.end(), p.name));
            CHECK(times == 1);
          }
          for (const auto& l : f.labels) {
            for (const auto& name : l.names) CHECK(distance(named(points, name), named(points, l.names[0])) < 1e-9);
          }
          for (size_t i = 0; i < f.labels.size(); ++i) {
            INFO(f.labels[i].names[0]);
            // Two labels: apart by more than a hair (different spots have different labels).
            for (size_t j = i + 1; j < f.labels.size(); ++j) CHECK(label_gap(f.labels[i], f.labels[j]) > 0.02);
            // No label on a dot or a vertex: a dot is 1.5 pt (0.05 cm) across.
            for (const auto& p : points) CHECK(distance_to_label(p, f.labels[i]) > 0.06);
          }
        }
      }
    }
  }
}

TEST_CASE("A shared label reads \"P = Q = B\" in TikZ and in the SVG", "[figure]") {
  const FigureLayout f = figure_layout(problem_with_edges("A", "B", 1, "B", "C", 0.5, 0));
  const std::string tikz = figure_tikz(f);
  CHECK(tikz.find("{$P = Q = B$}") != std::string::npos);
  CHECK(tikz.find("{$P$}") == std::string::npos);
  CHECK(tikz.find("{$B$}") == std::string::npos);
  const std::string svg = figure_svg(f);
  CHECK(svg.find(">P = Q = B</text>") != std::string::npos);
  CHECK(svg.find(">B</text>") == std::string::npos);
}

TEST_CASE("A polygon whose vertices have positions is drawn to scale, its scan line level", "[figure]") {
  // A right angle at A, AB twice AC: A (0, 0, 0), B (4, 0, 0), C (0, 2, 0) in z = 0. Q is on AB
  // at 0.5 and R on CB at 0.5: QR runs from (2, 0) to (2, 1), up the page, so the figure is
  // turned a quarter to lay it level.
  const auto doc = nlohmann::json::parse(R"({
    "title": "t", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"], "position": [0, 0, 0]}, {"name": "B", "faces": ["1"], "position": [4, 0, 0]},
                 {"name": "C", "faces": ["1"], "position": [0, 2, 0]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.1, "ks": 0.1, "n": 1},
    "point": {"name": "P", "face": "1", "span_ratio": 0.25,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "C", "to": "B", "ratio": 0.5}]}})");
  const FigureLayout f = figure_layout(parse_problem(doc, "t.json"));
  REQUIRE(f.outline.size() == 3);
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(distance(A, B) / distance(A, C) == Approx(2));
  CHECK((B.x - A.x) * (C.x - A.x) + (B.y - A.y) * (C.y - A.y) == Approx(0).margin(1e-12));  // the right angle
  // The longer side of the bounding box is 6 cm: AB, turned upright, so 1.5 cm a unit.
  CHECK(distance(A, B) == Approx(6));
  CHECK(distance(A, f.Q) / distance(A, B) == Approx(0.5));
  CHECK(distance(C, f.R) / distance(C, B) == Approx(0.5));
  CHECK(f.Q.y == Approx(f.R.y).margin(1e-12));
  CHECK(distance(f.Q, f.P) / distance(f.Q, f.R) == Approx(0.25));
}

TEST_CASE("A triangle on the screen is drawn to scale as the screen has it", "[figure]") {
  // Rogers on the screen: A (0, 5), B (10, 20), C (20, 0); P (9.5, 14). 20 units wide and
  // high: 0.3 cm a unit.
  const FigureLayout f = figure_layout(load_problem(SHADESTEP_SOURCE_DIR "/problems/rogers-on-the-screen.json"));
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(B.x - A.x == Approx(3));
  CHECK(B.y - A.y == Approx(4.5));
  CHECK(C.x - A.x == Approx(6));
  CHECK(C.y - A.y == Approx(-1.5));
  CHECK(f.P.x - A.x == Approx(9.5 * 0.3));
  CHECK(f.P.y - A.y == Approx(9 * 0.3));
  CHECK(f.Q.y == Approx(f.P.y));
  CHECK(f.R.y == Approx(f.P.y));
}

namespace {

size_t occurrences(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// A triangle whose point is placed by barycentric weights α, β, γ (the weights of A, B, C).
Problem barycentric_problem(double alpha, double beta, double gamma) {
  auto doc = nlohmann::json::parse(R"({
    "title": "t", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.1, "ks": 0.1, "n": 1},
    "point": {"name": "P", "face": "1", "barycentric": {}}})");
  doc["point"]["barycentric"] = {{"A", alpha}, {"B", beta}, {"C", gamma}};
  return parse_problem(doc, "t.json");
}

}  // namespace

TEST_CASE("A point placed by barycentric weights is drawn in its triangle, with no Q, R or scan line", "[figure]") {
  // P = 0.2 A + 0.3 B + 0.5 C: the solution finds I_P in one step, so the figure has the
  // triangle, its three vertices named, and P.
  const Problem p = barycentric_problem(0.2, 0.3, 0.5);
  const FigureLayout f = figure_layout(p);
  CHECK_FALSE(f.scan_line);
  REQUIRE(f.outline.size() == 3);
  const auto &A = vertex(f, "A"), &B = vertex(f, "B"), &C = vertex(f, "C");
  CHECK(f.P.x == Approx(0.2 * A.x + 0.3 * B.x + 0.5 * C.x).margin(1e-12));
  CHECK(f.P.y == Approx(0.2 * A.y + 0.3 * B.y + 0.5 * C.y).margin(1e-12));
  // The labels: the vertices in the outline's order, then P; none for Q or R.
  Names expected;
  for (const auto& v : f.outline) expected.push_back({v.name});
  expected.push_back({"P"});
  CHECK(label_names(f) == expected);
  for (const auto& l : f.labels) {  // and no label on a dot or a vertex
    for (const auto& v : f.outline) CHECK(distance_to_label(v, l) > 0.06);
    CHECK(distance_to_label(f.P, l) > 0.06);
  }

  const std::string tikz = figure_tikz(f);
  CHECK(tikz.find("\\draw[dashed]") == std::string::npos);
  CHECK(occurrences(tikz, "circle (1.5pt)") == 1);  // P's dot alone
  CHECK(occurrences(tikz, "\\node at") == 4);
  for (const char* name : {"{$A$}", "{$B$}", "{$C$}", "{$P$}"}) CHECK(tikz.find(name) != std::string::npos);
  CHECK(tikz.find("{$Q$}") == std::string::npos);
  CHECK(tikz.find("{$R$}") == std::string::npos);

  const std::string svg = figure_svg(f);
  CHECK(svg.find("stroke-dasharray") == std::string::npos);
  CHECK(svg.find("<line") == std::string::npos);
  CHECK(occurrences(svg, "<circle") == 1);
  CHECK(occurrences(svg, "</text>") == 4);
  for (const char* name : {">A</text>", ">B</text>", ">C</text>", ">P</text>"})
    CHECK(svg.find(name) != std::string::npos);

  CHECK(figure_description(p) == "Polygon 1 with its vertices and P marked");
}

TEST_CASE("The centroid is drawn at the triangle's centroid, and a weight of 1 puts P on its vertex", "[figure]") {
  // The CGSE exercise: G the centroid of triangle AOB.
  const Problem cgse = load_problem(SHADESTEP_SOURCE_DIR "/problems/cgse-gouraud-centre.json");
  const FigureLayout f = figure_layout(cgse);
  CHECK_FALSE(f.scan_line);
  REQUIRE(f.outline.size() == 3);
  const double cx = (f.outline[0].x + f.outline[1].x + f.outline[2].x) / 3;
  const double cy = (f.outline[0].y + f.outline[1].y + f.outline[2].y) / 3;
  CHECK(f.P.x == Approx(cx).margin(1e-12));
  CHECK(f.P.y == Approx(cy).margin(1e-12));
  CHECK(label_names(f) == Names{{f.outline[0].name}, {f.outline[1].name}, {f.outline[2].name}, {"G"}});
  CHECK(figure_tikz(f).find("\\draw[dashed]") == std::string::npos);
  CHECK(figure_description(cgse) == "Polygon AOB with its vertices and G marked");
  // P = B: one label, "P = B" where B's would be, and no Q or R in it.
  const FigureLayout at_b = figure_layout(barycentric_problem(0, 1, 0));
  CHECK(label_names(at_b) == Names{{"P", "B"}, {"A"}, {"C"}});
}

TEST_CASE("A point on its scan line is described by it", "[figure]") {
  const Problem rogers = load_problem(SHADESTEP_SOURCE_DIR "/problems/rogers-surface.json");
  CHECK(figure_description(rogers) == "Polygon 3 with the scan line through Q, P and R");
  CHECK(figure_layout(rogers).scan_line);
}
