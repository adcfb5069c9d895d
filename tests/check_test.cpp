// Verdicts: correct, follow-through along a chain, mistakes on the student's own numbers,
// missing and unknown steps, the score, and the "checking" object of a problem.
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "check/checker.h"
#include "check/render_check.h"
#include "check/rework.h"
#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "render/render_json.h"
#include "text/numbers.h"
#include "text/rich_text.h"

using namespace shadestep;

namespace {

// Rogers' example (notes weights: I_Q = u I_A + (1 − u) I_B, u = 0.4, w = 0.7, t = 0.5),
// with a "checking" object when given.
Problem rogers(const nlohmann::json& checking = nullptr) {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/rogers-surface.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  if (!checking.is_null()) doc["checking"] = checking;
  return parse_problem(doc, "rogers.json");
}

Report mark(const Marker& m, const std::string& answers) {
  return m.mark(parse_submission(nlohmann::json::parse(answers), "answers.json", m.key(), "P"));
}

const Verdict& verdict(const Report& r, const std::string& id) {
  for (const auto& v : r.verdicts) {
    if (v.id == id) return v;
  }
  FAIL("no verdict for " << id);
  throw;
}

std::string rules_error(const nlohmann::json& checking) {
  try {
    Marker m(rogers(checking));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("Follow-through credits each step of a chain worked correctly from a wrong start", "[check]") {
  const Marker m(rogers());
  // Key: I_A = 4.2040, I_B = 4.5509, I_R = 4.5290; rounding every step to 2 places reaches
  // I_A = 4.34 at most, so the student's I_A = 5.00 is wrong. By hand
  // I_Q = 0.4 × 5.00 + 0.6 × 4.5509 = 4.7305 → 4.73, and I_P = 0.5 × 4.73 + 0.5 × 4.5290 = 4.6295 → 4.63.
  const Report r = mark(m, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73, "gouraud": 4.63}})");
  CHECK(verdict(r, "gouraud.I_A").status == Status::Incorrect);
  CHECK(rich_to_plain(verdict(r, "gouraud.I_A").message) == "Expected $I_{A} = 4.20$.");
  const Verdict& q = verdict(r, "gouraud.I_Q");
  CHECK(q.status == Status::FollowThrough);
  CHECK(q.used == std::vector<std::string>{"gouraud.I_A"});
  CHECK(rich_to_plain(q.message) ==
        "Not the key's 4.41, but it follows correctly from your $I_{A} = 5.00$, which gives $I_{Q} = 4.73$.");
  const Verdict& p = verdict(r, "gouraud.I_P");
  CHECK(p.status == Status::FollowThrough);
  CHECK(p.used == std::vector<std::string>{"gouraud.I_Q"});
  CHECK(r.score == 1);  // the required gouraud.I_P, by follow-through; flat and phong missing
  CHECK(r.max == 3);
  CHECK_FALSE(r.passed());
}

TEST_CASE("A value that follows from nothing the student wrote is incorrect", "[check]") {
  const Marker m(rogers());
  const Report r = mark(m, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.60}})");
  CHECK(verdict(r, "gouraud.I_Q").status == Status::Incorrect);
  CHECK(rich_to_plain(verdict(r, "gouraud.I_Q").message) ==
        "Expected $I_{Q} = 4.41$, and it does not follow from your earlier answers either.");
}

TEST_CASE("A mistake is recognised on top of the student's own earlier numbers", "[check]") {
  const Marker m(rogers());
  // Swapped weights from the student's I_A = 5.00: 0.6 × 5.00 + 0.4 × 4.5509 = 4.8204 → 4.82;
  // from the key's I_A it would be 0.6 × 4.2040 + 0.4 × 4.5509 = 4.3428.
  const Report r = mark(m, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.82}})");
  const Verdict& q = verdict(r, "gouraud.I_Q");
  CHECK(q.status == Status::Incorrect);
  REQUIRE(q.mistake);
  CHECK(mistake_code(*q.mistake) == "swapped-weights");
  CHECK(rich_to_plain(q.message) ==
        "You interchanged the weights of the two ends in the interpolation of $I_{Q}$: each end got the weight that "
        "belongs to the other. Worked that way, $I_{Q} = 4.82$; the right value is 4.41.");
}

TEST_CASE("The mistake message gives the numbers a student can check", "[check]") {
  const Marker m(rogers());
  // Flat with V unnormalised (|V| = √3 = 1.73): R·V = 0.5411 × 1.7321 = 0.9372, so
  // I = 0.15 + 10 (0.15 × 0.9119 + 0.8 × 0.9372²) = 8.5441.
  const Report r = mark(m, R"({"answers": {"flat": 8.54}})");
  const Verdict& v = verdict(r, "flat.I_P");
  REQUIRE(v.mistake);
  CHECK(mistake_code(*v.mistake) == "unnormalized-view");
  CHECK(rich_to_plain(v.message) ==
        "You used $V$ without dividing it by its length, $\\left|V\\right| = 1.73$. Worked that way, "
        "$I_{P} = 8.54$; the right value is 3.86.");
}

TEST_CASE("Missing, unknown and given-data ids are reported and never counted", "[check]") {
  const Marker m(rogers());
  const Report r = mark(m, R"({"student": "s1", "answers": {"flat": 3.86, "gouraud.IA": 4.2, "given.ka": 0.15}})");
  CHECK(verdict(r, "flat.I_P").status == Status::Correct);
  CHECK(verdict(r, "gouraud.I_P").status == Status::Missing);
  CHECK(verdict(r, "phong.I_P").status == Status::Missing);
  CHECK(verdict(r, "gouraud.IA").status == Status::UnknownStep);
  CHECK(verdict(r, "gouraud.IA").message ==
        "There is no step \"gouraud.IA\" in this derivation (did you mean \"gouraud.I_A\"?); it is not marked.");
  CHECK(verdict(r, "given.ka").message == "\"given.ka\" is data of the problem, not a step; it is not marked.");
  CHECK(r.score == 1);
  CHECK(r.max == 3);
  CHECK(r.name() == "s1");
}

TEST_CASE("Weights and follow-through credit make the score", "[check]") {
  const Marker m(rogers(
      {{"required", {"gouraud.I_Q", "gouraud"}}, {"weights", {{"gouraud", 3}}}, {"follow_through_credit", 0.5}}));
  const Report r = mark(m, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73, "gouraud": 4.63}})");
  CHECK(r.max == 4);
  CHECK(r.score == Approx(0.5 * 1 + 0.5 * 3).margin(1e-12));
  CHECK(r.passed());  // follow-through counts as right for the exit status
}

TEST_CASE("The checking object is validated like the rest of the problem", "[check]") {
  CHECK(rules_error({{"tolerence", "abs:1"}}) ==
        "rogers.json: /checking/tolerence: unknown key \"tolerence\" (did you mean \"tolerance\"?)");
  CHECK(rules_error({{"required", {"gouraud.I_X"}}}) ==
        "rogers.json: /checking/required/0: there is no step \"gouraud.I_X\" (did you mean \"gouraud.I_A\"?)");
  CHECK(rules_error({{"required", {"gouraud", "gouraud.I_P"}}}) ==
        "rogers.json: /checking/required/1: step \"gouraud.I_P\" is listed twice");
  CHECK(rules_error({{"weights", {{"flat.N_P", 2}}}}) ==
        "rogers.json: /checking/weights/flat.N_P: \"flat.N_P\" is not a required step (did you mean \"flat.I_P\"?)");
  CHECK(rules_error({{"follow_through_credit", 2}}) ==
        "rogers.json: /checking/follow_through_credit: expected a number from 0 to 1, got 2");
  CHECK(rules_error({{"tolerance", "rel:x"}}) ==
        "rogers.json: /checking/tolerance: rel: expected a number ≥ 0, got \"x\"");
  CHECK(Marker(rogers({{"tolerance", "abs:0.1"}}), "decimals:3").rules().tolerance.spec() == "decimals:3");
}

TEST_CASE("Marks too small to show are refused, so a score never reads 0 out of 0", "[check]") {
  const nlohmann::json required = {"gouraud"};
  // Scores are shown to 3 decimals: 0.0001 marks would show as 0.
  CHECK(rules_error({{"required", required}, {"weights", {{"gouraud", 0.0001}}}}) ==
        "rogers.json: /checking/weights/gouraud: expected 0 or at least 0.001 marks (scores are shown to 3 decimals), "
        "got 0.0001");
  CHECK(rules_error({{"required", required}, {"weights", {{"gouraud", 1e-300}}}}) ==
        "rogers.json: /checking/weights/gouraud: expected 0 or a number of magnitude ≥ 1e-9, got 1e-300");
  CHECK(rules_error({{"required", required}, {"weights", {{"gouraud", 0.001}}}}) == "no error");
  CHECK(rules_error({{"required", {"flat", "gouraud"}}, {"weights", {{"gouraud", 0}}}}) == "no error");
}

TEST_CASE("An id from the file is quoted in a message with its escapes, on one line", "[check]") {
  CHECK(rules_error({{"required", {"x\ny"}}}) == "rogers.json: /checking/required/0: there is no step \"x\\ny\"");
  CHECK(rules_error({{"required", {"gouraud"}}, {"weights", {{"\x1b[31m", 1}}}}) ==
        "rogers.json: /checking/weights/\\x1B[31m: \"\\x1B[31m\" is not a required step");
  const Marker m(rogers());
  const Report r = mark(m, R"({"answers": {"flat\nphong": 1, "flat.I_P\u001b": 2}})");
  CHECK(verdict(r, "flat\nphong").message == "There is no step \"flat\\nphong\" in this derivation; it is not marked.");
  CHECK(verdict(r, "flat.I_P\x1b").message ==
        "There is no step \"flat.I_P\\x1B\" in this derivation (did you mean \"flat.I_P\"?); it is not marked.");
}

TEST_CASE("rounding:2 accepts the final answers of a student who rounds every step", "[check]") {
  const Marker m(rogers());
  // Rounding every step to 2 places and carrying the rounded numbers on gives flat 3.94
  // (worked by hand in shading_test.cpp), Gouraud 4.52 and Phong 4.47 (the reference's
  // carry-displayed chain): further from the exact 3.86, 4.47 and 4.49 than one step's
  // rounding explains, but honest.
  const Report r = mark(m, R"({"answers": {"flat": 3.94, "gouraud": 4.52, "phong": 4.47}})");
  for (const auto& v : r.verdicts) CHECK(v.status == Status::Correct);
  CHECK(r.score == 3);
  // Yet a number that neither the exact nor the rounded chain comes near is not.
  const Report wrong = mark(m, R"({"answers": {"flat": 4.05}})");
  CHECK(verdict(wrong, "flat.I_P").status == Status::Incorrect);
}

namespace {

// One polygon facing +z with the sun at 60° to its normal, L = (sin 60°, 0, cos 60°), and the
// eye on the reflected ray, V = (−sin 60°, 0, cos 60°): R̂·V̂ = 1 exactly. The blue channel of
// Berkeley CS 184's cyan lacquer (Séquin, "Working with the lighting/shading equations"):
// I_a k_a = 0, k_d = 0.14, k_s = 0.656, n = 75, I_l = 1, so by hand
//   I = 0.14 × cos 60° + 0.656 × 1^75 = 0.07 + 0.656 = 0.726.
// The published answer, 0.663, is a slip (its own parts add to 0.726).
Problem sun_at_60(double n, int decimals) {
  const double s = std::sqrt(3.0) / 2;
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "Sun at 60 degrees", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 0.5], "intensity": 1}], "ambient": 0, "viewer": [0, 0, 0.5],
    "material": {"ka": 0.14, "kd": 0.14, "ks": 0.656, "n": 75},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}]},
    "techniques": ["flat"]})");
  j["lights"][0]["direction"][0] = s;
  j["viewer"][0] = -s;
  j["material"]["n"] = n;
  j["precision"] = {{"decimals", decimals}};
  return parse_problem(j, "sun.json");
}

Interval accepted_number(const Marker& m, const std::string& id) { return m.accepted(id)[0]; }

}  // namespace

TEST_CASE("A cosine of two unit vectors is accepted only within [-1, 1]", "[check][rounding]") {
  const Marker m(sun_at_60(75, 2));
  CHECK(m.key().carried(*m.key().find("flat.RdotV_P")).num() == Approx(1).margin(1e-12));
  const Interval rv = accepted_number(m, "flat.RdotV_P");
  CHECK(rv.hi <= 1 + 1e-6);  // not 1.026, which rounding L̂ and V̂ to 0.87 and squaring would give
  CHECK(rv.contains(1));
  CHECK_FALSE(rv.contains(0.995));  // 1 rounded to 2 places is 1.00, not anything within half a unit
  const Interval I = accepted_number(m, "flat.I_P");
  CHECK(I.contains(0.726));
  CHECK(I.contains(0.73));
  CHECK_FALSE(I.contains(0.663));  // the published slip
  CHECK(I.hi < 0.74);
}

TEST_CASE("No accepted range is wider than the problem allows", "[check][rounding]") {
  // n = 1000, the eye on the reflected ray: I = 0.07 + 0.656 = 0.726 still; the most the light
  // can give is I_a k_a + I_l (k_d + k_s) = 0.796, so 999 is never correct.
  const Marker high(sun_at_60(1000, 2));
  CHECK(accepted_number(high, "flat.I_P").hi <= 0.796 + 1e-6);
  CHECK_FALSE(accepted_number(high, "flat.I_P").contains(999));
  // n = 10^9 at 0 places: bounded all the same, by 0.796 as a student writes it, 1.
  const Marker huge(sun_at_60(1e9, 0));
  CHECK(std::isfinite(accepted_number(huge, "flat.I_P").hi));
  CHECK(accepted_number(huge, "flat.I_P").hi <= 1 + 1e-6);
}

TEST_CASE("A unit normal of a very small face normal is accepted within [-1, 1], not everywhere", "[check][rounding]") {
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "tiny", "faces": [{"name": "1", "normal": [0.001, 0.002, 0.003]}, {"name": "2", "normal": [0.001, 0, 0.002]}],
    "vertices": [{"name": "A", "faces": ["1", "2"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["2"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 2},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}]}})");
  // N_A = (0.002, 0.002, 0.005) rounds to (0, 0, 0.01) at 2 places; its unit vector is
  // (0.348, 0.348, 0.870), and rounded N_A gives (0, 0, 1): each component within [0, 1].
  const Marker m(parse_problem(j, "tiny.json"));
  const IntervalValue& r = m.accepted("gouraud.Nhat_A");
  for (int i = 0; i < 3; ++i) {
    CHECK(r[i].lo >= -1 - 1e-6);
    CHECK(r[i].hi <= 1 + 1e-6);
  }
  CHECK(within(Value::vector({0.35, 0.35, 0.87}), r));
}

TEST_CASE("A required step that rounding cannot pin is reported with the places that would", "[check][rounding]") {
  // L̂ = N̂ = k̂, so R̂ = k̂ and R̂·V̂ = V̂_z; k_d = 0.14, k_s = 0.656, n = 75, I_a k_a = 0.
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "pin", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}], "ambient": 0, "viewer": [0.6, 0, 0.8],
    "material": {"ka": 0.14, "kd": 0.14, "ks": 0.656, "n": 75},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}]},
    "techniques": ["flat"]})");
  // V̂ = (0.6, 0, 0.8) rounds to itself: I = 0.14 + 0.656 × 0.8^75 = 0.14000003, pinned.
  CHECK(Marker(parse_problem(j, "pin.json")).ill_conditioned().empty());
  // V = (0.089353, 0, 0.996): |V| = 0.99999998, V̂_z = 0.996000, and I = 0.14 + 0.656 × 0.996^75
  // = 0.14 + 0.656 × 0.74039 = 0.6257. At 2 places V̂_z is written 1.00, and 1^75 = 1 gives
  // I = 0.796: the range, 0.6257 to 0.796, is more than a tenth of 0.6257. At 3 places V̂_z
  // is written 0.996 and nothing moves.
  j["viewer"] = {0.089353, 0, 0.996};
  const Marker m(parse_problem(j, "pin.json"));
  REQUIRE(m.ill_conditioned().size() == 1);
  CHECK(m.ill_conditioned()[0].id == "flat.I_P");
  CHECK(m.ill_conditioned()[0].accepted[0].lo == Approx(0.6257).margin(1e-4));
  CHECK(m.ill_conditioned()[0].accepted[0].hi == Approx(0.80).margin(1e-6));  // 0.796 written to 2 places
  CHECK(m.ill_conditioned()[0].decimals == std::optional<int>(3));
}

TEST_CASE("A specular term kept for a light behind the surface is named", "[check][mistakes]") {
  // The light (0, 1, −1)/√2 is behind polygon 1 (N̂·L̂ = −0.7071): the key's I_P is
  // I_a k_a = 0.1. Keeping the specular term: R̂ = 2(−0.7071)k̂ − L̂ = (0, −0.7071, −0.7071),
  // R̂·V̂ with V̂ = (0, −0.6, 0.8) is 0.4243 − 0.5657 = … so take V̂ = (0, −1, 0): R̂·V̂ = 0.7071,
  // and I = 0.1 + 10 × 0.4 × 0.7071^3 = 0.1 + 1.4142 = 1.5142.
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "behind", "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 1, -1], "intensity": 10}], "ambient": 1, "viewer": [0, -1, 0],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 3},
    "point": {"name": "P", "face": "1", "span_ratio": 0.5,
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}]},
    "techniques": ["flat"]})");
  const Marker m(parse_problem(j, "behind.json"));
  CHECK(m.key().find_step("flat.R_P") == nullptr);  // no reflected ray for a light that adds nothing
  const Report r = mark(m, R"({"answers": {"flat": 1.51}})");
  const Verdict& v = verdict(r, "flat.I_P");
  CHECK(v.status == Status::Incorrect);
  REQUIRE(v.mistake);
  CHECK(*v.mistake == Mistake::SpecularBehind);
  CHECK(rich_to_plain(v.message) ==
        "You kept the specular term of a light behind the surface, where $\\hat{N}_{1} \\cdot \\hat{L} = -0.71$: such "
        "a light adds neither diffuse nor specular light. Worked that way, $I_{P} = 1.51$; the right value is 0.10.");
}

TEST_CASE("A colour step takes [r, g, b], and each channel is checked", "[check][colour]") {
  const Marker m(load_problem(SHADESTEP_SOURCE_DIR "/problems/cyan-lacquer-colour.json"));
  // By hand: (0.008 + 0.020 + 0.416, 0.04 + 0.1 + 0.8, 0 + 0.07 + 0.656) = (0.444, 0.940, 0.726).
  const Report right =
      mark(m, R"({"answers": {"flat": [0.444, 0.94, 0.726], "gouraud.diffuse_A": [0.02, 0.1, 0.07]}})");
  CHECK(verdict(right, "flat.I_P").status == Status::Correct);
  CHECK(verdict(right, "gouraud.diffuse_A").status == Status::Correct);
  // The published slip in the blue channel alone is enough to be wrong.
  const Report slip = mark(m, R"({"answers": {"flat": [0.444, 0.94, 0.663]}})");
  CHECK(verdict(slip, "flat.I_P").status == Status::Incorrect);
  CHECK_THROWS_WITH(mark(m, R"({"answers": {"flat": 0.444}})"),
                    "answers.json: /answers/flat: expected 3 numbers, got 0.444");
}

TEST_CASE("The report prints a range with the places that tell its ends apart, a single value at the problem's",
          "[check][report]") {
  const Marker m(rogers());
  // N_A = (−3.25, 5.629, 17.5) from given planes: x and z are single values, y runs from
  // 5.629 to its rounding 5.63, which takes 4 places to tell apart.
  const std::string report = check_markdown(m, mark(m, R"({"answers": {"gouraud.N_A": [-3.25, 5.63, 17.5]}})"));
  CHECK(report.find("$[-3.2500, -3.2500]\\hat{i} + [5.6290, 5.6300]\\hat{j} + [17.5000, 17.5000]\\hat{k}$") !=
        std::string::npos);
  const Marker colour(load_problem(SHADESTEP_SOURCE_DIR "/problems/cyan-lacquer-colour.json"));
  const std::string single = check_markdown(colour, mark(colour, R"({"answers": {"flat": [0.444, 0.94, 0.726]}})"));
  CHECK(single.find("$([0.444, 0.444], [0.940, 0.940], [0.726, 0.726])$") != std::string::npos);
}

TEST_CASE("unnormalized-light is named at a point light, with the distance it should have divided by", "[check]") {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/diamond-lamp-and-eye.json");
  const Marker m(parse_problem(nlohmann::json::parse(in), "diamond.json"));
  // At D the light is at (5, 5, 5) − (0, 1, 0) = (5, 4, 5), |L| = √66 = 8.1240, and
  // N̂_D = (0, 0.6, 0.8): with L itself, N̂·L = 0.6 × 4 + 0.8 × 5 = 6.40 (the key: 6.4/√66 = 0.79).
  const Report r = mark(m, R"({"answers": {"gouraud.NdotL_D": 6.40}})");
  const Verdict& v = verdict(r, "gouraud.NdotL_D");
  REQUIRE(v.mistake);
  CHECK(mistake_code(*v.mistake) == "unnormalized-light");
  CHECK(rich_to_plain(v.message) ==
        "You used $L_{D}$ without dividing it by its length, $\\left|L_{D}\\right| = 8.12$. Worked that way, "
        "$\\hat{N}_{D} \\cdot \\hat{L}_{D} = 6.40$; the right value is 0.79.");
}

// Found by fuzz_problem (tests/fuzz-regressions/problem/key-outside-natural-range*.json):
// at 0 places with carry: displayed, N̂ and L̂ round to vectors such as (1, 0, 1), their "cosine"
// is 2, and flat shading's I_P = 154 lay above the most the light can give (9.2). The range
// was cut to nothing, and the key's own value was marked as the mistake missing-ambient.
TEST_CASE("The key's own values are correct even where rounding takes them past what the light allows", "[check]") {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/pyramid-unit-sum.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["precision"] = {{"decimals", 0}, {"carry", "displayed"}};
  const Marker m(parse_problem(doc, "pyramid.json"));
  nlohmann::json answers;
  for (const Technique t : {Technique::Flat, Technique::Gouraud, Technique::Phong}) {
    answers[technique_name(t)] = std::round(m.key().carried(*m.key().result(t)).num());
  }
  CHECK(answers["flat"] == 154);
  const Report r = m.mark(parse_submission({{"answers", answers}}, "answers.json", m.key(), "P"));
  for (const char* id : {"flat.I_P", "gouraud.I_P", "phong.I_P"}) {
    CAPTURE(id);
    CHECK(verdict(r, id).status == Status::Correct);
  }
  CHECK(r.passed());
}

namespace {

bool same_bits(const Value& a, const Value& b) {
  if (a.kind != b.kind) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("The key's trees worked on a student's numbers give what solving with them gives, bit for bit",
          "[check][rework]") {
  const Problem p = rogers();
  const Derivation key = solve(p);
  for (const Carry carry : {Carry::Exact, Carry::Displayed}) {
    const std::map<std::string, Value> bound{{"gouraud.I_A", Value::number(4.0)},
                                             {"flat.NdotL_P", Value::number(0.5)},
                                             {"phong.N_Q", Value::vector({-0.1, 0.3, 0.9})}};
    SolveOptions o;
    o.bound = &bound;
    o.carry = carry;
    const Derivation solved = solve(p, o);
    std::vector<const Value*> at(key.quantities().size(), nullptr);
    for (const auto& [id, v] : bound) at[*key.find(id)] = &v;
    const auto n = rework(key, at, carry, 2);
    REQUIRE(n);
    REQUIRE(solved.quantities().size() == key.quantities().size());
    for (QuantityId q = 0; q < key.quantities().size(); ++q) {
      INFO(key.quantity(q).name);
      CHECK(same_bits(n->value[q], solved.quantity(q).value));
      CHECK(same_bits(n->carried[q], solved.quantity(q).carried));
      CHECK(static_cast<bool>(n->bound[q]) == solved.quantity(q).bound);
    }
  }
}

TEST_CASE("A student's number that turns a choice of the solver the other way is solved again, not reworked",
          "[check][rework]") {
  const Problem p = rogers();
  const Derivation key = solve(p);
  // N·L at A below 0: the light is behind A, so the solver derives no R_A (hand-checked in
  // the solver: R and R·V only where N·L > 0).
  const std::map<std::string, Value> bound{{"gouraud.NdotL_A", Value::number(-0.5)}};
  std::vector<const Value*> at(key.quantities().size(), nullptr);
  at[*key.find("gouraud.NdotL_A")] = &bound.begin()->second;
  CHECK_FALSE(rework(key, at, Carry::Exact, 2));
  SolveOptions o;
  o.bound = &bound;
  CHECK_FALSE(solve(p, o).find("gouraud.R_A"));
  // The checker then marks I_A against the derivation with the light behind A: I_a k_a.
  const Marker m(p);
  const Report r = mark(m, R"({"answers": {"gouraud.NdotL_A": -0.5, "gouraud.I_A": 0.15}})");
  REQUIRE(r.verdicts.size() >= 2);
  CHECK(r.verdicts[1].id == "gouraud.I_A");
  CHECK(r.verdicts[1].status == Status::FollowThrough);
}

TEST_CASE("A gradebook's marks are a report's, without the words", "[check]") {
  // Every kind of verdict: right, rounded by hand, follow-through from a wrong I_A, named
  // mistakes on the key's numbers (flat 8.54: unnormalized-view) and on the student's own
  // (I_Q 4.82: swapped-weights), a slip nothing explains, a light turned behind A (solved
  // again), missing, unknown and given-data ids, in black and white and in colour.
  const Marker rogers_marker(
      rogers({{"required", {"gouraud.I_Q", "gouraud", "flat", "phong"}}, {"follow_through_credit", 0.5}}));
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/cyan-lacquer-colour.json");
  const Marker colour_marker(parse_problem(nlohmann::json::parse(in), "colour.json"));
  const std::vector<std::pair<const Marker*, std::string>> cases{
      {&rogers_marker, R"({"answers": {"flat": 3.86, "gouraud.I_A": 4.2, "gouraud": 4.54}})"},
      {&rogers_marker, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73, "gouraud": 4.63}})"},
      {&rogers_marker, R"({"answers": {"flat": 8.54, "gouraud.I_A": 5.00, "gouraud.I_Q": 4.82, "phong": 9.9}})"},
      {&rogers_marker, R"({"answers": {"gouraud.NdotL_A": -0.5, "gouraud.I_A": 0.15, "gouraud.I_Q": 1.7}})"},
      {&rogers_marker, R"({"student": "s", "answers": {"gouraud.IA": 4.2, "given.ka": 0.15, "phong.N_P": [0, 0, 1]}})"},
      {&colour_marker, R"({"answers": {"gouraud": [0.1, 0.2, 0.3], "flat": [0.5, 0.5, 0.5], "phong.N_P": [0, 0, 1]}})"},
  };
  std::set<Status> seen;
  int named = 0;
  for (const auto& [m, answers] : cases) {
    INFO(answers);
    const Submission s =
        parse_submission(nlohmann::json::parse(answers), "answers.json", m->key(), m->problem().point.name);
    const Report full = m->mark(s), marks = m->mark(s, Detail::Gradebook);
    CHECK(full.score == marks.score);
    CHECK(full.max == marks.max);
    CHECK(full.name() == marks.name());
    REQUIRE(full.verdicts.size() == marks.verdicts.size());
    for (size_t i = 0; i < full.verdicts.size(); ++i) {
      const Verdict &a = full.verdicts[i], &b = marks.verdicts[i];
      INFO(a.id);
      CHECK(a.id == b.id);
      CHECK(a.status == b.status);
      CHECK(a.given.has_value() == b.given.has_value());
      if (a.given && b.given) CHECK(same_bits(*a.given, *b.given));
      CHECK(a.given_raw == b.given_raw);
      CHECK(a.mistake == b.mistake);
      CHECK(a.required == b.required);
      CHECK(a.marks == b.marks);
      CHECK(a.credit == b.credit);
      REQUIRE(a.accepted.has_value() == b.accepted.has_value());
      for (int k = 0; a.accepted && k < a.accepted->size(); ++k) {
        CHECK((*a.accepted)[k].lo == (*b.accepted)[k].lo);
        CHECK((*a.accepted)[k].hi == (*b.accepted)[k].hi);
      }
      CHECK_FALSE(a.message.empty());  // a report has its words; a gradebook none
      CHECK(b.message.empty());
      CHECK(b.used.empty());
      seen.insert(a.status);
      named += a.mistake.has_value();
    }
    CHECK(gradebook_csv(*m, {{"answers.json", full, ""}}) == gradebook_csv(*m, {{"answers.json", marks, ""}}));
  }
  CHECK(seen.size() == 5);  // every status met
  CHECK(named >= 2);
}

// ---- Marking that blames only what happened (issue 18) --------------------------------

namespace {

Problem problem_file(const std::string& name, const nlohmann::json& checking = nullptr) {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/" + name);
  nlohmann::json doc = nlohmann::json::parse(in);
  if (!checking.is_null()) doc["checking"] = checking;
  return parse_problem(doc, name);
}

std::string plain_message(const Report& r, const std::string& id) { return rich_to_plain(verdict(r, id).message); }

}  // namespace

TEST_CASE("Follow-through is judged from the student's own numbers, whatever the problem allows", "[check][fair]") {
  // diamond-lamp-and-eye: the most any intensity can be is I_a k_a + I_l (k_d + k_s) = 0.1 + 0.4 + 0.3 = 0.8.
  // The student's I_D is the key's 0.4151 + 1.5 = 1.92 (above it); their I_A = 0.12 and I_C = 0.44 are right.
  // Worked from their own numbers (Q and R halfway along DA and DC, P halfway from Q to R):
  //   I_Q = 0.5 × 1.92 + 0.5 × 0.12 = 1.02, I_R = 0.5 × 1.92 + 0.5 × 0.44 = 1.18, I_P = 0.5 × 1.02 + 0.5 × 1.18 = 1.10.
  const Marker m(problem_file("diamond-lamp-and-eye.json"));
  const Report r = mark(m, R"({"answers": {"gouraud.I_D": 1.92, "gouraud.I_A": 0.12, "gouraud.I_C": 0.44,
                                           "gouraud.I_Q": 1.02, "gouraud.I_R": 1.18, "gouraud": 1.10}})");
  CHECK(verdict(r, "gouraud.I_D").status == Status::Incorrect);
  CHECK_FALSE(verdict(r, "gouraud.I_D").mistake);
  for (const char* id : {"gouraud.I_Q", "gouraud.I_R", "gouraud.I_P"}) {
    INFO(id << ": " << plain_message(r, id));
    CHECK(verdict(r, id).status == Status::FollowThrough);
    CHECK_FALSE(verdict(r, id).mistake);
  }
  CHECK(verdict(r, "gouraud.I_Q").used == std::vector<std::string>{"gouraud.I_D", "gouraud.I_A"});
}

namespace {

// A single point lit head on: N̂ = L̂ = k̂, I_l = 3, k_d = 0.8, no ambient or specular light:
// the key's N·L is 1 and I_P = 3 × 0.8 × 1 = 2.4, the most the light can give.
Problem head_on() {
  return parse_problem(nlohmann::json::parse(R"({
    "title": "head on", "point": {"name": "P", "normal": [0, 0, 1]},
    "lights": [{"direction": [0, 0, 1], "intensity": 3}], "ambient": 0, "viewer": [0, 0, 1],
    "material": {"ka": 0, "kd": 0.8, "ks": 0, "n": 1}})"),
                       "head-on.json");
}

}  // namespace

TEST_CASE("A value that follows from the student's impossible N·L is follow-through", "[check][fair]") {
  const Marker m(head_on());
  // A published key with N·L = 9: 3 × 0.8 × 9 = 21.6 follows from it, though no light gives 21.6.
  const Report r = mark(m, R"({"answers": {"lighting.NdotL_P": 9, "lighting.I_P": 21.6}})");
  CHECK(verdict(r, "lighting.NdotL_P").status == Status::Incorrect);
  CHECK(verdict(r, "lighting.I_P").status == Status::FollowThrough);
  CHECK_FALSE(verdict(r, "lighting.I_P").mistake);
  CHECK(plain_message(r, "lighting.I_P") ==
        "Not the key's 2.40, but it follows correctly from your $\\hat{N}_{P} \\cdot \\hat{L} = 9.00$, which gives "
        "$I_{P} = 21.60$.");
}

TEST_CASE("A total worked from the student's own unnormalised diffuse part names no mistake of its own",
          "[check][fair]") {
  // sphere-probe-blinn-falloff: the light 5 units in front, L = 5k̂, so with L unnormalised the
  // diffuse part is 100/25 × 0.5 × 5 = 10.00 (the key's 2.00), and the total adds the key's
  // ambient 0.1 and specular 2.0 (Blinn's Ĥ is normalised either way): 0.1 + 10 + 2 = 12.10.
  const Marker m(problem_file("sphere-probe-blinn-falloff.json"));
  const Report r = mark(m, R"({"answers": {"lighting.diffuse_P": 10.00, "lighting.I_P": 12.10}})");
  const Verdict& diffuse = verdict(r, "lighting.diffuse_P");
  REQUIRE(diffuse.mistake);
  CHECK(*diffuse.mistake == Mistake::UnnormalizedLight);
  const Verdict& total = verdict(r, "lighting.I_P");
  INFO(total.message);
  CHECK(total.status == Status::FollowThrough);
  CHECK_FALSE(total.mistake);  // not unnormalized-normal, with |N_P| = 1
  CHECK(total.used == std::vector<std::string>{"lighting.diffuse_P"});
}

TEST_CASE("A mistake the student's right answer rules out is not named", "[check][fair]") {
  // Rogers' flat I_P with V unnormalised is 8.54 (checked above); a student who hands in the
  // right R̂·V̂ = 0.54 cannot have used V unnormalised for it, so 8.54 is no unnormalized-view.
  const Marker m(rogers());
  const Report r = mark(m, R"({"answers": {"flat.RdotV_P": 0.54, "flat": 8.54}})");
  CHECK(verdict(r, "flat.RdotV_P").status == Status::Correct);
  CHECK(verdict(r, "flat.I_P").status == Status::Incorrect);
  CHECK_FALSE(verdict(r, "flat.I_P").mistake);
}

namespace {

// Rogers' surface with every Gouraud step required, one mark each.
Problem rogers_every_gouraud_step(const std::string& repeated) {
  const Derivation key = solve(rogers());
  nlohmann::json required = nlohmann::json::array();
  for (const auto& s : key.steps()) {
    if (key.quantity(s).id.technique == Technique::Gouraud) required.push_back(key.name(s));
  }
  nlohmann::json checking = {{"required", required}};
  if (!repeated.empty()) checking["repeated_mistake"] = repeated;
  return rogers(checking);
}

// The Python reference's derivation of `file` with the mistake made (tests/reference/), carried
// exactly, or rounded to 2 places as by hand and each value then written to 2 places.
nlohmann::json reference_steps(const std::string& file, const std::string& mistake, bool rounded) {
  std::string command = "python3 " SHADESTEP_SOURCE_DIR "/tests/reference/shading_reference.py " SHADESTEP_SOURCE_DIR
                        "/problems/" +
                        file + " --mistake " + mistake + (rounded ? " --carry displayed --decimals 2" : "");
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  nlohmann::json steps = nlohmann::json::parse(out)["steps"];
  if (rounded) {
    for (auto& [id, v] : steps.items()) {
      if (v.is_array())
        for (auto& c : v) c = std::round(c.get<double>() * 100) / 100;
      else
        v = std::round(v.get<double>() * 100) / 100;
    }
  }
  return steps;
}

}  // namespace

TEST_CASE("A mistake made consistently at every Gouraud step is named alone and costs one step under once",
          "[check][fair][mistakes]") {
  const Marker once(rogers_every_gouraud_step("")), every(rogers_every_gouraud_step("every"));
  REQUIRE(once.rules().repeated_once);
  REQUIRE_FALSE(every.rules().repeated_once);
  for (const char* code : {"missing-ambient", "unnormalized-normal", "unnormalized-view", "reflection-sign",
                           "swapped-weights", "halfway-vector"}) {
    for (const bool rounded : {false, true}) {
      INFO(code << (rounded ? ", rounded to 2 places" : ", exact"));
      const nlohmann::json steps = reference_steps("rogers-surface.json", code, rounded);
      nlohmann::json answers = nlohmann::json::object();
      for (const auto& [id, v] : steps.items()) {
        if (id.rfind("gouraud.", 0) == 0 && once.key().find_step(id)) answers[id] = v;
      }
      const Submission s = parse_submission({{"answers", answers}}, "answers.json", once.key(), "P");
      const Report a = once.mark(s), b = every.mark(s);
      int named = 0;
      std::string first;
      for (const Verdict& v : a.verdicts) {
        INFO(v.id << ": " << rich_to_plain(v.message));
        CHECK((v.status != Status::Incorrect || v.mistake.has_value()));  // every wrong step is explained
        if (!v.mistake) continue;
        REQUIRE(v.mistakes().size() == 1);
        CHECK(mistake_code(v.mistakes()[0]) == code);
        if (first.empty())
          first = v.id;
        else
          CHECK(v.status == Status::FollowThrough);
        CHECK((v.status == Status::Incorrect) == (v.id == first));
        ++named;
      }
      CHECK(named >= 1);
      CHECK(a.score == a.max - 1);  // the mistake costs its first step only
      int lost = 0;
      for (const Verdict& v : b.verdicts) lost += v.status == Status::Incorrect;
      CHECK(lost == named);  // under every, each step it is named at
      CHECK(b.score == b.max - named);
    }
  }
}

TEST_CASE("A later step that repeats a mistake says where it was penalised", "[check][fair]") {
  // Missing ambient (I_a k_a = 0.15) at A, B and C: 4.204 − 0.15 = 4.05, 4.5509 − 0.15 = 4.40, 4.4777 − 0.15 = 4.33.
  const Marker m(rogers({{"required", {"gouraud.I_A", "gouraud.I_B", "gouraud.I_C"}}}));
  const Report r = mark(m, R"({"answers": {"gouraud.I_A": 4.05, "gouraud.I_B": 4.40, "gouraud.I_C": 4.33}})");
  CHECK(verdict(r, "gouraud.I_A").status == Status::Incorrect);
  const Verdict& b = verdict(r, "gouraud.I_B");
  CHECK(b.status == Status::FollowThrough);
  CHECK(b.repeats == "gouraud.I_A");
  CHECK(plain_message(r, "gouraud.I_B") ==
        "The same mistake as at $I_{A}$, which lost its marks there; it is not penalised again. You left out the "
        "ambient term $I_a k_a = 0.15$. Worked that way, $I_{B} = 4.40$; the right value is 4.55.");
  CHECK(r.score == 2);
  const nlohmann::json j = check_json(m, r);
  CHECK(j["repeated_mistake"] == "once");
  CHECK(j["verdicts"][1]["mistakes"] == nlohmann::json{"missing-ambient"});
  CHECK(j["verdicts"][1]["repeats"] == "gouraud.I_A");
  CHECK(gradebook_csv(m, {{"answers.json", r, ""}}) ==
        "student,file,score,max,repeated_mistake,gouraud.I_A,gouraud.I_B,gouraud.I_C,error\n"
        "answers.json,answers.json,2,3,once,incorrect,follow-through,follow-through,\n");
  CHECK(check_markdown(m, r).find("A mistake repeated at a later step costs marks once (`repeated_mistake: once`).") !=
        std::string::npos);
  CHECK(rules_error({{"repeated_mistake", "twice"}}) ==
        "rogers.json: /checking/repeated_mistake: expected \"once\" or \"every\", got \"twice\"");
}

TEST_CASE("Two mistakes made together are named as a pair", "[check][fair][mistakes]") {
  // N = 2k̂ and L = 3k̂, neither normalised: N·L = 6 in place of 1, so I = 0.1 + 0.5 × 6 = 3.1;
  // N alone unnormalised gives 0.1 + 0.5 × 2 = 1.1, L alone 0.1 + 0.5 × 3 = 1.6.
  const Marker m(parse_problem(nlohmann::json::parse(R"({
    "title": "both", "point": {"name": "P", "normal": [0, 0, 2]},
    "lights": [{"direction": [0, 0, 3], "intensity": 1}], "ambient": 1, "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0, "n": 1}})"),
                               "both.json"));
  const Report single = mark(m, R"({"answers": {"lighting": 1.1}})");
  CHECK(verdict(single, "lighting.I_P").mistakes() == std::vector<Mistake>{Mistake::UnnormalizedNormal});
  const Report r = mark(m, R"({"answers": {"lighting": 3.1}})");
  const Verdict& v = verdict(r, "lighting.I_P");
  CHECK(v.status == Status::Incorrect);
  CHECK(v.mistakes() == std::vector<Mistake>{Mistake::UnnormalizedNormal, Mistake::UnnormalizedLight});
  CHECK(v.mistake == Mistake::UnnormalizedNormal);
  CHECK(plain_message(r, "lighting.I_P") ==
        "You made two mistakes together: you used a face or vertex normal without dividing it by its length, and you "
        "used L without dividing it by its length. Worked that way, $I_{P} = 3.10$; the right value is 0.60.");
  CHECK(check_json(m, r)["verdicts"][0]["mistakes"] == nlohmann::json{"unnormalized-normal", "unnormalized-light"});
}

TEST_CASE("Rounding the terms inside a formula is reached, and only at the tolerance's places",
          "[check][fair][rounding]") {
  // The notes' I_C = 0.15 + 10 [(0.14) + (0.29)] = 0.15 + 4.30 = 4.45: their terms k_d (N̂_C·L̂) =
  // 0.15 × 0.9603 = 0.1441 and k_s (R̂_C·V̂)² = 0.8 × 0.6008² = 0.2887, each rounded to 2 places. Unrounded,
  // 0.15 + 10 × (0.1441 + 0.2887) = 4.4777. At 4 places the terms are 0.1441 and 0.2887: I_C from 4.477 to 4.478.
  const Marker two(rogers()), four(rogers(), "rounding:4");
  const Report r = mark(two, R"({"answers": {"gouraud.I_C": 4.45}})");
  CHECK(verdict(r, "gouraud.I_C").status == Status::Correct);
  CHECK(plain_message(r, "gouraud.I_C") ==
        "Correct, reached by rounding inside the formula: each term written rounded to 2 places.");
  CHECK(plain_message(mark(two, R"({"answers": {"gouraud.I_C": 4.48}})"), "gouraud.I_C") == "Correct.");
  CHECK(verdict(mark(four, R"({"answers": {"gouraud.I_C": 4.45}})"), "gouraud.I_C").status == Status::Incorrect);
  CHECK(verdict(mark(four, R"({"answers": {"gouraud.I_C": 4.4777}})"), "gouraud.I_C").status == Status::Correct);
}

TEST_CASE("The notes' own numbers: the slip at I_B is the one thing marked wrong at the vertices", "[check][fair]") {
  const Marker m(rogers());
  const Report r = m.mark(m.load(SHADESTEP_SOURCE_DIR "/tests/answers/notes-rogers.json"));
  CHECK(verdict(r, "gouraud.I_A").status == Status::Correct);
  CHECK(verdict(r, "gouraud.I_B").status == Status::Incorrect);  // 4.65 for 4.55
  CHECK(verdict(r, "gouraud.I_C").status == Status::Correct);
  for (const char* id : {"gouraud.I_Q", "gouraud.I_R", "gouraud.I_P"}) {
    INFO(id);
    CHECK((verdict(r, id).status == Status::Correct || verdict(r, id).status == Status::FollowThrough));
  }
}

TEST_CASE("An incorrect colour says which channels are off and by how much", "[check][fair][colour]") {
  const Marker m(problem_file("cyan-lacquer-colour.json"));
  // The published slip: blue 0.663 for 0.726, off by 0.663 − 0.726 = −0.063.
  const Report r = mark(m, R"({"answers": {"flat": [0.444, 0.94, 0.663]}})");
  CHECK(plain_message(r, "flat.I_P") ==
        "Expected $I_{P} = (0.444, 0.940, 0.726)$. The blue channel is off, by -0.063.");
  const Report two = mark(m, R"({"answers": {"flat": [0.5, 0.94, 0.663]}})");
  CHECK(plain_message(two, "flat.I_P") ==
        "Expected $I_{P} = (0.444, 0.940, 0.726)$. The red and blue channels are off, by 0.056 and -0.063.");
}

TEST_CASE("A student who keeps more digits than asked is never marked down", "[check][fair][rounding]") {
  // L = (0.1234446, 0, √(1 − 0.1234446²)) has length 1: L̂x = 0.1234446, whose roundings to 2, 3, …
  // places are 0.12, 0.123, 0.1234, 0.12344, 0.123445 and 0.1234446.
  nlohmann::json j = nlohmann::json::parse(R"json({
    "title": "digits", "point": {"name": "P", "normal": [0, 0, 1]},
    "lights": [{"direction": [0.1234446, 0, "sqrt(1 - 0.1234446^2)"], "intensity": 1}], "ambient": 0,
    "viewer": [0, 0, 1], "material": {"ka": 0, "kd": 0.5, "ks": 0, "n": 1}})json");
  const Marker m(parse_problem(j, "digits.json"));
  const Interval x = m.accepted("given.Lhat")[0];
  for (const double written : {0.12, 0.123, 0.1234, 0.12344, 0.123445, 0.1234446}) {
    INFO(written);
    CHECK(x.contains(written));
  }
  CHECK_FALSE(x.contains(0.123446));  // no rounding of 0.1234446
  CHECK_FALSE(x.contains(0.125));
}

TEST_CASE("Every problem's own JSON key handed back is correct, at every tolerance and carry and more digits",
          "[check][fair][slow]") {
  for (const auto& e : std::filesystem::directory_iterator(SHADESTEP_SOURCE_DIR "/problems")) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    const nlohmann::json doc = nlohmann::json::parse(in);
    for (const char* carry : {"exact", "displayed"}) {
      nlohmann::json d = doc;
      d["precision"]["carry"] = carry;
      const Problem p = parse_problem(d, e.path().filename().string());
      const int K = p.decimals;
      for (const std::string& tolerance :
           {std::string("rounding:") + std::to_string(K), std::string("decimals:") + std::to_string(K),
            std::string("sigfigs:3"), std::string("abs:0.01"), std::string("rel:0.01")}) {
        const Marker m(p, tolerance);
        const nlohmann::json key = derivation_json(m.key());
        const bool places = tolerance[0] == 'r' && tolerance[1] == 'o';
        // The key as printed, and under rounding:K each value written to K … K + 6 places.
        for (int extra = -1; extra <= (places ? 6 : -1); ++extra) {
          nlohmann::json answers = nlohmann::json::object();
          for (const auto& s : key["steps"]) {
            if (!s.is_object()) continue;  // where the scan-line table is written
            nlohmann::json v = s["value"];
            if (extra >= 0) {
              if (v.is_array())
                for (auto& c : v) c = round_to(c.get<double>(), K + extra);
              else
                v = round_to(v.get<double>(), K + extra);
            }
            answers[s["id"].get<std::string>()] = v;
          }
          const Report r = m.mark(parse_submission({{"answers", answers}}, "key.json", m.key(), p.point.name));
          for (const Verdict& v : r.verdicts) {
            if (v.status == Status::Missing) continue;
            INFO(e.path().filename() << " carry " << carry << " " << tolerance << " written to "
                                     << (extra < 0 ? "full precision" : std::to_string(K + extra) + " places") << ": "
                                     << v.id << " " << rich_to_plain(v.message));
            CHECK(v.status == Status::Correct);
          }
        }
      }
    }
  }
}

TEST_CASE("A component that is 0 but for rounding error is 0 in the key, and any finite answer is read",
          "[check][fair]") {
  // cube-corner's R̂_B = 2(N̂·L̂)N̂ − L̂ comes out as (1.1e-16, −1, 1.1e-16) in doubles; it is (0, −1, 0).
  const Marker m(problem_file("cube-corner.json"));
  const Value& r = m.key().value(*m.key().find_step("gouraud.R_B"));
  CHECK(r[0] == 0);
  CHECK(r[1] == Approx(-1).margin(1e-12));
  CHECK(r[2] == 0);
  const Report tiny = mark(m, R"({"answers": {"gouraud.R_B": [1.1e-16, -1, 1.1e-16], "gouraud.NdotL_B": 1e-300}})");
  CHECK(verdict(tiny, "gouraud.R_B").status == Status::Correct);
  CHECK(verdict(tiny, "gouraud.NdotL_B").status == Status::Incorrect);
}

TEST_CASE("A scan-line table's rows, listed by solve --format json, are marked", "[check][fair]") {
  // The independent reference (tests/reference/scanline_reference.py) gives the table's
  // I[0,5] = 4.2039984 and I[5,5] = 4.2874372 for rogers-scanlines (3 places).
  const Marker m(problem_file("rogers-scanlines.json"));
  const Report r = mark(m, R"({"answers": {"gouraud.I[0,5]": 4.204, "gouraud.I[5,5]": 4.287, "gouraud.I[1,5]": 9.9}})");
  CHECK(verdict(r, "gouraud.I[0,5]").status == Status::Correct);
  CHECK(verdict(r, "gouraud.I[0,5]").expected->num() == Approx(4.2039984).margin(1e-6));
  CHECK(verdict(r, "gouraud.I[5,5]").status == Status::Correct);
  CHECK(verdict(r, "gouraud.I[5,5]").expected->num() == Approx(4.2874372).margin(1e-6));
  CHECK(verdict(r, "gouraud.I[1,5]").status == Status::Incorrect);
  CHECK(plain_message(r, "gouraud.I[1,5]").rfind("Expected $", 0) == 0);
  CHECK_THROWS_WITH(mark(m, R"({"answers": {"gouraud.I[0,5]": [1, 2, 3]}})"),
                    "answers.json: /answers/gouraud.I[0,5]: expected a number, got [1, 2, 3]");
  CHECK(verdict(mark(m, R"({"answers": {"gouraud.I[99,5]": 1}})"), "gouraud.I[99,5]").status == Status::UnknownStep);
}

TEST_CASE("a mistake's message prints its value and the right one to more places when they would print alike",
          "[check]") {
  // In two-lights and diamond-lamp-and-eye a mistake moves I_P by less than half a unit of
  // the second place: "I_P = 3.27; the right value is 3.27" said nothing.
  // The message as Markdown writes it, math between $ signs.
  const auto markdown = [](const std::string& rich) {
    std::string out;
    append_rich(
        out, rich, [](std::string& o, std::string_view t) { o += t; },
        [](std::string& o, std::string_view m) { o += "$" + std::string(m) + "$"; });
    return out;
  };
  const std::regex worked(R"(Worked that way, \$.* = (-?[0-9.]+)\$; the right value is (-?[0-9.]+)\.$)");
  // A mistake is listed only where it can be told from the key (its range does not hold the
  // key's value, issue 28): 3.272 where the key is 3.268 can, since 3.27 is the key's own.
  for (const char* name : {"two-lights", "diamond-lamp-and-eye"}) {
    for (const bool tight : {false, true}) {
      std::ifstream in(std::string(SHADESTEP_SOURCE_DIR "/problems/") + name + ".json");
      const Marker marker(parse_problem(nlohmann::json::parse(in), std::string(name) + ".json"),
                          tight ? std::optional<std::string>("abs:0.0001") : std::nullopt);
      int longer = 0;
      for (const auto& id : marker.rules().required) {
        for (const auto& m : marker.mistaken_values(id)) {
          const Value& key = marker.key().quantity(*marker.key().find(id)).value;
          CHECK_FALSE(within(key, m.named));  // listed only where it can be told from the key
          bool moves = false;
          for (int c = 0; c < key.size(); ++c) moves = moves || std::fabs(m.value[c] - key[c]) > 1e-9;
          if (!moves) continue;
          std::smatch match;
          const std::string message = markdown(m.message);
          if (!std::regex_search(message, match, worked)) continue;
          INFO(name << " " << id << ": " << message);
          CHECK(match[1].str() != match[2].str());
          // Both to the same places: the problem's 2, or more.
          const std::string wrong = match[1].str(), right = match[2].str();
          CHECK(wrong.size() - wrong.find('.') == right.size() - right.find('.'));
          if (right.size() - right.find('.') > 3) ++longer;
        }
      }
      INFO(name << (tight ? " at abs:0.0001" : ""));
      if (tight) CHECK(longer > 0);  // at rounding:2, two-lights has no such mistake left that can be told apart
    }
  }
}

TEST_CASE("Answers on given vertex intensities are marked, with follow-through and a named mistake", "[check]") {
  const Marker m(load_problem(SHADESTEP_SOURCE_DIR "/problems/rasterized-triangle-intensities.json"));
  // Key: I_Q = 9.5, I_R = 11.5, t = 0.75, I_P = 11.0. From the student's wrong I_R = 12.0:
  // I_P = 0.25 × 9.5 + 0.75 × 12.0 = 11.375 → 11.38.
  const Report r = mark(m, R"({"answers": {"gouraud.I_Q": 9.5, "gouraud.I_R": 12.0, "gouraud": 11.38}})");
  CHECK(verdict(r, "gouraud.I_Q").status == Status::Correct);
  CHECK(verdict(r, "gouraud.I_R").status == Status::Incorrect);
  const Verdict& p = verdict(r, "gouraud.I_P");
  CHECK(p.status == Status::FollowThrough);
  CHECK(p.used == std::vector<std::string>{"gouraud.I_Q", "gouraud.I_R"});  // both of the student's that it reads
  CHECK(r.score == 1);
  CHECK(r.max == 1);  // Gouraud's result alone is required: nothing else is solved
  // Weights swapped along the scan line: 0.75 × 9.5 + 0.25 × 11.5 = 10.0.
  const Report swapped = mark(m, R"({"answers": {"gouraud": 10.0}})");
  const Verdict& s = verdict(swapped, "gouraud.I_P");
  CHECK(s.status == Status::Incorrect);
  REQUIRE(s.mistake);
  CHECK(mistake_code(*s.mistake) == "swapped-weights");
  // The given intensities are data, not steps to answer.
  const Report given = mark(m, R"({"answers": {"gouraud": 11.0, "given.I_A": 5}})");
  CHECK(verdict(given, "gouraud.I_P").status == Status::Correct);
  CHECK(verdict(given, "given.I_A").status == Status::UnknownStep);
}

namespace {

// The glyphs a line of Markdown shows, roughly: its math with the commands and braces taken
// out (\hat{i} is i), its dollars and escapes gone.
size_t shown_glyphs(const std::string& line) {
  size_t n = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c == '\\') {
      while (i + 1 < line.size() && std::isalpha(static_cast<unsigned char>(line[i + 1]))) ++i;
      continue;
    }
    if (c == '$' || c == '{' || c == '}' || (c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: the same glyph
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("The marking report's table fits a page: vectors and colours are written below it", "[check][report]") {
  const Marker m(rogers());
  const std::string report = check_markdown(
      m, mark(m, R"({"answers": {"gouraud.N_A": [-3.25, 5.63, 17.5], "gouraud.Nhat_A": [-0.17, 0.30, 0.94],
                                               "flat": 3.86}})"));
  std::istringstream lines(report);
  size_t rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|", 0) != 0) continue;
    ++rows;
    CAPTURE(line);
    CHECK(shown_glyphs(line) <= 100);
  }
  CHECK(rows == 7);  // the head, its rule, the three steps handed in and the two required ones missing
  // The numbers in the table, the vectors numbered in it and written in full after it.
  CHECK(report.find("| Flat: intensity at P, $I_{P}$ | $3.86$ | $3.86$ | $[") != std::string::npos);
  CHECK(report.find("| (1) | (1) | (1) | correct |") != std::string::npos);
  CHECK(report.find("| (2) | (2) | (2) | correct |") != std::string::npos);
  CHECK(report.find("- **(1)** Gouraud: normal at A, $N_{A}$: given $-3.25\\hat{i} + 5.63\\hat{j} + 17.5\\hat{k}$; key "
                    "$-3.25\\hat{i} + 5.63\\hat{j} + 17.50\\hat{k}$; accepted "
                    "$[-3.2500, -3.2500]\\hat{i} + [5.6290, 5.6300]\\hat{j} + [17.5000, 17.5000]\\hat{k}$.") !=
        std::string::npos);
}

namespace {

// A variant of Rogers' example (examples/vary/rogers-surface.json, seed 3, student 027): a
// light of 11, the eye towards (0, 1, 2), k_d = 0.25, k_s = 0.5 and n = 6. With n = 6 the
// rounding of R·V to 2 places moves I_P far: the reference (tests/reference) gives, for
// gouraud.I_P, the key 6.984, swapped weights 7.136 exactly and 7.33 with every step rounded
// to 2 places (I_Q = 7.23, I_R = 7.43).
Problem rogers_variant(const nlohmann::json& checking = nullptr) {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/rogers-surface.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  for (const char* key : {"statement", "conventions", "attenuation"}) doc.erase(key);
  doc["lights"][0]["intensity"] = 11;
  doc["viewer"] = {0, 1, 2};
  doc["material"] = {{"ka", 0.15}, {"kd", 0.25}, {"ks", 0.5}, {"n", 6}};
  if (!checking.is_null()) doc["checking"] = checking;
  return parse_problem(doc, "variant.json");
}

}  // namespace

TEST_CASE("A mistake named far from the value it works out says the range it reaches", "[check][mistakes]") {
  const std::string prefix =
      "You interchanged the weights of the two ends in the interpolation of $I_{Q}$, $I_{R}$ and $I_{P}$: each end got "
      "the weight that belongs to the other. Worked that way, $I_{P} = 7.14$, ";
  // 7.33, the swapped chain rounded by hand, is 0.19 from 7.136: the message says the range
  // that reaches it, from the exact chain's 7.136 (or a little below, by rounding inside the
  // formulas) to the hand's 7.33.
  const Marker m(rogers_variant());
  const Report r = mark(m, R"({"answers": {"gouraud.I_P": 7.33}})");
  const Verdict& v = verdict(r, "gouraud.I_P");
  CHECK(v.mistakes() == std::vector<Mistake>{Mistake::SwappedWeights});
  const std::string message = plain_message(r, "gouraud.I_P");
  INFO(message);
  CHECK(message.rfind(prefix, 0) == 0);
  const std::regex reach(R"(, and rounding every intermediate value to 2 decimal places can give anything in )"
                         R"(\$\[([0-9.]+), ([0-9.]+)\]\$; the right value is 6\.98\.$)");
  std::smatch ends;
  REQUIRE(std::regex_search(message, ends, reach));
  const double lo = std::stod(ends[1].str()), hi = std::stod(ends[2].str());
  CHECK(lo <= 7.14);  // the exact chain's 7.136, printed to 2 places
  CHECK(lo >= 7.03);  // within 0.1 of it: the range is not the key's
  CHECK(hi == 7.33);  // the hand's
  // A quiz gives the same message to every number in the range (moodle_bank.cpp).
  bool quiz = false;
  for (const auto& mv : m.mistaken_values("gouraud.I_P")) {
    if (mv.mistake == Mistake::SwappedWeights) quiz = rich_to_plain(mv.message) == message;
  }
  CHECK(quiz);

  // Another tolerance: abs:0.2 would name swapped weights within 7.136 ± 0.2, [6.94, 7.34],
  // which holds the key's 6.98: it cannot be told from a right answer, so it is named nowhere,
  // and the lecturer is told so (issue 28).
  const Marker abs(rogers_variant({{"tolerance", "abs:0.2"}}));
  CHECK(mark(abs, R"({"answers": {"gouraud.I_P": 7.33}})").verdicts[0].mistake != Mistake::SwappedWeights);
  bool warned = false;
  for (const Indistinct& in : abs.indistinct()) {
    if (in.id == "gouraud.I_P") {
      warned = std::find(in.mistakes.begin(), in.mistakes.end(), Mistake::SwappedWeights) != in.mistakes.end();
      CHECK_FALSE(in.decimals);  // abs:A has no places to ask for
    }
  }
  CHECK(warned);
  // Where the range stays within 0.1 of the value worked, the value alone is said: abs:0.05.
  const Marker near(rogers_variant({{"tolerance", "abs:0.05"}}));
  CHECK(plain_message(mark(near, R"({"answers": {"gouraud.I_P": 7.17}})"), "gouraud.I_P") ==
        "You interchanged the weights of the two ends in the interpolation of $I_{Q}$, $I_{R}$ and $I_{P}$: each end "
        "got the weight that belongs to the other. Worked that way, $I_{P} = 7.14$; the right value is 6.98.");
}
