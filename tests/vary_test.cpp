#include "vary/vary.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "check/checker.h"
#include "test_support.h"
#include "vary/roster.h"

using namespace shadestep;
using namespace shadestep::testing;
namespace fs = std::filesystem;

namespace {

const std::string kTemplate = source_path("examples/vary/rogers-surface.json");

// The one line of stderr and the status of `vary` over the template t (written as t.json).
CliResult vary_with(const TempDir& dir, const nlohmann::json& t, std::vector<std::string> extra = {"--count", "3"}) {
  std::vector<std::string> args{"vary", dir.write("t.json", t.dump()), "--out-dir", dir.file("out")};
  args.insert(args.end(), extra.begin(), extra.end());
  return run(args);
}

// vary's message for the template t, its folder left out ("t.json: …").
std::string error_of(const nlohmann::json& t, std::vector<std::string> extra = {"--count", "3"}) {
  TempDir dir;
  const CliResult r = vary_with(dir, t, extra);
  CHECK(r.status == 2);
  CHECK(!fs::exists(dir.file("out")));
  std::string err = r.err;
  const std::string prefix = dir.path.string() + "/";
  if (err.rfind(prefix, 0) == 0) err = err.substr(prefix.size());
  return err;
}

}  // namespace

TEST_CASE("vary writes the same bytes twice from one seed and roster", "[vary]") {
  TempDir dir;
  const std::string roster = source_path("examples/vary/roster.csv");
  REQUIRE(run({"vary", kTemplate, "--roster", roster, "--seed", "42", "--out-dir", dir.file("a")}).status == 0);
  REQUIRE(run({"vary", kTemplate, "--roster", roster, "--seed", "42", "--out-dir", dir.file("b")}).status == 0);
  REQUIRE(run({"vary", kTemplate, "--roster", roster, "--seed", "43", "--out-dir", dir.file("c")}).status == 0);
  int differ = 0;
  for (const char* s : {"ann", "bob", "carla", "dev"}) {
    const std::string name = std::string("rogers-surface-") + s + ".json";
    const std::string a = read(dir.file("a/" + name));
    REQUIRE(!a.empty());
    CHECK(a == read(dir.file("b/" + name)));
    differ += a != read(dir.file("c/" + name));
  }
  CHECK(differ > 0);  // another seed, other variants
  CHECK(std::distance(fs::directory_iterator(dir.file("a")), fs::directory_iterator()) == 4);
}

TEST_CASE("adding students to the roster changes no other student's variant", "[vary]") {
  TempDir dir;
  // The same names as the large roster's: a variant records its student's name too.
  const std::string small = dir.write("small.csv", "name,student\r\nAnn,ann\r\nB,bob\r\nC,carla\r\n");
  const std::string large = dir.write("large.csv", "name,student\nA,aaron\nAnn,ann\nB,bob\nX,bobby\nC,carla\nZ,zoe\n");
  REQUIRE(run({"vary", kTemplate, "--roster", small, "--out-dir", dir.file("a")}).status == 0);
  REQUIRE(run({"vary", kTemplate, "--roster", large, "--out-dir", dir.file("b")}).status == 0);
  for (const char* s : {"ann", "bob", "carla"}) {
    const std::string name = std::string("rogers-surface-") + s + ".json";
    CHECK(read(dir.file("a/" + name)) == read(dir.file("b/" + name)));
  }
  // Roster order does not matter either: the id and the seed alone decide.
  const std::string reversed = dir.write("reversed.csv", "name,student\nC,carla\nB,bob\nAnn,ann\n");
  REQUIRE(run({"vary", kTemplate, "--roster", reversed, "--out-dir", dir.file("c")}).status == 0);
  CHECK(read(dir.file("a/rogers-surface-ann.json")) == read(dir.file("c/rogers-surface-ann.json")));
}

TEST_CASE("every variant meets the template's conditions, solved on its own", "[vary]") {
  TempDir dir;
  REQUIRE(run({"vary", kTemplate, "--count", "40", "--seed", "5", "--out-dir", dir.file("v")}).status == 0);
  std::set<std::string> seen;
  for (int i = 1; i <= 40; ++i) {
    const std::string file = dir.file(fmt::format("v/rogers-surface-{:03}.json", i));
    const auto spec = nlohmann::json::parse(read(file));
    CHECK(spec["variant"] ==
          nlohmann::json({{"template", "rogers-surface.json"}, {"seed", 5}, {"student", fmt::format("{:03}", i)}}));
    CHECK(!spec.contains("vary"));
    CHECK(!spec.contains("require"));
    // On the grids the generators give.
    const double kd = spec["material"]["kd"], ks = spec["material"]["ks"];
    CHECK(kd >= 0.1 - 1e-12);
    CHECK(kd <= 0.5 + 1e-12);
    CHECK(std::fabs(kd * 20 - std::round(kd * 20)) < 1e-9);
    CHECK(std::fabs(ks * 10 - std::round(ks * 10)) < 1e-9);
    CHECK(spec["material"]["n"].is_number_integer());
    CHECK(spec["lights"][0]["intensity"].is_number_integer());
    // Solved independently of vary, through the JSON output.
    const CliResult solved = run({"solve", file, "--format", "json"});
    REQUIRE(solved.status == 0);
    std::map<std::string, double> steps;
    const auto derivation = nlohmann::json::parse(solved.out);
    for (const auto& s : derivation["steps"]) {
      if (s["value"].is_number()) steps[s["id"].get<std::string>()] = s["value"].get<double>();
    }
    REQUIRE(steps.count("flat.NdotL_P"));
    REQUIRE(steps.count("phong.NdotL_P"));
    REQUIRE(steps.count("phong.RdotV_P"));
    CHECK(steps["flat.NdotL_P"] > 0.2);
    CHECK(steps["phong.NdotL_P"] > 0.2);
    CHECK(steps["phong.RdotV_P"] > 0.1);
    // Never two alike: the varied values differ from every other variant's.
    CHECK(seen.insert(nlohmann::json{spec["lights"], spec["viewer"], spec["material"]}.dump()).second);
  }
}

TEST_CASE("variants are distinct even where the grid is small", "[vary]") {
  // Three values of the ambient for three students: each gets another, whatever the draws.
  nlohmann::json t = simple_problem();
  t["vary"] = nlohmann::json::parse(R"({"/ambient": {"choose": [1, 2, 3]}})");
  TempDir dir;
  REQUIRE(vary_with(dir, t).status == 0);
  std::set<double> ambients;
  for (const char* n : {"001", "002", "003"}) {
    ambients.insert(
        nlohmann::json::parse(read(dir.file(std::string("out/t-") + n + ".json")))["ambient"].get<double>());
  }
  CHECK(ambients == std::set<double>{1, 2, 3});
  // Four students cannot have three values between them.
  CHECK(error_of(t, {"--count", "4"}) ==
        "t.json: /vary: the generators give at most 3 different variants, fewer than the 4 students\n");
}

TEST_CASE("a range's lo and step have at most 9 decimal places, and no draw passes hi", "[vary]") {
  auto with = [](const char* vary) {
    nlohmann::json t = simple_problem();
    t["vary"] = nlohmann::json::parse(vary);
    return error_of(t);
  };
  // Rounded to 9 places, lo = 0.5000000004 would give 0.5, below lo.
  CHECK(with(R"({"/ambient": {"range": [0.5000000004, 0.6], "step": 0.1}})") ==
        "t.json: /vary/~1ambient/range/0: expected a number of at most 9 decimal places, got 0.5000000004\n");
  CHECK(with(R"({"/ambient": {"range": [0.5, 0.6], "step": 0.0000000015}})") ==
        "t.json: /vary/~1ambient/step: expected a number of at most 9 decimal places, got 1.5e-09\n");
  // 9 places are fine; a hi just short of 0.3 takes 0, 0.1 and 0.2 only (0.3 > hi).
  nlohmann::json t = simple_problem();
  t["vary"] = nlohmann::json::parse(R"({"/ambient": {"range": [0.000000001, 1], "step": 0.5}})");
  TempDir nine;
  CHECK(vary_with(nine, t, {"--count", "2"}).status == 0);
  t["vary"] = nlohmann::json::parse(R"({"/ambient": {"range": [0, 0.2999999999999], "step": 0.1}})");
  TempDir dir;
  REQUIRE(vary_with(dir, t).status == 0);
  std::set<double> ambients;
  for (const char* n : {"001", "002", "003"}) {
    ambients.insert(
        nlohmann::json::parse(read(dir.file(std::string("out/t-") + n + ".json")))["ambient"].get<double>());
  }
  CHECK(ambients == std::set<double>{0, 0.1, 0.2});
  CHECK(error_of(t, {"--count", "4"}) ==
        "t.json: /vary: the generators give at most 3 different variants, fewer than the 4 students\n");
}

TEST_CASE("vary says which condition failed and how often", "[vary]") {
  nlohmann::json t = simple_problem();
  t["vary"] = nlohmann::json::parse(R"({"/ambient": {"range": [0.5, 2], "step": 0.25}})");
  // N·L is 1 in every variant, and I_P = 0.1 I_a + 9 lies in 9.05 … 9.2.
  t["require"] = {"flat.NdotL_P < 1", "flat > 9.1", "flat.I_P >= 9"};
  TempDir dir;
  const CliResult r = vary_with(dir, t, {"--count", "1"});
  CHECK(r.status == 2);
  const std::string file = dir.file("t.json");
  // 001's draws: ambient 0.5 … 1 give I_P ≤ 9.1, so the second condition fails too, on
  // some of the 1000 tries; the first fails on all of them.
  REQUIRE(r.err.rfind(file + ": /require/0: no variant for student \"001\" in 1000 tries: \"flat.NdotL_P < 1\" failed "
                             "1000 times, \"flat > 9.1\" failed ",
                      0) == 0);
  CHECK(r.err.find("\"flat.I_P >= 9\"") == std::string::npos);  // it never failed
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(!fs::exists(dir.file("out")));
}

TEST_CASE("bad templates get one line naming the pointer", "[vary]") {
  auto with = [](const char* vary, const char* require = nullptr) {
    nlohmann::json t = simple_problem();
    t["vary"] = nlohmann::json::parse(vary);
    if (require) t["require"] = nlohmann::json::parse(require);
    return error_of(t);
  };
  CHECK(with(R"({"/material/kdd": {"range": [0, 1], "step": 0.1}})") ==
        "t.json: /vary/~1material~1kdd: the template has no value at \"/material/kdd\"\n");
  CHECK(with(R"({"material/kd": {"int": [0, 1]}})") ==
        "t.json: /vary/material~1kd: \"material/kd\" is not a JSON pointer (\"/material/kd\")\n");
  CHECK(with(R"({"/title": {"range": [0, 1], "step": 0.1}})") ==
        "t.json: /vary/~1title: a range replaces a number, and /title in the template is \"One polygon\"\n");
  CHECK(with(R"({"/viewer": {"int": [0, 1]}})") ==
        "t.json: /vary/~1viewer: an int replaces a number, and /viewer in the template is [0, 0, 1]\n");
  CHECK(with(R"({"/ambient": {"range": [2, 1], "step": 0.1}})") == "t.json: /vary/~1ambient/range: lo > hi (2 > 1)\n");
  CHECK(with(R"({"/ambient": {"int": [3, 1]}})") == "t.json: /vary/~1ambient/int: lo > hi (3 > 1)\n");
  CHECK(with(R"({"/ambient": {"int": [1, 2.5]}})") ==
        "t.json: /vary/~1ambient/int/1: expected a whole number, got 2.5\n");
  CHECK(with(R"({"/ambient": {"range": [1, 2], "step": 0}})") ==
        "t.json: /vary/~1ambient/step: expected a step > 0, got 0\n");
  CHECK(with(R"({"/ambient": {"range": [1, 2], "step": -0.5}})") ==
        "t.json: /vary/~1ambient/step: expected a step > 0, got -0.5\n");
  CHECK(with(R"({"/ambient": {"range": [1, 2]}})") ==
        "t.json: /vary/~1ambient: a range needs a \"step\": its values are lo, lo + step, … up to hi\n");
  CHECK(
      with(R"({"/ambient": {"uniform": [1, 2]}})") ==
      "t.json: /vary/~1ambient/uniform: unknown generator \"uniform\"; expected \"range\" (with \"step\"), \"int\" or "
      "\"choose\"\n");
  CHECK(
      with(R"({"/ambient": {"chose": [1, 2]}})") ==
      "t.json: /vary/~1ambient/chose: unknown generator \"chose\" (did you mean \"choose\"?); expected \"range\" (with "
      "\"step\"), \"int\" or \"choose\"\n");
  CHECK(with(R"({"/ambient": {"choose": []}})") ==
        "t.json: /vary/~1ambient/choose: expected an array of at least one value, got []\n");
  CHECK(with(R"({"/ambient": {"int": [1, 2], "choose": [1]}})") ==
        "t.json: /vary/~1ambient: a generator needs exactly one of \"range\", \"int\" or \"choose\"\n");
  CHECK(with(R"({"/lights/0": {"choose": [{"direction": [0, 0, 1], "intensity": 1}]},
                 "/lights/0/intensity": {"int": [1, 2]}})") ==
        "t.json: /vary/~1lights~10~1intensity: \"/lights/0\" and \"/lights/0/intensity\" overlap; vary one or the "
        "other\n");
  CHECK(with(R"({})") == "t.json: /vary: expected an object of generators by JSON pointer, got an object\n");
  const char* ok = R"({"/ambient": {"int": [1, 5]}})";
  CHECK(with(ok, R"(["flat.NdotL_P >> 0.2"])") ==
        "t.json: /require/0: expected \"STEP OP NUMBER\" with OP one of <, <=, >, >= (\"flat.NdotL_P > 0.2\"), got "
        "\"flat.NdotL_P >> 0.2\"\n");
  CHECK(with(ok, R"(["flat.NdotL_P = 0.2"])").find("t.json: /require/0: expected \"STEP OP NUMBER\"") == 0);
  CHECK(with(ok, R"(["flat.NdotL_P > 0x1"])").find("t.json: /require/0: expected \"STEP OP NUMBER\"") == 0);
  CHECK(with(ok, R"(["> 0.2"])").find("t.json: /require/0: expected \"STEP OP NUMBER\"") == 0);
  CHECK(with(ok, R"(["flat.NdotL_P > 0.2", "flat.NdotL_Q > 0.2"])") ==
        "t.json: /require/1: there is no step \"flat.NdotL_Q\" (did you mean \"flat.NdotL_P\"?)\n");
  CHECK(with(ok, R"(["flat.N_P > 0"])") ==
        "t.json: /require/0: \"flat.N_P\" is a vector; a condition compares a number (or each channel of a colour)\n");
  CHECK(with(ok, R"("flat > 1")") ==
        "t.json: /require: expected an array of conditions such as \"flat.NdotL_P > 0.2\", got \"flat > 1\"\n");
  // The template itself must be a valid problem, and carries no "variant".
  nlohmann::json t = simple_problem();
  t["vary"] = nlohmann::json::parse(ok);
  t["material"]["kd"] = -1;
  CHECK(error_of(t) == "t.json: /material/kd: expected a number ≥ 0 or a colour [r, g, b] of numbers ≥ 0, got -1\n");
  t = simple_problem();
  CHECK(error_of(t) == "t.json: a template needs a \"vary\" object of generators by JSON pointer\n");
  t["vary"] = nlohmann::json::parse(ok);
  t["variant"] = {{"template", "x.json"}, {"seed", 1}, {"student", "ann"}};
  CHECK(error_of(t) == "t.json: /variant: a variant records where it came from; a template has no \"variant\"\n");
}

TEST_CASE("a generator whose every draw is no valid problem says why", "[vary]") {
  nlohmann::json t = simple_problem();
  t["vary"] = nlohmann::json::parse(R"({"/material/kd": {"range": [-1, -1], "step": 0.5}})");
  CHECK(error_of(t, {"--count", "1"}) ==
        "t.json: /vary: no variant for student \"001\" in 1000 tries: 1000 gave no valid problem (the first: "
        "/material/kd: expected a number ≥ 0 or a colour [r, g, b] of numbers ≥ 0, got -1)\n");
}

TEST_CASE("bad rosters get one line naming the line", "[vary]") {
  auto roster_error = [](const std::string& csv) {
    nlohmann::json t = simple_problem();
    t["vary"] = nlohmann::json::parse(R"({"/ambient": {"range": [0, 100], "step": 0.5}})");
    TempDir dir;
    const std::string roster = dir.write("roster.csv", csv);
    const CliResult r = vary_with(dir, t, {"--roster", roster});
    CHECK(r.status == 2);
    CHECK(!fs::exists(dir.file("out")));
    return r.err.substr(r.err.find("roster.csv"));
  };
  CHECK(roster_error("name,id\nAnn,ann\n") ==
        "roster.csv: line 1: the header has no column of student ids: expected one of \"student\", \"username\", "
        "\"idnumber\", \"ID number\", \"email\" or \"Email address\", or --id-column NAME\n");
  CHECK(roster_error("") == "roster.csv: the roster is empty; expected a header with a column of student ids\n");
  CHECK(roster_error("student\n") == "roster.csv: the roster lists no student\n");
  CHECK(roster_error("student\nann\nbob\nann\n") ==
        "roster.csv: line 4: student \"ann\" is listed twice (first on line 2)\n");
  CHECK(roster_error("student\nAnn\nann\n") ==
        "roster.csv: line 3: student \"ann\" and \"Ann\" on line 2 differ only in case, and would name one file where "
        "case is ignored\n");
  // An id that is no safe file name is made one (roster_test.cpp); two that become one are refused.
  CHECK(roster_error("student\n../etc\n_._etc\n") ==
        "roster.csv: line 3: student \"_._etc\" and \"../etc\" on line 2 would both be \"_._etc\" in a file name\n");
  CHECK(roster_error("name,student\n\"Lee, Ann\",\n") ==
        "roster.csv: line 2: no student id in the \"student\" column\n");
  CHECK(roster_error("student\n\"ann\n") == "roster.csv: line 2: a quoted field is never closed\n");
  CHECK(roster_error("student\n\"ann\"x\n") ==
        "roster.csv: line 2: text after a closing quote; a quote inside a quoted field is written \"\"\n");
  CHECK(roster_error("student\nan\"n\n") == "roster.csv: line 2: a quote inside an unquoted field\n");
}

TEST_CASE("the roster is read by RFC 4180", "[vary]") {
  const auto records =
      parse_csv("\xEF\xBB\xBFname,student\r\n\"Lee, Ann\",ann\r\n\"Rao,\r\n \"\"Dev\"\"\",dev\n\nx,\"\"\n", "r.csv");
  REQUIRE(records.size() == 4);
  CHECK(records[0].fields == std::vector<std::string>{"name", "student"});
  CHECK(records[1].fields == std::vector<std::string>{"Lee, Ann", "ann"});
  CHECK(records[2].line == 3);
  CHECK(records[2].fields == std::vector<std::string>{"Rao,\r\n \"Dev\"", "dev"});
  CHECK(records[3].line == 6);  // the blank line 5 is skipped
  CHECK(records[3].fields == std::vector<std::string>{"x", ""});
  TempDir dir;
  const std::vector<Student> students =
      read_roster(dir.write("r.csv", "name,student\n\"Lee, Ann\",ann\n\"Rao, Dev\",dev"));
  REQUIRE(students.size() == 2);
  CHECK(students[0].id == "ann");
  CHECK(students[0].name == "Lee, Ann");
  CHECK(students[1].id == "dev");
}

TEST_CASE("a student's seed is FNV-1a of the id mixed with the seed by SplitMix64", "[vary]") {
  // FNV-1a of "" is its offset basis 0xcbf29ce484222325, of "a" 0xaf63dc4c8601ec8c (the
  // published test vectors); SplitMix64 of 0 is 0xe220a8397b1dcdaf (its reference code's
  // first output from state 0).
  const uint64_t s0 = 0xe220a8397b1dcdafULL;
  auto splitmix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  REQUIRE(splitmix(0) == s0);
  CHECK(student_seed(0, "") == splitmix(s0 ^ 0xcbf29ce484222325ULL));
  CHECK(student_seed(0, "a") == splitmix(s0 ^ 0xaf63dc4c8601ec8cULL));
  CHECK(student_seed(1, "a") != student_seed(0, "a"));
}

TEST_CASE("a problem file may record the variant it is", "[vary][spec]") {
  nlohmann::json j = simple_problem();
  j["variant"] = {{"template", "rogers-surface.json"}, {"seed", 7}, {"student", "ann"}};
  const Problem p = parse(j);
  REQUIRE(p.variant);
  CHECK(p.variant->template_name == "rogers-surface.json");
  CHECK(p.variant->seed == 7);
  CHECK(p.variant->student == "ann");
  j["variant"]["seed"] = -1;
  CHECK(parse_error(j) == "t.json: /variant/seed: expected a whole number ≥ 0, got -1");
  j["variant"]["seed"] = 1;
  j["variant"]["student"] = 3;
  CHECK(parse_error(j) == "t.json: /variant/student: expected a string, got 3");
  j["variant"] = {{"template", "x"}, {"seed", 1}, {"student", "a"}, {"pupil", "a"}};
  CHECK(parse_error(j).rfind("t.json: /variant/pupil: unknown key \"pupil\"", 0) == 0);
  j["variant"] = {{"template", "x"}, {"student", "a"}};
  CHECK(parse_error(j) == "t.json: /variant: missing required key \"seed\"");
}

TEST_CASE("vary needs --count or --roster, not both", "[vary][cli]") {
  TempDir dir;
  CHECK(run({"vary", kTemplate, "--out-dir", dir.file("o")}).err ==
        "shadestep: vary needs --count N or --roster roster.csv\n");
  const CliResult both = run({"vary", kTemplate, "--count", "2", "--roster", "r.csv", "--out-dir", dir.file("o")});
  CHECK(both.status == 2);
  CHECK(both.err.find("excludes") != std::string::npos);
}

TEST_CASE("check --variants refuses a folder that is not one vary wrote", "[vary][check]") {
  TempDir dir;
  const std::string sub = dir.write("s.json", R"({"student": "001", "answers": {"flat": 1}})");
  const std::string grades = dir.file("g.csv");
  CHECK(run({"check", "--variants", dir.file("none"), sub, "--gradebook", grades}).err ==
        dir.file("none") + ": --variants needs the folder `shadestep vary` wrote\n");
  CHECK(run({"check", "--variants", dir.file("none"), sub, sub}).err ==
        "shadestep: --variants marks a class: give --gradebook FILE to write the marks to\n");
  CHECK(run({"check", "--variants", dir.file("none"), sub}).err ==
        dir.file("none") + ": --variants needs the folder `shadestep vary` wrote\n");
  REQUIRE(run({"vary", kTemplate, "--count", "2", "--out-dir", dir.file("v")}).status == 0);
  fs::copy_file(dir.file("v/rogers-surface-001.json"), dir.file("v/copy.json"));
  const CliResult twice = run({"check", "--variants", dir.file("v"), sub, "--gradebook", grades});
  CHECK(twice.status == 2);
  CHECK(twice.err == dir.file("v/rogers-surface-001.json") +
                         ": /variant/student: student \"001\" has a variant of \"rogers-surface\" in " +
                         dir.file("v/copy.json") + " too\n");
  fs::remove(dir.file("v/copy.json"));
  fs::copy_file(source_path("problems/rogers-surface.json"), dir.file("v/rogers-surface.json"));
  CHECK(run({"check", "--variants", dir.file("v"), sub, "--gradebook", grades}).err ==
        dir.file("v/rogers-surface.json") + ": not a variant: it has no \"variant\" object\n");
  CHECK(!fs::exists(grades));
}

TEST_CASE("check --variants marks the others when one submission has no variant", "[vary][check]") {
  TempDir dir;
  REQUIRE(run({"vary", kTemplate, "--count", "2", "--out-dir", dir.file("v")}).status == 0);
  // 001's own results, worked by hand from its file would need its draws; its key's JSON
  // is enough to hand in a submission that must score 3 of 3 (the reference test,
  // vary.end-to-end, checks the values themselves).
  const auto key = nlohmann::json::parse(run({"solve", dir.file("v/rogers-surface-001.json"), "--format", "json"}).out);
  nlohmann::json answers = key["results"];
  const std::string good = dir.write("good.json", nlohmann::json{{"student", "001"}, {"answers", answers}}.dump());
  const std::string nobody = dir.write("nobody.json", nlohmann::json{{"answers", answers}}.dump());
  const std::string stranger =
      dir.write("stranger.json", nlohmann::json{{"student", "999"}, {"answers", answers}}.dump());
  const CliResult r =
      run({"check", "--variants", dir.file("v"), good, nobody, stranger, "--gradebook", dir.file("g.csv")});
  CHECK(r.status == 1);
  CHECK(r.out == "001: 3 of 3\n" + nobody +
                     ": not marked: names no \"student\", so it has no variant to be marked against\n" + stranger +
                     ": not marked: student \"999\" has no variant in " + dir.file("v") + "\n");
  const std::string csv = read(dir.file("g.csv"));
  CHECK(csv.rfind("student,file,score,max,repeated_mistake,flat.I_P,gouraud.I_P,phong.I_P,error\n001," + good +
                      ",3,3,once,correct,correct,correct,\n",
                  0) == 0);
  CHECK(csv.find(stranger + "," + stranger + ",,,once,,,,\"" + stranger +
                 ": /student: student \"\"999\"\" has no variant in ") != std::string::npos);
}

TEST_CASE("check --variants keeps the markers of a few variants, not of the whole class", "[vary][check]") {
  // 20 variants, each student's file marked in turn, then 001's second file: a gradebook that
  // kept every variant's marker would hold 20 at once.
  TempDir dir;
  REQUIRE(run({"vary", kTemplate, "--count", "20", "--out-dir", dir.file("v")}).status == 0);
  std::vector<std::string> files;
  for (int i = 1; i <= 20; ++i) {
    files.push_back(dir.write(fmt::format("s{:02}.json", i),
                              fmt::format(R"({{"student": "{:03}", "answers": {{"flat": 1}}}})", i)));
  }
  files.push_back(dir.write("s21.json", R"({"student": "001", "answers": {"flat": 1}})"));
  using Tally = LiveTally<Marker>;
  const long before = Tally::live();
  Tally::reset_peak();
  std::vector<std::string> args{"check", "--variants", dir.file("v")};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), {"--gradebook", dir.file("g.csv")});
  const CliResult r = run(args);
  CHECK(r.status == 1);
  CHECK(Tally::live() == before);
  CHECK(Tally::peak() - before >= 8);
  CHECK(Tally::peak() - before <= 9);  // the 8 kept, and the one being made
  std::string expected;
  for (int i = 1; i <= 21; ++i) expected += fmt::format("{:03}: 0 of 3\n", i == 21 ? 1 : i);
  CHECK(r.out == expected);
  const std::string csv = read(dir.file("g.csv"));
  CHECK(csv.find("\n001," + files[20] + ",0,3,once,incorrect,missing,missing,\n") != std::string::npos);
}
