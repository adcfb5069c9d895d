#include "document/document.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "derive/solver.h"
#include "document/commentary.h"
#include "document/given.h"
#include "render/render_latex.h"
#include "render/render_markdown.h"
#include "test_support.h"
#include "text/latex.h"
#include "text/rich_text.h"

using namespace shadestep;

namespace {

Problem square_problem(const std::string& title) {
  auto doc = nlohmann::json::parse(R"({
    "faces": [{"name": "1", "normal": [0, 0, 1]}, {"name": "2", "plane": [1, 0, 1, -2]}],
    "vertices": [{"name": "A", "faces": ["1", "2"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}], "ambient": 1, "viewer": [0, 1, 1],
    "material": {"ka": 0.15, "kd": 0.5, "ks": 0.8, "n": 2},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.4},
                        {"name": "R", "from": "B", "to": "C", "ratio": 0.7}]}})");
  doc["title"] = title;
  return parse_problem(doc, "test.json");
}

}  // namespace

TEST_CASE("A statement composed from the data says what is given and what to calculate", "[document]") {
  const std::string s = rich_to_plain(compose_statement(square_problem("t")));
  CHECK(s.rfind("Polygon 1 has the normal $N_{1} = \\hat{k}$. Polygon 2 lies in the plane $x + z - 2 = 0$", 0) == 0);
  CHECK(s.find("Polygons 1 and 2 meet at vertex A.") != std::string::npos);
  CHECK(s.find("$u = AQ/AB = 0.4$, $w = BR/BC = 0.7$, $t = QP/QR = 0.5$") != std::string::npos);
  CHECK(s.find("Take the normal at a vertex as the sum of the normals of the polygons that meet there.") !=
        std::string::npos);
  CHECK(s.find("Interpolate any quantity X as $X_{Q} = (1 - u) X_{A} + u X_{B}$") != std::string::npos);
  CHECK(s.find("Calculate the intensity at P by flat, Gouraud and Phong shading, to 2 decimal places.") !=
        std::string::npos);
}

TEST_CASE("A polygon's corners are each their own math, and LaTeX may end a line before any of them", "[document]") {
  auto doc = nlohmann::json::parse(R"({
    "title": "t", "faces": [{"name": "1", "vertices": [[0, 0, 0], [1.2345, 0, 0], [0, -1, 0.5]]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}], "ambient": 1, "viewer": [0, 1, 1],
    "material": {"ka": 0.15, "kd": 0.5, "ks": 0.8, "n": 2},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.4},
                        {"name": "R", "from": "B", "to": "C", "ratio": 0.7}]}})");
  const std::string given = describe_given(parse_problem(doc, "test.json"))[0];
  // Markdown and JSON read as a plain list of points.
  CHECK(rich_to_plain(given) ==
        "Polygon 1 has the vertices $C_{1} = (0, 0, 0)$, $C_{2} = (1.2345, 0, 0)$, $C_{3} = (0, -1, 0.5)$, "
        "counter-clockwise seen from the front.");
  // LaTeX: a ragged break before each corner, and none inside one.
  const std::string brk = "\\hspace{0pt plus 1fil}\\penalty0\\hspace{0pt plus -1fil}";
  std::string latex;
  append_rich(latex, given, append_latex_escaped, append_dollar_math);
  CHECK(latex == "Polygon 1 has the vertices" + brk + " $C_{1} = (0, 0, 0)$," + brk + " $C_{2} = (1.2345, 0, 0)$," +
                     brk + " $C_{3} = (0, -1, 0.5)$, counter-clockwise seen from the front.");
}

TEST_CASE("The composed statement follows the notes' weights when the problem asks for them", "[document]") {
  Problem p = square_problem("t");
  p.weights = Weights::Notes;
  p.techniques = {Technique::Gouraud};
  const std::string s = rich_to_plain(compose_statement(p));
  CHECK(s.find("$X_{Q} = u X_{A} + (1 - u) X_{B}$") != std::string::npos);
  CHECK(s.find("Calculate the intensity at P by Gouraud shading") != std::string::npos);
}

TEST_CASE("A polygon problem without a specular term asks for the ambient and diffuse parts only", "[document]") {
  Problem p = square_problem("t");
  p.components = true;
  p.specular = Specular::None;
  const std::string s = rich_to_plain(compose_statement(p));
  CHECK(s.find(" There is no specular term: the light is ambient and diffuse only. Give the ambient and diffuse parts "
               "of each intensity as well as their sum. Calculate the intensity at P by flat, Gouraud and Phong "
               "shading, to 2 decimal places.") != std::string::npos);
  CHECK(s.find("specular parts") == std::string::npos);
  p.specular = Specular::Blinn;
  CHECK(rich_to_plain(compose_statement(p))
            .find(" Give the ambient, diffuse and specular parts of each intensity as "
                  "well as their sum.") != std::string::npos);
}

TEST_CASE("The statement part is the question alone, the solution part the answer alone", "[document]") {
  const Problem p = square_problem("Square");
  const Derivation d = solve(p);
  const std::vector<DocumentProblem> one{{&p, &d, ""}};
  const std::string sheet = render_markdown(one, {Part::Statement, {}, {}, {}}).text;
  CHECK(sheet.find("Calculate the intensity at P") != std::string::npos);
  CHECK(sheet.find("## Given") == std::string::npos);
  CHECK(sheet.find("Results") == std::string::npos);
  const std::string key = render_markdown(one, {Part::Solution, {}, {}, {}}).text;
  CHECK(key.find("Calculate the intensity at P") == std::string::npos);
  CHECK(key.find("## Given") != std::string::npos);
  CHECK(key.find("## Results") != std::string::npos);
}

TEST_CASE("Several problems make one numbered set with a title block", "[document]") {
  const Problem p1 = square_problem("First"), p2 = square_problem("Second & last");
  const Derivation d1 = solve(p1), d2 = solve(p2);
  const std::vector<DocumentProblem> set{{&p1, &d1, ""}, {&p2, &d2, ""}};
  const DocumentOptions o{Part::Both, std::nullopt, std::string("CS 101"), std::string("Week 3")};
  const std::string md = render_markdown(set, o).text;
  CHECK(md.rfind("# Problems and solutions\n\nCS 101\n\nWeek 3\n\n## Problem 1: First\n", 0) == 0);
  CHECK(md.find("## Problem 2: Second \\& last\n") != std::string::npos);
  CHECK(md.find("### Given") != std::string::npos);
  const std::string tex = render_latex(set, o, false).text;
  CHECK(tex.find("\\section*{Problem 1: First}") != std::string::npos);
  CHECK(tex.find("\\section*{Problem 2: Second \\& last}") != std::string::npos);
  CHECK(tex.find("\\subsection*{Given}") != std::string::npos);
  CHECK(tex.find("CS 101\\par") != std::string::npos);
}

TEST_CASE("A LaTeX fragment lists the packages it needs and is no document", "[document]") {
  const Problem p = square_problem("Square");
  const Derivation d = solve(p);
  const std::string tex = render_latex({{&p, &d, ""}}, {}, true).text;
  CHECK(tex.rfind("% shadestep", 0) == 0);
  for (const auto& package : kLatexPackages) CHECK(tex.find("%   " + package + "\n") != std::string::npos);
  CHECK(tex.find("\\documentclass") == std::string::npos);
  CHECK(tex.find("\\begin{document}") == std::string::npos);
}

TEST_CASE("A template written for one problem finds its keys at the top", "[document]") {
  const Problem p = square_problem("Square");
  const Derivation d = solve(p);
  testing::TempDir dir;
  // The problem's keys, the frame's (set), and problems[] with the same problem in it.
  const std::string tmpl =
      dir.write("one.mustache",
                "{{title}}:{{#sections}} {{technique}}{{/sections}}|{{^set}}one{{/set}}|"
                "{{#problems}}{{number}} {{title}}{{/problems}}|{{heading}}|{{#results}}{{value}} {{/results}}");
  const std::string md = render_markdown({{&p, &d, ""}}, {}, tmpl).text;
  std::string values;
  for (Technique t : p.techniques) values += d.display(d.quantity(*d.result(t)).value) + " ";
  CHECK(md == "Square: flat gouraud phong|one|1 Square||" + values);
  // In a set, the top has the set's keys only.
  const std::string set = render_markdown({{&p, &d, ""}, {&p, &d, ""}}, {}, tmpl).text;
  CHECK(set == "Problems and solutions:||1 Square2 Square||");
}

TEST_CASE("Given intensities: the statement gives them, and nothing of a light or a material", "[document]") {
  const Problem p = testing::load("rasterized-triangle-intensities.json");
  CHECK(rich_to_plain(compose_statement(p)) ==
        "At vertex A the intensity is given: $I_{A} = 5$. At vertex B the intensity is given: $I_{B} = 9$. At vertex C "
        "the intensity is given: $I_{C} = 14$. On the screen (x to the right, y upwards) the triangle has its vertices "
        "A at $(1, 1)$, B at $(5, 1)$ and C at $(2, 9)$, and P is at $(3, 5)$. Calculate the intensity at P by Gouraud "
        "shading, to 2 decimal places.");
  // The Gouraud section says that nothing is lit.
  CHECK(shading_intro(p, Technique::Gouraud).find("so Gouraud shading applies the illumination model nowhere") !=
        std::string::npos);
}

TEST_CASE("A face that names its vertices is described by their names", "[document]") {
  auto doc = nlohmann::json::parse(R"({
    "title": "t", "faces": [{"name": "1", "vertices": ["A", "B", "C"]}],
    "vertices": [{"name": "A", "faces": ["1"], "position": [0, 0, 2]}, {"name": "B", "faces": ["1"], "position": [1, 0, 2]},
                 {"name": "C", "faces": ["1"], "position": [0, 1, 2]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}], "ambient": 1, "viewer": [0, 1, 1],
    "material": {"ka": 0.15, "kd": 0.5, "ks": 0.8, "n": 2},
    "point": {"name": "P", "face": "1", "centroid": true}})");
  const std::vector<std::string> given = describe_given(parse_problem(doc, "test.json"));
  CHECK(rich_to_plain(given[0]) == "Polygon 1 has the vertices A, B and C, counter-clockwise seen from the front.");
  CHECK(rich_to_plain(given[1]) == "Vertex A, at $\\mathbf{p}_{A} = (0, 0, 2)$, belongs to polygon 1 only.");
}
