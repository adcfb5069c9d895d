// Several points of one surface ("points", issue 9): the bad inputs, the work the points share
// derived once, each point's own steps, the results per point, and marking answers by id.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "check/checker.h"
#include "document/document.h"
#include "problem/limits.h"
#include "render/render_json.h"
#include "test_support.h"
#include "text/rich_text.h"

using namespace shadestep;
using namespace shadestep::testing;
using nlohmann::json;

namespace {

// problems/rogers-centroid-and-a-point.json: the notes' face 3, triangle ABC, at its centroid G
// and at P = 0.2 A + 0.3 B + 0.5 C.
json two_points() {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/rogers-centroid-and-a-point.json");
  return json::parse(in);
}

json ratio_point(const std::string& name, const std::string& q, const std::string& r) {
  return {{"name", name},
          {"face", "3"},
          {"edges",
           {{{"name", q}, {"from", "A"}, {"to", "B"}, {"ratio", 0.5}},
            {{"name", r}, {"from", "A"}, {"to", "C"}, {"ratio", 0.5}}}},
          {"span_ratio", 0.5}};
}

}  // namespace

TEST_CASE("points and point together, or no point at all in points, are refused", "[points]") {
  json both = two_points();
  both["point"] = both["points"][0];
  CHECK(parse_error(both) == "t.json: /points: give \"point\" or \"points\", not both");
  json empty = two_points();
  empty["points"] = json::array();
  CHECK(parse_error(empty) == "t.json: /points: expected an array of at least one point, got []");
  json not_list = two_points();
  not_list["points"] = json::object();
  CHECK(parse_error(not_list).rfind("t.json: /points: expected an array of at least one point", 0) == 0);
}

TEST_CASE("Names are unique across points, edge points and vertices", "[points]") {
  json same_point = two_points();
  same_point["points"][1]["name"] = "G";
  CHECK(parse_error(same_point) == "t.json: /points/1/name: the name \"G\" is used twice (first at /points/0/name)");
  json vertex = two_points();
  vertex["points"][1]["name"] = "B";
  CHECK(parse_error(vertex) == "t.json: /points/1/name: the name \"B\" is used twice");
  json edges = two_points();
  edges["points"] = {ratio_point("G", "Q", "R"), ratio_point("P", "Q", "S")};
  CHECK(parse_error(edges) ==
        "t.json: /points/1/edges/0/name: the name \"Q\" is used twice (first at /points/0/edges/0/name)");
  json edge_names = two_points();
  edge_names["points"][1]["edge_names"] = {"X", "Q1"};  // Q1 is the centroid's own Q
  CHECK(parse_error(edge_names) ==
        "t.json: /points/1/edge_names/1: the name \"Q1\" is used twice (first at /points/0)");
  json default_names = two_points();
  default_names["points"][0]["edge_names"] = {"Q2", "R2"};  // the names the second point would take
  CHECK(parse_error(default_names) ==
        "t.json: /points/1: the name \"Q2\" is used twice (first at /points/0/edge_names/0); name Q and R with "
        "\"edge_names\"");
}

TEST_CASE("Errors inside a point of points point into it", "[points]") {
  json j = two_points();
  j["points"][1]["barycentric"]["C"] = 0.4;
  CHECK(parse_error(j) == "t.json: /points/1/barycentric: the weights add up to 0.9, not 1");
  json normal = two_points();
  normal["points"][1] = {{"name", "P"}, {"normal", {0, 0, 1}}};
  CHECK(parse_error(normal) ==
        "t.json: /points/1/normal: the points of \"points\" lie on the polygon; the light at a single point with its "
        "own normal is asked with \"point\"");
  json screens = two_points();
  screens["points"] = {
      {{"name", "P"}, {"face", "3"}, {"screen", {{"A", {0, 5}}, {"B", {10, 20}}, {"C", {20, 0}}, {"P", {9.5, 14}}}}},
      {{"name", "S"}, {"face", "3"}, {"screen", {{"A", {0, 5}}, {"B", {10, 21}}, {"C", {20, 0}}, {"S", {9, 10}}}}}};
  CHECK(parse_error(screens) ==
        "t.json: /points/1/screen/B: vertex B is at (10, 21) here but at (10, 20) in /points/0: one surface has one "
        "screen");
}

TEST_CASE("At most 1,000 points are read", "[points][limits]") {
  json j = two_points();
  json many = json::array();
  for (size_t i = 0; i <= kMaxPoints; ++i) {
    many.push_back({{"name", "P" + std::to_string(i)},
                    {"face", "3"},
                    {"centroid", true},
                    {"edge_names", {"Q" + std::to_string(i), "R" + std::to_string(i)}}});
  }
  j["points"] = many;
  CHECK(parse_error(j) == "t.json: /points: 1001 points; at most 1000 are read");
  many.erase(many.end() - 1);
  j["points"] = many;
  CHECK(parse_error(j) == "");
}

TEST_CASE("Work the points share is derived once, and each point's own steps name it", "[points]") {
  const Derivation d = solve(parse(two_points()));
  size_t vertex_intensities = 0, placements = 0;
  for (const auto& s : d.steps()) {
    const std::string& id = d.name(s);
    vertex_intensities += id == "gouraud.I_A";
    placements += id.rfind("barycentric.", 0) == 0;
  }
  CHECK(vertex_intensities == 1);
  CHECK(placements == 0);  // by their weights, in one step: nothing locates Q and R (issue 22)
  // Gouraud at a barycentric point is α I_A + β I_B + γ I_C, one step.
  const double IA = value_of(d, "gouraud.I_A"), IB = value_of(d, "gouraud.I_B"), IC = value_of(d, "gouraud.I_C");
  CHECK(value_of(d, "gouraud.I_G") == Approx((IA + IB + IC) / 3).epsilon(1e-12));
  CHECK(value_of(d, "gouraud.I_P") == Approx(0.2 * IA + 0.3 * IB + 0.5 * IC).epsilon(1e-12));
  // Flat at P, in the polygon of G, refers to G's steps rather than repeating them.
  const Step& flat_P = *d.find_step("flat.I_P");
  CHECK(d.pool().node(flat_P.formula).op == Op::Ref);
  CHECK(d.pool().node(flat_P.formula).ref == *d.find("flat.I_G"));
  CHECK(equation_latex(d, flat_P) == "I_{P} = I_{G} = 3.86");
  CHECK(rich_to_plain(d.find_step("gouraud.I_P")->title) ==
        "For P: $P = \\alpha_{P} A + \\beta_{P} B + \\gamma_{P} C$, so its intensity is the same weighting of the "
        "intensities at A, B and C, found for G.");
}

TEST_CASE("The results are per point, and the aliases need the point named", "[points]") {
  const Problem p = parse(two_points());
  const Derivation d = solve(p);
  const json j = derivation_json(d);
  CHECK(j["results"]["gouraud"]["G"].get<double>() == Approx(value_of(d, "gouraud.I_G")));
  CHECK(j["results"]["phong"]["P"].get<double>() == Approx(value_of(d, "phong.I_P")));
  CHECK(resolve_step_id("gouraud", d, "G").empty());
  json checking = two_points();
  checking["checking"] = json::parse(R"({"required": ["gouraud"]})");
  CHECK(parse_error(checking).empty());  // parsing and solving leave the ids to validate_checking
  const Problem with_rules = parse(checking);
  try {
    validate_checking(with_rules, solve(with_rules));
    FAIL("accepted an alias with several points");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "t.json: /checking/required/0: the problem has several points, so name the point: "
          "\"gouraud.I_G\"");
  }
}

TEST_CASE("A student's answers to several points are marked by id, with follow-through and mistakes",
          "[points][check]") {
  const Marker m(parse(two_points()));
  // The key: I_A = 4.2040, I_B = 4.5509, I_C = 4.4777, so I_G = 13.2326/3 = 4.4109 and
  // I_P = 0.8408 + 1.3653 + 2.2389 = 4.4449, each in one step. A student with I_A = 5.00 (wrong)
  // then, by hand, I_P = 0.2 × 5.00 + 0.3 × 4.5509 + 0.5 × 4.4777 = 4.6041 → 4.60, which follows
  // through; at G the student left out the ambient term I_a k_a = 1 × 0.15 of Phong's 4.43: 4.28.
  const Report r =
      m.mark(parse_submission(json::parse(R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_P": 4.60, "phong.I_G": 4.28,
                      "gouraud.I_G": 4.41, "phong.I_P": 4.46, "gouraud": 4.4}})"),
                              "answers.json", m.key(), "G"));
  auto verdict = [&](const std::string& id) -> const Verdict& {
    for (const auto& v : r.verdicts) {
      if (v.id == id) return v;
    }
    FAIL("no verdict for " << id);
    throw;
  };
  CHECK(verdict("gouraud.I_A").status == Status::Incorrect);
  CHECK(verdict("gouraud.I_P").status == Status::FollowThrough);
  CHECK(verdict("gouraud.I_P").used == std::vector<std::string>{"gouraud.I_A"});
  CHECK(verdict("phong.I_G").status == Status::Incorrect);
  REQUIRE(verdict("phong.I_G").mistake);
  CHECK(mistake_code(*verdict("phong.I_G").mistake) == "missing-ambient");
  CHECK(verdict("gouraud.I_G").status == Status::Correct);
  CHECK(verdict("phong.I_P").status == Status::Correct);
  CHECK(verdict("gouraud").status == Status::UnknownStep);  // which point's? Reported, not counted
  CHECK(r.max == 6);                                        // each technique at each point
  CHECK(r.score == 3);
}
