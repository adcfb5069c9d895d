// Marking a lecturer can defend (issue 28): a written number stands for what it rounds from,
// a value worked from right answers is right, follow-through only from something handed in, a
// mistake named only where it can be told from the key, and the lecturer told where it cannot.
// Each case's numbers are worked by hand in its comments.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "check/checker.h"
#include "check/moodle_bank.h"
#include "render/render_moodle.h"
#include "test_support.h"
#include "text/rich_text.h"

using namespace shadestep;
using namespace shadestep::testing;

namespace {

// The report of answers (a JSON text) written to a file and read back, so that the numbers
// are typed as written ("4.37", "0.960").
Report fair_mark(const Marker& m, const std::string& answers) {
  TempDir dir;
  return m.mark(m.load(dir.write("answers.json", answers)));
}

const Verdict& fair_verdict(const Report& r, const std::string& id) {
  for (const auto& v : r.verdicts) {
    if (v.id == id) return v;
  }
  FAIL("no verdict for " << id);
  return r.verdicts.front();
}

Problem fair_problem(const std::string& name, const nlohmann::json& checking = nullptr) {
  std::ifstream in(source_path("problems/" + name));
  nlohmann::json doc = nlohmann::json::parse(in);
  if (!checking.is_null()) doc["checking"] = checking;
  return parse_problem(doc, name);
}

}  // namespace

TEST_CASE("a student who rounds the unit normal as told and works on from it is right throughout", "[check][issue28]") {
  // Rogers' Phong at P: the key's N̂_P = (−0.1376, 0.2384, 0.9614), each written to 2 places
  // (−0.14, 0.24, 0.96), and worked on from those: N̂·L̂ = 0.96; R̂ = 2 (0.96) N̂ − k̂ =
  // (−0.2688, 0.4608, 0.8432), written (−0.27, 0.46, 0.84); R̂·V̂ = 1.03 / √3 = 0.5947, written
  // 0.59; I_P = 0.15 + 10 (0.15 × 0.96 + 0.8 × 0.59²) = 0.15 + 10 (0.144 + 0.27848) = 4.3748,
  // written 4.37, where the key (worked unrounded) is 4.49. Each follows from answers that were
  // right as written, so each is right, and earns its whole marks even at half credit for
  // follow-through.
  const Marker m(fair_problem("rogers-surface.json", {{"follow_through_credit", 0.5}}));
  const Report r = fair_mark(m, R"({"answers": {"phong.Nhat_P": [-0.14, 0.24, 0.96], "phong.NdotL_P": 0.96,
      "phong.R_P": [-0.27, 0.46, 0.84], "phong.RdotV_P": 0.59, "phong.I_P": 4.37}})");
  for (const char* id : {"phong.Nhat_P", "phong.NdotL_P", "phong.R_P", "phong.RdotV_P", "phong.I_P"}) {
    INFO(id << ": " << fair_verdict(r, id).message);
    CHECK(fair_verdict(r, id).status == Status::Correct);
  }
  const Verdict& I = fair_verdict(r, "phong.I_P");
  CHECK(I.credit == 1);
  CHECK(I.used == std::vector<std::string>{"phong.NdotL_P", "phong.RdotV_P"});
  CHECK(
      rich_to_plain(I.message) ==
      "Correct: it follows from your $\\hat{N}_{P} \\cdot \\hat{L} = 0.96$ and $\\hat{R}_{P} \\cdot \\hat{V} = 0.59$, "
      "all right as you wrote them (worked unrounded, the key gives 4.49).");
  // As a hint (check --hide-expected, the page), without the key's value.
  const Submission hinted = parse_submission(nlohmann::json::parse(R"({"answers": {"phong.Nhat_P": [-0.14, 0.24, 0.96],
      "phong.NdotL_P": 0.96, "phong.R_P": [-0.27, 0.46, 0.84], "phong.RdotV_P": 0.59, "phong.I_P": 4.37}})"),
                                             "a.json", m.key(), "P");
  const Report h = m.mark(hinted, Detail::Hints);
  CHECK(
      rich_to_plain(fair_verdict(h, "phong.I_P").message) ==
      "Correct: it follows from your $\\hat{N}_{P} \\cdot \\hat{L} = 0.96$ and $\\hat{R}_{P} \\cdot \\hat{V} = 0.59$, "
      "all right as you wrote them.");
  CHECK(h.hints);
  CHECK_FALSE(fair_verdict(h, "phong.I_P").expected);
  // Handed in alone, 4.37 follows from nothing the student wrote: incorrect.
  CHECK(fair_verdict(fair_mark(m, R"({"answers": {"phong.I_P": 4.37}})"), "phong.I_P").status == Status::Incorrect);
}

TEST_CASE("a written number stands for every number that rounds to it", "[check][issue28]") {
  // Rogers' Gouraud with a slip: I_A = 5.00 (the key's is 4.2040), then I_Q = 0.4 I_A + 0.6 I_B
  // from it. I_B is the key's 4.5509, or 4.55, or 4.58 as rounding every step to 2 places gives
  // it (the solution with carry: displayed). Their 5.00 stands for [4.995, 5.005]: I_Q reaches
  // 0.4 × 4.995 + 0.6 × 4.55 = 4.728 to 0.4 × 5.005 + 0.6 × 4.58 = 4.750, so 4.73 follows
  // through and 4.77 does not. Written 5.0, it stands for [4.95, 5.05], and 0.4 × 5.05 + 0.6 ×
  // 4.58 = 4.768 writes 4.77: follow-through.
  const Marker m(fair_problem("rogers-surface.json"));
  const auto q_of = [&](const char* answers) { return fair_verdict(fair_mark(m, answers), "gouraud.I_Q").status; };
  CHECK(q_of(R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73}})") == Status::FollowThrough);
  CHECK(q_of(R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.77}})") == Status::Incorrect);
  CHECK(q_of(R"({"answers": {"gouraud.I_A": 5.0, "gouraud.I_Q": 4.77}})") == Status::FollowThrough);
}

TEST_CASE("rounding inside the formula is correct, with a range that holds it, in check and in Moodle",
          "[check][issue28][moodle]") {
  // The rasterized triangle: I_P = (1 − 0.75) × 9.50 + 0.75 × 11.50 = 2.375 + 8.625 = 11.00;
  // each product written to 2 places, 2.38 + 8.63 = 11.01. 11.02 nothing reaches.
  const Marker m(fair_problem("rasterized-triangle-intensities.json"));
  const Report r = fair_mark(m, R"({"answers": {"gouraud.I_P": 11.01}})");
  const Verdict& v = fair_verdict(r, "gouraud.I_P");
  CHECK(v.status == Status::Correct);
  CHECK(rich_to_plain(v.message) ==
        "Correct, reached by rounding inside the formula: each term written rounded to 2 places.");
  CHECK(v.accepted->num().contains(11.01));
  CHECK(v.used.empty());
  CHECK(fair_verdict(fair_mark(m, R"({"answers": {"gouraud.I_P": 11.02}})"), "gouraud.I_P").status ==
        Status::Incorrect);
  // The Moodle box gives 11.01 full marks, and 11.02 none.
  const MoodleQuestion q = moodle_question(m, "c");
  REQUIRE(q.steps.size() == 1);
  const auto full = [&](double x) {
    for (const auto& a : q.steps[0].boxes[0].answers) {
      if (moodle_accepts(cloze_range(a.lo, a.hi)).contains(x)) return a.percent == 100;
    }
    return false;
  };
  CHECK(full(11.00));
  CHECK(full(11.01));
  CHECK_FALSE(full(11.02));
}

TEST_CASE("follow-through only from something handed in", "[check][issue28]") {
  // A cosine above 1 is nobody's: cube-corner's R̂·V̂ at C handed in alone as 1.01 was once
  // follow-through from nothing (what follows from no answers is not cut to [−1, 1]).
  const Marker cube(fair_problem("cube-corner.json"));
  const Report r = fair_mark(cube, R"({"answers": {"gouraud.RdotV_C": 1.01}})");
  const Verdict& v = fair_verdict(r, "gouraud.RdotV_C");
  CHECK(v.status == Status::Incorrect);
  CHECK(v.used.empty());
  // The rasterized triangle at rounding:1: t = 0.75 is written 0.8, and the range is the
  // formula over t in [0.75, 0.8] and 1 − t in [0.2, 0.25] taken apart: [0.2 × 9.5 + 0.75 ×
  // 11.5, 0.25 × 9.5 + 0.8 × 11.5] = [10.525, 11.575], written [10.5, 11.6]. 11.55 lies in it:
  // correct (not follow-through from nothing), and the report says that 1 place cannot pin
  // the step and that 2 would.
  const Marker one(fair_problem("rasterized-triangle-intensities.json", {{"tolerance", "rounding:1"}}));
  const Report at_one = fair_mark(one, R"({"answers": {"gouraud.I_P": 11.55}})");
  CHECK(fair_verdict(at_one, "gouraud.I_P").status == Status::Correct);
  CHECK(fair_verdict(at_one, "gouraud.I_P").used.empty());
  REQUIRE(one.ill_conditioned().size() == 1);
  CHECK(one.ill_conditioned()[0].accepted[0].lo == Approx(10.5).margin(1e-6));
  CHECK(one.ill_conditioned()[0].accepted[0].hi == Approx(11.6).margin(1e-6));
  CHECK(one.ill_conditioned()[0].decimals == 2);
}

TEST_CASE("a unit vector's components stay within [-1, 1] under abs:A", "[check][issue28]") {
  // Rogers' L̂ = k̂: under abs:0.05 a component of 1.04 is no unit vector's; 0.97 is within.
  const Marker m(fair_problem("rogers-surface.json", {{"tolerance", "abs:0.05"}}));
  CHECK(m.accepted("given.Lhat")[2].hi <= 1 + 1e-6);
  CHECK(fair_verdict(fair_mark(m, R"({"answers": {"given.Lhat": [0, 0, 1.04]}})"), "given.Lhat").status ==
        Status::Incorrect);
  CHECK(fair_verdict(fair_mark(m, R"({"answers": {"given.Lhat": [0, 0, 0.97]}})"), "given.Lhat").status ==
        Status::Correct);
}

TEST_CASE("a mistake is named only where it can be told from the key", "[check][issue28][mistakes]") {
  // Rogers' phong.I_P = 4.60: no-renormalize works out 4.61 from |N_P| = 0.9992, and rounding
  // every value to 2 places takes it anywhere in [4.43, 4.78], which holds the key's 4.49: it
  // cannot be told from a right answer, so it is not named.
  const Marker m(fair_problem("rogers-surface.json"));
  const Report r = fair_mark(m, R"({"answers": {"phong.I_P": 4.60}})");
  const Verdict& v = fair_verdict(r, "phong.I_P");
  CHECK(v.status == Status::Incorrect);
  CHECK_FALSE(v.mistake);
  CHECK(rich_to_plain(v.message) == "Expected $I_{P} = 4.49$.");
  for (const auto& mv : m.mistaken_values("phong.I_P")) CHECK(mv.mistake != Mistake::NoRenormalize);
  // The lecturer is told, with the places that tell them apart.
  bool told = false;
  for (const auto& in : m.indistinct()) {
    if (in.id != "phong.I_P") continue;
    told = std::find(in.mistakes.begin(), in.mistakes.end(), Mistake::NoRenormalize) != in.mistakes.end();
    CHECK(in.decimals == 3);
  }
  CHECK(told);
}

TEST_CASE("solve, vary and check tell the lecturer where the tolerance cannot tell a mistake from the answer",
          "[check][issue28][cli]") {
  // The simple problem with k_a = 0.004: I = 0.004 + 10 (0.5 + 0.4) = 9.004 by every technique
  // (every dot product 1). Leaving out the ambient term gives 9.000; at 2 places the key is
  // written 9.00, which is that: they cannot be told apart. At 3 places 9.004 and 9.000 can.
  nlohmann::json j = simple_problem();
  j["material"]["ka"] = 0.004;
  TempDir dir;
  const std::string problem = dir.write("faint.json", j.dump());
  const std::string answers = dir.write("a.json", R"({"answers": {"flat.I_P": 9.00}})");
  const std::string line = problem +
                           ": under rounding:2, {} cannot tell the right answer from missing-ambient (a student "
                           "who left out the ambient term I_a k_a); rounding:3 tells them apart\n";
  const auto lines = [&](std::initializer_list<const char*> ids) {
    std::string out;
    for (const char* id : ids) out += fmt::format(fmt::runtime(line), id);
    return out;
  };
  const CliResult c = run({"check", problem, answers});
  CHECK(c.status == 1);  // gouraud and phong not handed in
  CHECK(c.err == lines({"flat.I_P", "gouraud.I_P", "phong.I_P"}));
  const CliResult json = run({"check", problem, answers, "--format", "json"});
  const nlohmann::json report = nlohmann::json::parse(json.out);
  CHECK(report["indistinct"] == nlohmann::json::parse(R"([
    {"id": "flat.I_P", "mistakes": ["missing-ambient"], "decimals": 3},
    {"id": "gouraud.I_P", "mistakes": ["missing-ambient"], "decimals": 3},
    {"id": "phong.I_P", "mistakes": ["missing-ambient"], "decimals": 3}])"));
  // solve says so for a problem that will be marked (it has a "checking" object), and not for
  // its statement alone; at rounding:3 there is nothing to say.
  j["checking"] = {{"tolerance", "rounding:2"}};
  const std::string marked = dir.write("faint.json", j.dump());
  CHECK(run({"solve", marked}).err == lines({"flat.I_P", "gouraud.I_P", "phong.I_P"}));
  CHECK(run({"solve", marked, "--part", "statement"}).err.empty());
  j["checking"] = {{"tolerance", "rounding:3"}};
  CHECK(run({"solve", dir.write("faint.json", j.dump())}).err.empty());
  // vary: once for all its variants, naming the template.
  j["checking"] = {{"tolerance", "rounding:2"}};
  j["vary"] = {{"/lights/0/intensity", {{"int", {9, 11}}}}};  // I = 0.004 + 0.9 I_l: 8.104, 9.004, 9.904
  const std::string t = dir.write("faint.json", j.dump());
  const CliResult v = run({"vary", t, "--count", "3", "--out-dir", dir.file("v")});
  CHECK(v.status == 0);
  CHECK(v.err == lines({"flat.I_P", "gouraud.I_P", "phong.I_P"}));
}

TEST_CASE("a message states the credit a step earns when it is neither nothing nor all its marks", "[check][issue28]") {
  // Rogers with half credit for follow-through: I_A = 5.00 (the key's 4.2040), then I_Q from
  // it, 0.4 × 5.00 + 0.6 × 4.5509 = 4.7305, written 4.73: half of its 1 mark.
  const Marker m(fair_problem("rogers-surface.json",
                              {{"follow_through_credit", 0.5}, {"required", {"gouraud.I_A", "gouraud.I_Q"}}}));
  const Report r = fair_mark(m, R"({"answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73}})");
  const Verdict& q = fair_verdict(r, "gouraud.I_Q");
  CHECK(q.status == Status::FollowThrough);
  CHECK(q.credit == 0.5);
  CHECK(rich_to_plain(q.message) ==
        "Not the key's 4.41, but it follows correctly from your $I_{A} = 5.00$, which gives $I_{Q} = 4.73$. "
        "This step earns 0.5 of its 1 mark.");
}

TEST_CASE("a repeated mistake says it is not penalised again only when it is not", "[check][issue28]") {
  // Rogers' Gouraud with the ambient term I_a k_a = 0.15 left out at every vertex: I_A =
  // 4.2040 − 0.15 = 4.0540, written 4.05; I_B = 4.5509 − 0.15 = 4.4009, written 4.40. Under
  // repeated_mistake "once" I_A loses its mark and I_B repeats it: with full credit for
  // follow-through it is not penalised again; with half, it earns half its mark and says so.
  const std::string answers = R"({"answers": {"gouraud.I_A": 4.05, "gouraud.I_B": 4.40}})";
  const nlohmann::json required = {"gouraud.I_A", "gouraud.I_B"};
  const Marker full(fair_problem("rogers-surface.json", {{"required", required}}));
  const Report r = fair_mark(full, answers);
  CHECK(fair_verdict(r, "gouraud.I_A").mistake == Mistake::MissingAmbient);
  CHECK(fair_verdict(r, "gouraud.I_B").status == Status::FollowThrough);
  CHECK(rich_to_plain(fair_verdict(r, "gouraud.I_B").message)
            .rfind("The same mistake as at $I_{A}$, which lost its marks there; it is not penalised again. ", 0) == 0);
  const Marker half(fair_problem("rogers-surface.json", {{"required", required}, {"follow_through_credit", 0.5}}));
  const Report h = fair_mark(half, answers);
  const std::string message = rich_to_plain(fair_verdict(h, "gouraud.I_B").message);
  INFO(message);
  CHECK(message.rfind(
            "The same mistake as at $I_{A}$, which lost its marks there; here it earns follow-through credit. ", 0) ==
        0);
  CHECK(message.find("not penalised again") == std::string::npos);
  CHECK(message.size() > 34);
  CHECK(message.substr(message.size() - 34) == "This step earns 0.5 of its 1 mark.");
  CHECK(h.score == 0.5);
}

TEST_CASE("no accepted range of the key is unbounded where rounding can take a span to 0", "[check][issue28]") {
  // A sliver on the screen: A = (3, 0), B = (3.5, 0), C = (4, 10). The scan line y = 6 meets
  // CA at x_Q = 3 + 0.6 × 1 = 3.6 and CB at x_R = 3.5 + 0.6 × 0.5 = 3.8, and P = (3.7, 6) is
  // halfway: t = 0.1/0.2 = 0.5. At rounding:0 both ends round to 4, so x_R − x_Q may be 0 and
  // t anything: it is accepted as the key works it, and 999 is not.
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "A sliver",
    "vertices": [{"name": "A", "intensity": 5}, {"name": "B", "intensity": 9}, {"name": "C", "intensity": 14}],
    "techniques": ["gouraud"],
    "point": {"name": "P", "screen": {"A": [3, 0], "B": [3.5, 0], "C": [4, 10], "P": [3.7, 6]}},
    "checking": {"tolerance": "rounding:0"}})");
  const Marker m(parse(j));
  REQUIRE(m.key().find("screen.t_P"));
  const Interval t = m.accepted("screen.t_P")[0];
  CHECK(std::isfinite(t.lo));
  CHECK(std::isfinite(t.hi));
  CHECK(t.contains(0.5));
  CHECK_FALSE(t.contains(999));
  CHECK(fair_verdict(fair_mark(m, R"({"answers": {"screen.t_P": 999}})"), "screen.t_P").status == Status::Incorrect);
}
