// Point lights, the eye's position and attenuation by distance (issue 8), on the simple
// problem's triangle placed in space: A = (0, 0, 0), B = (4, 0, 0), C = (0, 4, 0), all
// with the normal k̂, so that N̂·L̂ at a point is the height of the light over its distance.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "test_support.h"

using namespace shadestep;
using namespace shadestep::testing;
using nlohmann::json;

namespace {

json placed() {
  json j = simple_problem();
  j["vertices"][0]["position"] = {0, 0, 0};
  j["vertices"][1]["position"] = {4, 0, 0};
  j["vertices"][2]["position"] = {0, 4, 0};
  j["lights"][0] = {{"position", {0, 0, 3}}, {"intensity", 10}};
  return j;
}

}  // namespace

TEST_CASE("a point light: L, d and L-hat at each vertex, then the model as before", "[point-light]") {
  const Derivation d = solve(parse(placed()));
  // At B: L = (0, 0, 3) − (4, 0, 0) = (−4, 0, 3), d = 5, L̂ = (−0.8, 0, 0.6), N̂·L̂ = 0.6.
  const Vec3 L = vector_of(d, "gouraud.L_B");
  CHECK(L.x == -4);
  CHECK(L.z == 3);
  CHECK(value_of(d, "gouraud.d_B") == Approx(5).margin(1e-12));
  CHECK(vector_of(d, "gouraud.Lhat_B").x == Approx(-0.8).margin(1e-12));
  CHECK(value_of(d, "gouraud.NdotL_B") == Approx(0.6).margin(1e-12));
  // R̂ = 2(0.6)k̂ − L̂ = (0.8, 0, 0.6); the eye at infinity along k̂ gives R̂·V̂ = 0.6.
  CHECK(value_of(d, "gouraud.RdotV_B") == Approx(0.6).margin(1e-12));
  // I_B = 0.1 + 10 (0.5 · 0.6 + 0.4 · 0.6³) = 0.1 + 10 (0.3 + 0.0864) = 3.964
  CHECK(value_of(d, "gouraud.I_B") == Approx(3.964).margin(1e-12));
  // At A the light is straight overhead: every cosine is 1 and I_A = 9.1.
  CHECK(value_of(d, "gouraud.I_A") == Approx(9.1).margin(1e-12));
  // No direction is given for the light, so there is no given.Lhat.
  CHECK(d.find_step("given.Lhat") == nullptr);
  CHECK(forms(d, "gouraud.L_B").symbolic == "\\mathbf{p}_{\\mathrm{light}} - \\mathbf{p}_{B}");
  CHECK(forms(d, "gouraud.Lhat_B").symbolic == "\\frac{L_{B}}{d_{B}}");
}

TEST_CASE("flat shading takes a point light at the centroid, and says so", "[point-light]") {
  const Derivation d = solve(parse(placed()));
  // The centroid of A, B and C is (4/3, 4/3, 0); L = (−4/3, −4/3, 3), d² = 32/9 + 9 = 113/9.
  const Vec3 c = vector_of(d, "flat.pos_P");
  CHECK(c.x == Approx(4.0 / 3).margin(1e-12));
  CHECK(c.y == Approx(4.0 / 3).margin(1e-12));
  CHECK(value_of(d, "flat.d_P") == Approx(std::sqrt(113.0 / 9)).margin(1e-12));
  CHECK(value_of(d, "flat.NdotL_P") == Approx(3 / std::sqrt(113.0 / 9)).margin(1e-12));
  CHECK(d.find_step("flat.pos_P")->title.find("at the centroid of A, B and C") != std::string::npos);
}

TEST_CASE("Phong finds Q, R and P from the ratios, whatever the weights convention", "[point-light]") {
  json j = placed();
  j["point"]["edges"][0]["ratio"] = 0.25;  // Q = A + 0.25 (B − A) = (1, 0, 0)
  j["point"]["edges"][1]["ratio"] = 0.5;   // R = (0, 2, 0)
  j["point"]["span_ratio"] = 0.5;          // P = (0.5, 1, 0)
  for (const char* weights : {"linear", "notes"}) {
    j["conventions"]["weights"] = weights;
    const Derivation d = solve(parse(j));
    const Vec3 P = vector_of(d, "phong.pos_P");
    CHECK(P.x == Approx(0.5).margin(1e-12));
    CHECK(P.y == Approx(1).margin(1e-12));
    CHECK(vector_of(d, "phong.pos_Q").x == Approx(1).margin(1e-12));
    // L = (−0.5, −1, 3), d² = 10.25
    CHECK(value_of(d, "phong.d_P") == Approx(std::sqrt(10.25)).margin(1e-12));
  }
}

TEST_CASE("an eye position gives V and V-hat at each point", "[point-light]") {
  json j = placed();
  j["lights"][0] = {{"direction", {0, 0, 1}}, {"intensity", 10}};
  j.erase("viewer");
  j["eye"] = {4, 0, 3};  // above B: at B, V̂ = k̂ and R̂·V̂ = 1; at A, V̂ = (0.8, 0, 0.6)
  const Derivation d = solve(parse(j));
  CHECK(value_of(d, "gouraud.RdotV_B") == Approx(1).margin(1e-12));
  CHECK(value_of(d, "gouraud.RdotV_A") == Approx(0.6).margin(1e-12));
  CHECK(d.find_step("given.Vhat") == nullptr);
  CHECK(forms(d, "gouraud.RdotV_A").symbolic == "\\hat{R}_{A} \\cdot \\hat{V}_{A}");
}

// Issue 28: the first corner's position is quantity 0, which once also meant "no position",
// so a face named by its corners with a point light or an eye position stopped with
// "internal error: no position for the point A".
TEST_CASE("a face named by its vertices, with a point light and an eye position", "[point-light][regression]") {
  json j = placed();
  j["faces"][0] = {{"name", "1"}, {"vertices", {"A", "B", "C"}}};  // Newell: (0,0,16), so N̂ = k̂ as before
  j.erase("viewer");
  j["eye"] = {4, 0, 3};
  const Derivation d = solve(parse(j));
  // At A: L̂ = k̂ (the light overhead), N̂·L̂ = 1, R̂ = k̂; V = (4, 0, 3), V̂ = (0.8, 0, 0.6),
  // R̂·V̂ = 0.6: I_A = 0.1 + 10 (0.5 + 0.4 · 0.6³) = 0.1 + 10 (0.5864) = 5.964.
  CHECK(value_of(d, "gouraud.I_A") == Approx(5.964).margin(1e-12));
  // At B: L = (−4, 0, 3), L̂ = (−0.8, 0, 0.6), N̂·L̂ = 0.6, R̂ = (0.8, 0, 0.6); V = (0, 0, 3),
  // V̂ = k̂, R̂·V̂ = 0.6: I_B = 0.1 + 10 (0.3 + 0.0864) = 3.964.
  CHECK(value_of(d, "gouraud.I_B") == Approx(3.964).margin(1e-12));
  // Flat shading lights the centroid (4/3, 4/3, 0), Phong P itself: both are worked.
  CHECK(d.result(Technique::Flat));
  CHECK(d.result(Technique::Phong));
  // Each light alone too: a light at infinity with the eye's position, and a point light
  // with the eye at infinity.
  json at_infinity = j;
  at_infinity["lights"][0] = {{"direction", {0, 0, 1}}, {"intensity", 10}};
  CHECK(value_of(solve(parse(at_infinity)), "gouraud.I_A") == Approx(5.964).margin(1e-12));
  json eye_at_infinity = j;
  eye_at_infinity.erase("eye");
  eye_at_infinity["viewer"] = {0, 0, 1};
  CHECK(value_of(solve(parse(eye_at_infinity)), "gouraud.I_A") == Approx(9.1).margin(1e-12));
}

TEST_CASE("attenuation 1/(a0 + a1 d + a2 d²) is a step of its own, capped at 1 when asked", "[point-light]") {
  json j = placed();
  j["attenuation"] = {{"a0", 0.5}, {"a1", 0.1}, {"a2", 0.02}};
  Derivation d = solve(parse(j));
  // At B, d = 5: f = 1/(0.5 + 0.5 + 0.5) = 2/3; I_B = 0.1 + (2/3) 10 (0.3864) = 2.676
  CHECK(value_of(d, "gouraud.f_B") == Approx(2.0 / 3).margin(1e-12));
  CHECK(value_of(d, "gouraud.I_B") == Approx(0.1 + 2.0 / 3 * 3.864).margin(1e-12));
  // At A, d = 3: f = 1/(0.5 + 0.3 + 0.18) = 1/0.98, more than 1.
  CHECK(value_of(d, "gouraud.f_A") == Approx(1 / 0.98).margin(1e-12));
  CHECK(forms(d, "gouraud.I_A").symbolic ==
        "I_a k_a + f_{A} I_l \\left[k_d (\\hat{N}_{A} \\cdot \\hat{L}_{A}) + k_s (\\hat{R}_{A} \\cdot "
        "\\hat{V})^{n}\\right]");
  j["attenuation"]["clamp"] = true;
  d = solve(parse(j));
  CHECK(value_of(d, "gouraud.f_A") == 1);
  CHECK(value_of(d, "gouraud.f_B") == Approx(2.0 / 3).margin(1e-12));
  CHECK(forms(d, "gouraud.f_A").symbolic == "\\min\\left(1, \\frac{1}{a_0 + a_1 d_{A} + a_2 d_{A}^{2}}\\right)");
  REQUIRE(d.find_step("gouraud.f_A")->remarks.size() == 1);
  CHECK(d.find_step("gouraud.f_A")->remarks[0] ==
        "The formula gives more than 1 (1.02), so the factor is capped at 1.");
  CHECK(d.find_step("gouraud.f_B")->remarks.empty());
}

TEST_CASE("unnormalized-light at a point light uses L itself for L-hat", "[point-light][mistakes]") {
  SolveOptions o;
  o.mistake = Mistake::UnnormalizedLight;
  const Derivation d = solve(parse(placed()), o);
  // At B: L̂ taken as (−4, 0, 3), so N̂·L̂ = 3; d is still 5.
  CHECK(value_of(d, "gouraud.NdotL_B") == Approx(3).margin(1e-12));
  CHECK(value_of(d, "gouraud.d_B") == Approx(5).margin(1e-12));
}

TEST_CASE("point lights, eye positions and attenuation: bad inputs", "[point-light][errors]") {
  json both = placed();
  both["lights"][0]["direction"] = {0, 0, 1};
  CHECK(parse_error(both) ==
        "t.json: /lights/0: a light needs exactly one of \"direction\" (a light at infinity) "
        "or \"position\" (a point light)");
  json neither = placed();
  neither["lights"][0].erase("position");
  CHECK(parse_error(neither) == parse_error(both));

  json two_eyes = placed();
  two_eyes["eye"] = {0, 0, 5};
  CHECK(parse_error(two_eyes) ==
        "t.json: /eye: give the eye's direction (\"viewer\") or its position (\"eye\"), not both");

  json unplaced = placed();
  unplaced["vertices"][2].erase("position");
  CHECK(parse_error(unplaced) ==
        "t.json: /vertices/2: vertex \"C\" has no \"position\"; it is needed because the problem has a point light");
  json eye_only = simple_problem();
  eye_only.erase("viewer");
  eye_only["eye"] = {0, 0, 5};
  CHECK(parse_error(eye_only) ==
        "t.json: /vertices/0: vertex \"A\" has no \"position\"; it is needed because the problem has an eye position");

  json at_vertex = placed();
  at_vertex["lights"][0]["position"] = {4, 0, 0};
  CHECK(parse_error(at_vertex) ==
        "t.json: /lights/0/position: the light is at B itself, so it has no direction from there");
  json eye_at = placed();
  eye_at.erase("viewer");
  eye_at["eye"] = {0, 4, 0};
  CHECK(parse_error(eye_at) == "t.json: /eye: the eye is at C itself, so it has no direction from there");

  json sun = simple_problem();
  sun["attenuation"] = {{"a0", 1}, {"a1", 0}, {"a2", 1}};
  CHECK(parse_error(sun) ==
        "t.json: /lights/0: attenuation by a0, a1 and a2 needs the distance to the light, but "
        "this light is at infinity; give it a \"position\"");
  json mixed = placed();
  mixed["attenuation"] = {{"a0", 1}, {"a1", 0}, {"a2", 1}, {"K", 1}};
  CHECK(parse_error(mixed) ==
        "t.json: /attenuation: use either the notes' {\"d\", \"K\"} or {\"a0\", \"a1\", \"a2\"}, not both");
  json missing = placed();
  missing["attenuation"] = {{"a0", 1}, {"a2", 1}};
  CHECK(parse_error(missing) == "t.json: /attenuation: missing required key \"a1\"");
  json zero = placed();
  zero["attenuation"] = {{"a0", 0}, {"a1", 0}, {"a2", 0}};
  CHECK(parse_error(zero) ==
        "t.json: /attenuation: a0, a1 and a2 are all 0, so the factor 1/(a0 + a1 d + a2 d²) is undefined");
  json clamp = placed();
  clamp["attenuation"] = {{"a0", 1}, {"a1", 0}, {"a2", 1}, {"clamp", "yes"}};
  CHECK(parse_error(clamp) == "t.json: /attenuation/clamp: expected true or false, got \"yes\"");
  json negative = placed();
  negative["attenuation"] = {{"a0", 1}, {"a1", -1}, {"a2", 1}};
  CHECK(parse_error(negative) == "t.json: /attenuation/a1: expected a number ≥ 0, got -1");
}

TEST_CASE("a single point under a point light needs its position, and a point on a polygon may not have one",
          "[point-light][errors]") {
  // The probe of problems/sphere-probe-blinn-falloff.json: light 5 above P, f = 1/5² = 0.04.
  json j = json::parse(R"({"title": "t", "point": {"name": "P", "normal": [0, 0, 2], "position": [1, 1, 0]},
    "lights": [{"position": [1, 1, 5], "intensity": 100}], "ambient": 1, "eye": [1, 1, 9],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.5, "n": 32}, "attenuation": {"a0": 0, "a1": 0, "a2": 1}})");
  const Derivation d = solve(parse(j));
  CHECK(value_of(d, "lighting.f_P") == Approx(0.04).margin(1e-15));
  CHECK(value_of(d, "lighting.I_P") == Approx(0.1 + 0.04 * 100 * (0.5 + 0.5)).margin(1e-12));  // 4.1
  j["point"].erase("position");
  CHECK(parse_error(j) ==
        "t.json: /point: point \"P\" has no \"position\"; it is needed because the problem has a point light");
  json polygon = placed();
  polygon["point"]["position"] = {1, 1, 0};
  CHECK(parse_error(polygon) ==
        "t.json: /point/position: a point on a polygon is placed by its ratios; give the vertices their positions "
        "instead");
}

TEST_CASE("positions written as expressions print rounded in the formulas and are carried exact", "[point-light]") {
  json j = placed();
  j["lights"][0]["position"] = {"1/3", 0, "sqrt(9)"};
  j["vertices"][1]["position"] = {"2*2", 0, 0};
  const Derivation d = solve(parse(j));
  // L_B = (1/3 − 4, 0, 3): 1/3 printed to 2 places; √9 and 2·2 are whole, so 3 and 4.
  CHECK(forms(d, "gouraud.L_B").substituted == "(0.33\\hat{i} + 3\\hat{k}) - (4\\hat{i})");
  CHECK(vector_of(d, "gouraud.L_B").x == Approx(1.0 / 3 - 4).margin(1e-15));
}
