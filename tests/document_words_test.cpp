// What the documents say, and in what notation (issue 22, "The documents"): no attenuation
// clutter, words that say what happens, corners that are not written like P, and a Newell
// normal only where a technique reads it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "document/given.h"
#include "test_support.h"
#include "text/rich_text.h"

using namespace shadestep;
using namespace shadestep::testing;
using nlohmann::json;

namespace {

// Every remark of the steps of technique t, in order.
std::vector<std::string> remarks(const Derivation& d, Technique t) {
  std::vector<std::string> out;
  for (const auto& s : d.steps()) {
    if (d.quantity(s).id.technique != t) continue;
    for (const auto& r : s.remarks) out.push_back(rich_to_plain(r));
  }
  return out;
}

size_t count_containing(const std::vector<std::string>& lines, const std::string& what) {
  return static_cast<size_t>(std::count_if(lines.begin(), lines.end(),
                                           [&](const std::string& l) { return l.find(what) != std::string::npos; }));
}

std::string markdown_of(const json& problem) {
  TempDir dir;
  const CliResult r = run({"solve", dir.write("p.json", problem.dump())});
  REQUIRE(r.status == 0);
  return r.out;
}

// A single point lit by a point light 5 above it, seen from above.
json point_light_problem() {
  return json::parse(R"({
    "title": "A point light above a point",
    "point": {"name": "P", "normal": [0, 0, 1], "position": [0, 0, 0]},
    "lights": [{"position": [0, 0, 5], "intensity": 10}],
    "ambient": 1,
    "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 3}
  })");
}

}  // namespace

TEST_CASE("With no attenuation given, nothing divides the light and Given says nothing of d and K", "[documents]") {
  const Problem p = parse(simple_problem());
  const Derivation d = solve(p);
  CHECK(value_of(d, "flat.I_P") == Approx(9.1).margin(1e-12));  // 0.1 + 10 (0.5 + 0.4), as before
  CHECK(forms(d, "flat.I_P").symbolic ==
        "I_a k_a + I_l \\left[k_d (\\hat{N}_{1} \\cdot \\hat{L}) + k_s (\\hat{R}_{P} \\cdot \\hat{V})^{n}\\right]");
  CHECK(forms(d, "flat.I_P").substituted ==
        "1 \\times 0.1 + 10 \\times \\left[0.5 \\times 1.00 + 0.4 \\times 1.00^{3}\\right]");
  CHECK(!d.find("given.d"));
  CHECK(!d.find("given.K"));
  for (const auto& sentence : describe_given(p)) CHECK(sentence.find("attenuation") == std::string::npos);
  const std::string md = markdown_of(simple_problem());
  CHECK(md.find("d + K") == std::string::npos);
  CHECK(md.find("0 + 1") == std::string::npos);
  CHECK(md.find("K = 1") == std::string::npos);
}

TEST_CASE("Attenuation the problem gives is still written as the notes write it", "[documents]") {
  json j = simple_problem();
  j["attenuation"] = {{"d", 0}, {"K", 1}};
  const Derivation d = solve(parse(j));
  CHECK(forms(d, "flat.I_P").symbolic.find("\\frac{I_l}{d + K}") != std::string::npos);
  CHECK(markdown_of(j).find("the attenuation is $d = 0$, $K = 1$.") != std::string::npos);
}

TEST_CASE("With a point light and the notes' d and K, the distance to the light is r, not d", "[documents]") {
  json j = point_light_problem();
  j["attenuation"] = {{"d", 1}, {"K", 1}};
  const Derivation d = solve(parse(j));
  CHECK(symbol_of(d, "lighting.d_P") == "r_{P}");
  CHECK(value_of(d, "lighting.d_P") == Approx(5).margin(1e-12));
  CHECK(forms(d, "lighting.Lhat_P").symbolic == "\\frac{L_{P}}{r_{P}}");
  CHECK(forms(d, "lighting.I_P").symbolic.find("\\frac{I_l}{d + K}") != std::string::npos);
  // 0.1 + 10/2 (0.5 + 0.4): the light straight above, the eye straight above.
  CHECK(value_of(d, "lighting.I_P") == Approx(0.1 + 5 * 0.9).margin(1e-12));
  // Without the notes' constants the distance keeps Hearn and Baker's d.
  CHECK(symbol_of(solve(parse(point_light_problem())), "lighting.d_P") == "d_{P}");
}

TEST_CASE("A light along the surface grazes it, and is not said to be behind", "[documents]") {
  json j = simple_problem();
  j["lights"][0]["direction"] = {1, 0, 0};  // N̂·L̂ = 0 exactly
  const Derivation d = solve(parse(j));
  CHECK(value_of(d, "flat.NdotL_P") == 0);
  const std::vector<std::string> said = remarks(d, Technique::Flat);
  CHECK(count_containing(said,
                         "$\\hat{N}_{1} \\cdot \\hat{L} = 0$: the light grazes the surface on polygon 1, so it adds "
                         "neither diffuse nor specular light.") == 1);
  CHECK(count_containing(said, "behind") == 0);
}

TEST_CASE("An eye behind the surface is said", "[documents]") {
  json j = simple_problem();
  j["viewer"] = {0, 1, -1};  // N̂·V̂ = −1/√2
  const Derivation d = solve(parse(j));
  const std::vector<std::string> said = remarks(d, Technique::Flat);
  CHECK(count_containing(
            said, "$\\hat{N}_{1} \\cdot \\hat{V} = -0.71 < 0$: the eye is behind the surface on polygon 1") == 1);
  // At each vertex too, once each.
  CHECK(count_containing(remarks(d, Technique::Gouraud), "the eye is behind the surface at vertex") == 3);
  // An eye in front: nothing said.
  CHECK(count_containing(remarks(solve(parse(simple_problem())), Technique::Flat), "eye is behind") == 0);
}

TEST_CASE("A light behind the surface is said once per light and point, with the parts as steps too", "[documents]") {
  json j = simple_problem();
  j["lights"][0]["direction"] = {0, 1, -1};
  j["components"] = true;
  const Derivation d = solve(parse(j));
  CHECK(count_containing(remarks(d, Technique::Flat), "the light is behind the surface on polygon 1") == 1);
  CHECK(count_containing(remarks(d, Technique::Gouraud), "the light is behind the surface at vertex A") == 1);
}

TEST_CASE("A face's corners are C_1, C_2, … or the vertices at them, never P", "[documents]") {
  // One face by its corners: C_1, C_2, C_3 (and vertex names would clash with nothing).
  const Problem cgse = load("cgse-gouraud-centre.json");
  const std::vector<std::string> given = describe_given(cgse);
  CHECK(rich_to_plain(given[0]) ==
        "Polygon AOB has the vertices $C_{1} = (0, 2, -1)$, $C_{2} = (0, 0, 0)$, "
        "$C_{3} = (1, 0, 1)$, counter-clockwise seen from the front.");
  // Several faces by their corners: each corner says whose it is.
  const Derivation cube = solve(load("cube-corner.json"));
  CHECK(forms(cube, "given.N_top").symbolic ==
        "C_{\\mathrm{top},1} \\times C_{\\mathrm{top},2} + C_{\\mathrm{top},2} \\times C_{\\mathrm{top},3} + "
        "C_{\\mathrm{top},3} \\times C_{\\mathrm{top},4} + C_{\\mathrm{top},4} \\times C_{\\mathrm{top},1}");
  // Corners where vertices of the problem are: named by them.
  json j = json::parse(R"({
    "title": "A triangle under a lamp",
    "faces": [{"name": "T", "vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0]]}],
    "vertices": [{"name": "A", "faces": ["T"], "position": [0, 0, 0]},
                 {"name": "B", "faces": ["T"], "position": [4, 0, 0]},
                 {"name": "C", "faces": ["T"], "position": [0, 4, 0]}],
    "lights": [{"position": [1, 1, 5], "intensity": 10}],
    "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 3},
    "point": {"name": "P", "face": "T",
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
              "span_ratio": 0.5}
  })");
  const Derivation lamp = solve(parse(j));
  CHECK(forms(lamp, "given.N_T").symbolic == "A \\times B + B \\times C + C \\times A");
  // (4, 0, 0) × (0, 4, 0) = 16 k̂; the other two products are 0.
  CHECK(vector_of(lamp, "given.N_T").z == Approx(16).margin(1e-12));
  CHECK(rich_to_plain(describe_given(parse(j))[0]).find("$A = (0, 0, 0)$, $B = (4, 0, 0)$, $C = (0, 4, 0)$") !=
        std::string::npos);
}

TEST_CASE("A Newell normal is derived only where a technique reads it", "[documents]") {
  // Gouraud and Phong at vertices with normals of their own: the face's normal is never read.
  const Derivation cgse = solve(load("cgse-gouraud-centre.json"));
  CHECK(!cgse.find_step("given.N_AOB"));
  CHECK(!cgse.find("given.P_AOB_1"));
  // Flat shading reads it.
  Problem flat = load("cgse-gouraud-centre.json");
  flat.techniques = {Technique::Flat};
  CHECK(solve(flat).find_step("given.N_AOB"));
  // So does a vertex that sums the normals of the polygons meeting there.
  const Derivation cube = solve(load("cube-corner.json"));
  CHECK(cube.find_step("given.N_front"));
}

TEST_CASE("A zero colour prints as (0, 0, 0) wherever it is written", "[documents][colour]") {
  json j = simple_problem();
  j["material"]["kd"] = {0.5, 0.25, 0};      // a problem in colour
  j["lights"][0]["direction"] = {0, 1, -1};  // behind the surface: no diffuse or specular light
  j["ambient"] = 0;                          // and no ambient light either
  j["components"] = true;
  const Derivation d = solve(parse(j));
  // A part a clamp takes out whole, and a part that works out to exactly 0.
  CHECK(equation_latex(d, *d.find_step("flat.diffuse_P")) == "I^{\\mathrm{diff}}_{P} = (0, 0, 0)");
  CHECK(equation_latex(d, *d.find_step("flat.ambient_P")) ==
        "I^{\\mathrm{amb}}_{P} = I_a k_a = 0 \\times 0.1 = (0, 0, 0)");
  CHECK(d.display(carried(d, "flat.I_P")) == "(0, 0, 0)");
  // A colour rounded to 0 in every channel is not exactly 0, and shows its places.
  CHECK(d.display(Value::colour({1e-6, 0, 0})) == "(0.00, 0.00, 0.00)");
}

TEST_CASE("Intensities given at the vertices: no word of lighting the vertices or of their normals", "[documents]") {
  // Both published exercises that give the vertices' intensities, and a colour placed by barycentric weights.
  const TempDir dir;
  const std::string given_colour = dir.write("given-colour.json", R"({
    "title": "Three colours", "techniques": ["gouraud"],
    "vertices": [{"name": "A", "intensity": [1, 0, 0]}, {"name": "B", "intensity": [0, 1, 0]},
                 {"name": "C", "intensity": [0, 0, 1]}],
    "point": {"name": "P", "barycentric": {"A": 0.2, "B": 0.3, "C": 0.5}}})");
  for (const std::string& problem : {source_path("problems/rasterized-triangle-intensities.json"),
                                     source_path("problems/direct3d-red-midpoint.json"), given_colour}) {
    INFO(problem);
    const CliResult r = run({"solve", problem});
    REQUIRE(r.status == 0);
    // Nothing is lit: no normal, no averaging, no illumination model applied at the vertices.
    for (const char* word : {"normal", "averag", "applied only at the vertices", "lit ", "light"}) {
      INFO(word);
      CHECK(r.out.find(word) == std::string::npos);
    }
    CHECK(r.out.find("Here the problem gives them, so Gouraud shading applies the illumination model nowhere.") !=
          std::string::npos);
    // The remark says what interpolation alone does.
    CHECK(r.out.find("*Remark.* Gouraud shading removes the jumps at the edges, but Mach bands remain where the rate "
                     "of change of the intensity jumps from one polygon to the next. Inside a polygon the interpolated "
                     "intensity lies between the least and the greatest given at its vertices: nothing between the "
                     "vertices is brighter than the brightest of them.") != std::string::npos);
  }
  // Flat shading asked beside them lights P's polygon: the Gouraud section says only that it lights nothing.
  json flat = json::parse(R"({
    "title": "Flat beside given intensities", "techniques": ["flat", "gouraud"],
    "faces": [{"name": "1", "plane": [0, 0, 1, -2]}],
    "vertices": [{"name": "A", "intensity": 5}, {"name": "B", "intensity": 9}, {"name": "C", "intensity": 14}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 3},
    "point": {"name": "P", "face": "1", "barycentric": {"A": 0.2, "B": 0.3, "C": 0.5}}})");
  const std::string both = markdown_of(flat);
  CHECK(both.find("The illumination model gives the intensity of polygon 1") != std::string::npos);  // flat lights it
  CHECK(both.find("the illumination model is applied nowhere") == std::string::npos);
  CHECK(both.find("so Gouraud shading applies the illumination model nowhere") != std::string::npos);
  // A lit problem keeps the notes' remark on the vertices' normals.
  CHECK(markdown_of(simple_problem()).find("Where averaging gives several vertices the same normal") !=
        std::string::npos);
}
