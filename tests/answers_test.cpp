// `shadestep check` as a marker runs it: hostile answer files, exit statuses, the
// gradebook with one broken submission, and the notes' own numbers.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "check/checker.h"
#include "cli/cli.h"
#include "test_support.h"

namespace fs = std::filesystem;
using shadestep::testing::read;

namespace {

using shadestep::testing::kRogers;

using shadestep::testing::CliResult;

// `shadestep check ARGS…`.
CliResult run_check(std::vector<std::string> args) {
  args.insert(args.begin(), "check");
  return shadestep::testing::run(args);
}

}  // namespace

TEST_CASE("Hostile answer files get one clear line and status 2", "[answers]") {
  shadestep::testing::TempDir dir;
  auto error_for = [&](const std::string& content) {
    const std::string file = dir.write("a.json", content);
    const CliResult r = run_check({kRogers, file});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    const std::string prefix = file + ": ";
    REQUIRE(r.err.rfind(prefix, 0) == 0);
    return r.err.substr(prefix.size());
  };
  CHECK(error_for("marks: 4.2") == "line 1, column 1: invalid JSON: value - invalid literal; last read: 'm'\n");
  CHECK(error_for("") == "the file is empty; expected a JSON object\n");
  CHECK(error_for("[1, 2]") == "expected an object, got [1, 2]\n");
  CHECK(error_for(R"({"answer": {}})") == "/answer: unknown key \"answer\" (did you mean \"answers\"?)\n");
  CHECK(error_for(R"({"answers": [4.2]})") == "/answers: expected an object of answers by step id, got [4.2]\n");
  CHECK(error_for(R"({"answers": {"flat": "4.2"}})") == "/answers/flat: expected a number, got \"4.2\"\n");
  CHECK(error_for(R"({"answers": {"flat": [1, 2, 3]}})") == "/answers/flat: expected a number, got [1, 2, 3]\n");
  CHECK(error_for(R"({"answers": {"flat.N_P": [0.1, 0.2]}})") ==
        "/answers/flat.N_P: expected 3 numbers, got [0.1, 0.2]\n");
  CHECK(error_for(R"({"student": 7, "answers": {}})") == "/student: expected a string, got 7\n");
  CHECK(error_for(R"({"answers": {"flat": 3.86, "flat.I_P": 3.86}})") ==
        "/answers/flat.I_P: \"flat\" and \"flat.I_P\" are the same step; give it once\n");
  CHECK(error_for(std::string(100, '[') + std::string(100, ']')) == "JSON nested deeper than 64 levels\n");
}

TEST_CASE("More than 100,000 answer ids are refused without marking them", "[answers][limits]") {
  shadestep::testing::TempDir dir;
  auto answers = [](int n) {
    std::string big = R"({"answers": {)";
    for (int i = 0; i < n; ++i) big += (i ? "," : "") + ("\"x" + std::to_string(i) + "\": 1");
    return big + "}}";
  };
  const std::string file = dir.write("big.json", answers(500000));  // 6.4 MB: under the input limit
  const CliResult r = run_check({kRogers, file});
  CHECK(r.status == 2);
  CHECK(r.err == file + ": /answers: 500000 answers; at most 100000 are read, and this derivation has 39 steps\n");
  // 100,000 are read: each an unknown step, reported, and the run fails on the missing ones.
  const CliResult at_limit = run_check({kRogers, dir.write("limit.json", answers(100000)), "--format", "json"});
  CHECK(shadestep::testing::without_notes(at_limit.err) == "");
  CHECK(at_limit.status == 1);
  CHECK(nlohmann::json::parse(at_limit.out)["verdicts"].size() == 100000 + 3);
  CHECK(run_check({kRogers, dir.write("over.json", answers(100001))}).err ==
        dir.path.string() +
            "/over.json: /answers: 100001 answers; at most 100000 are read, and this derivation has 39 steps\n");
}

TEST_CASE("Ids that are no step are reported, not counted, and do not fail the run", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file =
      dir.write("a.json", R"({"answers": {"flat": 3.86, "gouraud": 4.47, "phong": 4.49, "nonsense": [1]}})");
  const CliResult r = run_check({kRogers, file, "--format", "json"});
  CHECK(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "shadestep-check/1");
  CHECK(j["score"] == 3);
  CHECK(j["max"] == 3);
  CHECK(j["verdicts"][3]["id"] == "nonsense");
  CHECK(j["verdicts"][3]["status"] == "unknown-step");
  CHECK(j["verdicts"][3]["given"] == nlohmann::json::array({1}));
}

TEST_CASE("Status 1 when a required step is wrong, 2 for a bad tolerance", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file = dir.write("a.json", R"({"answers": {"flat": 3.86, "gouraud": 4.60, "phong": 4.49}})");
  CHECK(run_check({kRogers, file}).status == 1);
  CHECK(run_check({kRogers, file, "--tolerance", "abs:0.2"}).status == 0);
  const CliResult bad = run_check({kRogers, file, "--tolerance", "abs"});
  CHECK(bad.status == 2);
  CHECK(bad.err == "shadestep: --tolerance: abs: expected a number ≥ 0, got \"\"\n");
  const CliResult two = run_check({kRogers, file, file});
  CHECK(two.status == 2);
  CHECK(two.err == "shadestep: several answer files need --gradebook FILE to write the marks to\n");
}

TEST_CASE("Misused options and a bad --tolerance are the command line's, named before any file", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file = dir.write("a.json", R"({"answers": {"flat": 3.86}})");
  const std::string missing = (dir.path / "no-such-problem.json").string();
  const CliResult hex = run_check({missing, file, "--tolerance", "abs:0x10"});
  CHECK(hex.status == 2);
  CHECK(hex.err == "shadestep: --tolerance: abs: expected a number ≥ 0, got \"0x10\"\n");
  CHECK(run_check({kRogers, file, "--tolerance", "abs: 1"}).err ==
        "shadestep: --tolerance: abs: expected a number ≥ 0, got \" 1\"\n");
  CHECK(run_check({kRogers, file, "--tolerance", "\x1b[31m"}).err ==
        "shadestep: --tolerance: expected abs:A, rel:R, sigfigs:S, decimals:K or rounding:K, got \"\\x1B[31m\"\n");
  const CliResult o =
      run_check({kRogers, file, "--gradebook", (dir.path / "g.csv").string(), "-o", (dir.path / "r.md").string()});
  CHECK(o.status == 2);
  CHECK(o.err == "shadestep: -o writes one report; with --gradebook the marks go to the CSV\n");
  CHECK_FALSE(fs::exists(dir.path / "g.csv"));
  CHECK(run_check({kRogers, file, "--format", "csv"}).err ==
        "shadestep: --format: expected \"md\", \"json\", \"tex\" or \"pdf\", got \"csv\"\nRun 'shadestep --help' for "
        "usage.\n");
  CHECK(run_check({missing, file}).err == missing + ": cannot open the file\n");  // a real file problem names the file
}

TEST_CASE("An answer key from the file is quoted with its escapes", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file = dir.write("a.json", R"({"answers": {"flat": 3.86, "flat.I_P": 3.86}})");
  const CliResult r = run_check({kRogers, file});
  CHECK(r.err == file + ": /answers/flat.I_P: \"flat\" and \"flat.I_P\" are the same step; give it once\n");
  const std::string twice = dir.write("b.json", "{\"answers\": {\"x\\u001b\": 1, \"x\\u001b\": 2}}");
  CHECK(run_check({kRogers, twice}).err == twice + ": /answers/x\\x1B: the key \"x\\x1B\" is given twice\n");
}

TEST_CASE("A student's name cannot forge a line of the gradebook's summary", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file = dir.write("a.json", R"({"student": "eve\nalice: 3 of 3", "answers": {}})");
  const CliResult r = run_check({kRogers, file, "--gradebook", (dir.path / "g.csv").string()});
  CHECK(r.status == 1);
  CHECK(r.out == "eve\\nalice: 3 of 3: 0 of 3\n");
}

TEST_CASE("The gradebook marks every submission and gives a broken one a row that says why", "[answers]") {
  shadestep::testing::TempDir dir;
  const fs::path subs = dir.path / "subs";
  fs::create_directories(subs);
  std::ofstream(subs / "alice.json")
      << R"({"student": "alice", "answers": {"flat": 3.86, "gouraud": 4.47, "phong": 4.49}})";
  std::ofstream(subs / "bob.json") << R"({"student": "bob", "answers": {"flat": 3.86, "gouraud": 4.60}})";
  std::ofstream(subs / "broken.json") << R"({"answers": {"flat": })";
  std::ofstream(subs / "notes.txt") << "not a submission";
  const std::string csv = (dir.path / "grades.csv").string();
  const CliResult r = run_check({kRogers, subs.string(), "--gradebook", csv});
  CHECK(r.status == 1);
  const std::string s = subs.string();
  CHECK(
      read(csv) ==
      "student,file,score,max,repeated_mistake,flat.I_P,gouraud.I_P,phong.I_P,error\n"
      "alice," +
          s +
          "/alice.json,3,3,once,correct,correct,correct,\n"
          "bob," +
          s + "/bob.json,1,3,once,correct,incorrect,missing,\n" + s + "/broken.json," + s +
          "/broken.json,,,once,,,,\"" + s +
          "/broken.json: line 1, column 22: invalid JSON: value - unexpected '}'; expected '[', '{', or a literal\"\n");
  CHECK(r.out == "alice: 3 of 3\nbob: 1 of 3\n" + s +
                     "/broken.json: not marked: line 1, column 22: invalid JSON: "
                     "value - unexpected '}'; expected '[', '{', or a literal\n");
}

TEST_CASE("A gradebook holds one submission's verdicts at a time, however large the class", "[answers]") {
  // Each submission has 5 verdicts (flat right, I_A rounded, gouraud wrong, phong missing, an
  // unknown id); a gradebook that kept its reports until the end would hold 1,500 at once.
  shadestep::testing::TempDir dir;
  const fs::path subs = dir.path / "subs";
  fs::create_directories(subs);
  for (int i = 0; i < 300; ++i) {
    std::ofstream(subs / fmt::format("s{:03}.json", i)) << fmt::format(
        R"({{"student": "s{:03}", "answers": {{"flat": 3.86, "gouraud.I_A": 4.2, "gouraud": 4.60, "phonq": 1}}}})", i);
  }
  using Tally = shadestep::LiveTally<shadestep::Verdict>;
  const long before = Tally::live();
  Tally::reset_peak();
  const std::string csv = (dir.path / "grades.csv").string();
  const CliResult r = run_check({kRogers, subs.string(), "--gradebook", csv});
  CHECK(r.status == 1);
  CHECK(Tally::live() == before);
  CHECK(Tally::peak() - before >= 5);   // a submission's own verdicts were counted
  CHECK(Tally::peak() - before <= 16);  // and no more than a vector of them growing
  const std::string grades = read(csv);
  CHECK(std::count(grades.begin(), grades.end(), '\n') == 301);
  CHECK(grades.find("\ns299," + subs.string() + "/s299.json,1,3,once,correct,incorrect,missing,\n") !=
        std::string::npos);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 300);
}

TEST_CASE("Any finite number is a student's answer to mark, however large or small", "[answers]") {
  // Not an attack on the marker: 1e300 and 1e-300 are wrong answers, marked as such.
  shadestep::testing::TempDir dir;
  const CliResult r =
      run_check({kRogers, dir.write("a.json", R"({"answers": {"flat": 1e300, "gouraud.I_A": 1e-300, "phong": 4.49}})"),
                 "--format", "json"});
  CHECK(r.status == 1);
  const nlohmann::json report = nlohmann::json::parse(r.out);
  CHECK(report["verdicts"][0]["status"] == "incorrect");
  CHECK(report["verdicts"][0]["given"] == 1e300);
  CHECK(report["verdicts"][1]["status"] == "incorrect");
  CHECK(report["verdicts"][1]["given"] == 1e-300);
  CHECK(report["verdicts"][2]["status"] == "correct");  // phong.I_P
}

TEST_CASE("A spreadsheet formula in a student's name is kept as text", "[answers]") {
  shadestep::testing::TempDir dir;
  const std::string file = dir.write("a.json", R"J({"student": "=HYPERLINK(\"x\",\"y\")", "answers": {}})J");
  const std::string csv = (dir.path / "grades.csv").string();
  CHECK(run_check({kRogers, file, "--gradebook", csv}).status == 1);
  CHECK(read(csv).find("\n\"'=HYPERLINK(\"\"x\"\",\"\"y\"\")\",") != std::string::npos);
}

TEST_CASE("A formula after a leading tab or carriage return in a student's name is kept as text", "[answers]") {
  // OWASP's CSV injection rules: a spreadsheet skips a leading tab or CR and runs what follows.
  shadestep::testing::TempDir dir;
  const std::string csv = (dir.path / "grades.csv").string();
  const std::string tab = dir.write("tab.json", R"J({"student": "\t=1+1", "answers": {}})J");
  CHECK(run_check({kRogers, tab, "--gradebook", csv}).status == 1);
  CHECK(read(csv).find("\n'\t=1+1," + tab + ",0,3,") != std::string::npos);
  const std::string cr = dir.write("cr.json", R"J({"student": "\r@SUM(A1)", "answers": {}})J");
  CHECK(run_check({kRogers, cr, "--gradebook", csv}).status == 1);
  CHECK(read(csv).find("\n\"'\r@SUM(A1)\"," + cr + ",0,3,") != std::string::npos);
}

// Issue 28: a report shows a student's value as typed. typed_text keeps a number's text in
// one plain form (the sign, digits, point and exponent as written, "+" dropped, "E" made
// "e"), and an answers file in JSON keeps each answer's text through parse_json_text.
TEST_CASE("a number's text as typed is kept, in one plain form", "[answers]") {
  CHECK(typed_text("86.00") == "86.00");
  CHECK(typed_text("-4.470") == "-4.470");
  CHECK(typed_text("+1.50E+03") == "1.50e03");  // the exponent's digits as typed
  CHECK(typed_text("1e-3") == "1e-3");
  CHECK(typed_text(".5") == ".5");
  CHECK(typed_text("4,47").empty());
  CHECK(typed_text("n/a").empty());
  CHECK(typed_text("1e").empty());
  CHECK(typed_text(std::string(33, '1')).empty());  // too long to show: the value is shown
  const Derivation key = solve(load("rogers-surface.json"));
  JsonNumberTexts texts;
  const nlohmann::json document = parse_json_text(
      R"({"answers": {"gouraud.I_A": 4.250, "flat": 4, "phong.Nhat_P": [-0.140, 0.24E0, 1e-0]}})", "a.json", &texts);
  REQUIRE(texts.find(document["answers"]["gouraud.I_A"]));
  CHECK(*texts.find(document["answers"]["gouraud.I_A"]) == "4.250");
  REQUIRE(texts.find(document["answers"]["phong.Nhat_P"], 1));
  CHECK(*texts.find(document["answers"]["phong.Nhat_P"], 1) == "0.24E0");
  CHECK_FALSE(texts.find(document["answers"]["flat"]));  // a whole number: its value reads back as written
  // An array in an array can move as the outer one grows: its numbers keep no text.
  JsonNumberTexts nested;
  const nlohmann::json deep = parse_json_text(R"([[1.50, 2.50], [3.50]])", "n.json", &nested);
  CHECK_FALSE(nested.find(deep[0], 0));
  const Submission s = parse_submission(document, "a.json", key, "P", &texts);
  // Each as typed: its places, and its text where they would not print it back.
  const auto as_typed = [&s](const std::string& id) {
    const Typed* t = typed_of(s.typed, id);
    std::vector<std::string> out;
    const auto& answer = std::find_if(s.answers.begin(), s.answers.end(), [&](const auto& a) { return a.first == id; });
    for (int c = 0; t && c < answer->second.size(); ++c) out.push_back(t->text(answer->second, c));
    return out;
  };
  CHECK(as_typed("gouraud.I_A") == std::vector<std::string>{"4.250"});
  CHECK(typed_of(s.typed, "gouraud.I_A")->texts.empty());        // 4.25 at 3 places prints it back
  CHECK(as_typed("flat.I_P") == std::vector<std::string>{"4"});  // a whole number reads back as written
  CHECK(as_typed("phong.Nhat_P") == std::vector<std::string>{"-0.140", "0.24e0", "1e-0"});
  CHECK(typed_of(s.typed, "phong.Nhat_P")->places == std::array<signed char, 3>{3, 2, 0});
  // Without the texts, a fraction's is not kept: the report shows its value.
  CHECK_FALSE(typed_of(parse_submission(document, "a.json", key, "P").typed, "gouraud.I_A"));
}
