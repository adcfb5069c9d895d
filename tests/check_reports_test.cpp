// `check … --gradebook G --out-dir DIR`: a report for every submission, written as each is
// marked; `check --variants DIR SUB -o REPORT`: one submission against its own variant.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "check/checker.h"
#include "cli/cli.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace shadestep;
using namespace shadestep::testing;

namespace {

const std::string kTemplate = source_path("examples/vary/rogers-surface.json");
// The notes' example worked exactly: flat 3.86, Gouraud 4.47, Phong 4.49 (tests/answers);
// Gouraud 4.60 is wrong, and Phong left out is missing: 1 of 3.
const char* const kRight = R"({"flat": 3.86, "gouraud": 4.47, "phong": 4.49})";
const char* const kOneWrong = R"({"flat": 3.86, "gouraud": 4.60})";

std::string submission(const std::string& student, const char* answers) {
  return fmt::format(R"({{"student": "{}", "answers": {}}})", student, answers);
}

}  // namespace

TEST_CASE("check --out-dir writes each submission's report, the same as check gives it alone", "[check][reports]") {
  TempDir dir;
  fs::create_directories(dir.path / "subs");
  const std::string ann = dir.write("subs/a.json", submission("ann.lee@uni.example", kRight));
  const std::string bob = dir.write("subs/b.json", submission("bob", kOneWrong));
  const std::string nobody = dir.write("subs/c.json", std::string(R"({"answers": )") + kOneWrong + "}");
  const std::string broken = dir.write("subs/d.json", R"({"answers": )");
  const CliResult r =
      run({"check", kRogers, dir.file("subs"), "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r")});
  CHECK(r.status == 1);
  CHECK(r.out.find("ann.lee@uni.example: 3 of 3\nbob: 1 of 3\n") == 0);
  // The id made safe for a file name as vary makes it; a file with no student by its stem;
  // one that could not be read has its row and no report.
  std::vector<std::string> written;
  for (const auto& e : fs::directory_iterator(dir.path / "r")) written.push_back(e.path().filename().string());
  std::sort(written.begin(), written.end());
  CHECK(written == std::vector<std::string>{"ann.lee_uni.example.md", "bob.md", "c.md"});
  CHECK(read(dir.file("r/bob.md")) == run({"check", kRogers, bob}).out);
  CHECK(read(dir.file("r/c.md")) == run({"check", kRogers, nobody}).out);
  CHECK(read(dir.file("r/ann.lee_uni.example.md")) == run({"check", kRogers, ann}).out);
  CHECK(read(dir.file("r/bob.md")).find("| Gouraud: intensity at P, $I_{P}$ | $4.60$ |") != std::string::npos);

  // JSON reports: the score of each is the gradebook's.
  const CliResult j = run(
      {"check", kRogers, ann, bob, "--gradebook", dir.file("g2.csv"), "--out-dir", dir.file("rj"), "--format", "json"});
  CHECK(j.status == 1);
  const auto report = nlohmann::json::parse(read(dir.file("rj/bob.json")));
  CHECK(report["score"] == 1);
  CHECK(report["verdicts"][1]["status"] == "incorrect");
  CHECK(read(dir.file("g2.csv")).find("\nbob," + bob + ",1,3,once,correct,incorrect,missing,\n") != std::string::npos);
}

TEST_CASE("check --out-dir holds one submission's verdicts at a time, as the gradebook does", "[check][reports]") {
  TempDir dir;
  fs::create_directories(dir.path / "subs");
  for (int i = 0; i < 60; ++i)
    dir.write(fmt::format("subs/s{:03}.json", i), submission(fmt::format("s{:03}", i), kOneWrong));
  using Tally = LiveTally<Verdict>;
  const long before = Tally::live();
  Tally::reset_peak();
  const CliResult r =
      run({"check", kRogers, dir.file("subs"), "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r")});
  CHECK(r.status == 1);
  CHECK(Tally::live() == before);
  CHECK(Tally::peak() - before >= 3);
  CHECK(Tally::peak() - before <= 12);
  CHECK(std::distance(fs::directory_iterator(dir.path / "r"), fs::directory_iterator()) == 60);
}

TEST_CASE("check --out-dir refuses two submissions whose reports would be one file, before marking any",
          "[check][reports]") {
  TempDir dir;
  const std::string a = dir.write("a.json", submission("Ann", kRight));
  const std::string b = dir.write("b.json", submission("ann", kRight));
  const CliResult r = run({"check", kRogers, a, b, "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r")});
  CHECK(r.status == 2);
  CHECK(r.err == "shadestep: --out-dir: student \"Ann\" (" + a + ") and student \"ann\" (" + b +
                     ") would both be reported in \"" + dir.file("r/ann.md") + "\"\n");
  CHECK(r.out.empty());
  CHECK(!fs::exists(dir.file("g.csv")));
  CHECK(!fs::exists(dir.file("r")));
  // And the options that do not go together.
  CHECK(run({"check", kRogers, a, "--out-dir", dir.file("r")}).err ==
        "shadestep: --out-dir writes a report per submission beside the gradebook: give --gradebook FILE too\n");
  CHECK(run({"check", kRogers, a, "--format", "pdf"}).err ==
        "shadestep: --format pdf writes files: give -o FILE.pdf or --out-dir DIR\n");
  CHECK(run({"check", kRogers, a, "--gradebook-format", "moodle"}).err ==
        "shadestep: --gradebook-format moodle needs --gradebook FILE\n");
}

TEST_CASE("A report that cannot be written ends the run and leaves no reports", "[check][reports]") {
  TempDir dir;
  const std::string a = dir.write("a.json", submission("ann", kRight));
  const std::string b = dir.write("b.json", submission("bob", kRight));
  fs::create_directories(dir.path / "r" / "bob.md");  // a folder where bob's report would go
  const CliResult r = run({"check", kRogers, a, b, "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r")});
  CHECK(r.status == 2);
  CHECK(r.err.rfind(dir.file("r/bob.md") + ": ", 0) == 0);
  CHECK(!fs::exists(dir.file("r/ann.md")));
  CHECK(!fs::exists(dir.file("g.csv")));
}

TEST_CASE("check --variants marks one submission against its own variant into one report", "[check][reports][vary]") {
  TempDir dir;
  REQUIRE(run({"vary", kTemplate, "--count", "3", "--out-dir", dir.file("v")}).status == 0);
  // 002's right answers from its own key's JSON (vary.end-to-end checks the values against
  // the Python reference); against 001's variant they would not all be right.
  const auto key = nlohmann::json::parse(run({"solve", dir.file("v/rogers-surface-002.json"), "--format", "json"}).out);
  const std::string sub = dir.write("s.json", nlohmann::json{{"student", "002"}, {"answers", key["results"]}}.dump());
  const CliResult one = run({"check", "--variants", dir.file("v"), sub, "-o", dir.file("report.md")});
  CHECK(one.status == 0);
  CHECK(read(dir.file("report.md")) == run({"check", dir.file("v/rogers-surface-002.json"), sub}).out);
  CHECK(run({"check", dir.file("v/rogers-surface-001.json"), sub}).status == 1);
  const CliResult json = run({"check", "--variants", dir.file("v"), sub, "--format", "json"});
  CHECK(nlohmann::json::parse(json.out)["score"] == 3);

  // With a gradebook, each report beside it.
  const std::string other = dir.write("t.json", submission("003", R"({"flat": 1})"));
  const CliResult book = run(
      {"check", "--variants", dir.file("v"), sub, other, "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r")});
  CHECK(book.status == 1);
  CHECK(read(dir.file("r/002.md")) == read(dir.file("report.md")));
  CHECK(read(dir.file("r/003.md")) == run({"check", dir.file("v/rogers-surface-003.json"), other}).out);
}

TEST_CASE("check --format tex and pdf write the report as LaTeX and typeset it", "[check][reports][latex]") {
  TempDir dir;
  const std::string bob = dir.write("b.json", submission("bob", kOneWrong));
  const CliResult tex = run({"check", kRogers, bob, "--format", "tex"});
  CHECK(tex.status == 1);
  CHECK(tex.out.rfind("% Written by shadestep check.\n\\documentclass", 0) == 0);
  CHECK(tex.out.find("Answers of \\textbf{bob}") != std::string::npos);
  CHECK(tex.out.find("\\textbf{Score: 1 out of 3}") != std::string::npos);
  const CliResult pdf =
      run({"check", kRogers, bob, "--gradebook", dir.file("g.csv"), "--out-dir", dir.file("r"), "--format", "pdf"});
  CHECK(pdf.status == 1);
  INFO(pdf.err);
  CHECK(read(dir.file("r/bob.pdf")).rfind("%PDF-", 0) == 0);
}

namespace {

// The line of text that starts with `start`, or "".
std::string line_starting(const std::string& text, const std::string& start) {
  const size_t at = text.find("\n" + start);
  if (at == std::string::npos) return "";
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

}  // namespace

// Issue 28: a report shows what the student typed (5.00, not 5; 3.86e0 as 3.86 × 10^0), a
// Marks column of the credit each verdict earned out of its marks (blank for a step that is
// not required), and the student's name where the variant records it.
TEST_CASE("a report shows values as typed, each verdict's marks and the student's name", "[check][reports]") {
  TempDir dir;
  // check_test's "Weights and follow-through credit make the score": I_A = 5.00 is wrong and
  // not required; I_Q = 4.73 and I_P = 4.63 follow from it, at half of 1 and of 3 marks.
  nlohmann::json problem = nlohmann::json::parse(read(kRogers));
  problem["checking"] = {
      {"required", {"gouraud.I_Q", "gouraud"}}, {"weights", {{"gouraud", 3}}}, {"follow_through_credit", 0.5}};
  const std::string file = dir.write("rogers.json", problem.dump());
  const std::string sub = dir.write(
      "s.json", R"({"student": "s1", "answers": {"gouraud.I_A": 5.00, "gouraud.I_Q": 4.73, "gouraud": 4.63e0}})");
  const CliResult md = run({"check", file, sub});
  CHECK(md.status == 0);
  CHECK(md.out.find("| Step | Given | Key | Accepted | Verdict | Marks |\n|---|---|---|---|---|---|\n") !=
        std::string::npos);
  const std::string a = line_starting(md.out, "| Gouraud: intensity at A, $I_{A}$ | $5.00$ |");
  CHECK(a.size() > 6);
  CHECK(a.substr(a.size() - 5) == " |  |");  // not required: no marks
  const std::string q = line_starting(md.out, "| Gouraud: intensity at Q, $I_{Q}$ | $4.73$ |");
  CHECK(q.find("| follow-through | 0.5 / 1 |") != std::string::npos);
  const std::string p = line_starting(md.out, "| Gouraud: intensity at P, $I_{P}$ | $4.63 \\times 10^{0}$ |");
  CHECK(p.find("| follow-through | 1.5 / 3 |") != std::string::npos);
  CHECK(md.out.find("**Score: 2 out of 4**") != std::string::npos);
  CHECK(md.out.find("Answers of **s1** (" + sub + ")") != std::string::npos);
  const CliResult tex = run({"check", file, sub, "--format", "tex"});
  CHECK(tex.out.find("Step & Given & Key & Accepted & Verdict & Marks \\\\") != std::string::npos);
  CHECK(tex.out.find("$5.00$ & ") != std::string::npos);
  CHECK(tex.out.find("follow-through & 0.5 / 1 \\\\") != std::string::npos);
  CHECK(tex.out.find("follow-through & 1.5 / 3 \\\\") != std::string::npos);

  // The variant of a roster with names: "Ann Lee (ann)".
  const std::string roster = dir.write("roster.csv", "First name,Surname,ID number\nAnn,Lee,ann\n");
  REQUIRE(run({"vary", kTemplate, "--roster", roster, "--out-dir", dir.file("v")}).status == 0);
  const std::string ann = dir.write("ann.json", submission("ann", kRight));
  const CliResult named = run({"check", "--variants", dir.file("v"), ann});
  CHECK(named.out.find("Answers of **Ann Lee (ann)** (" + ann + ")") != std::string::npos);
  const CliResult named_tex = run({"check", "--variants", dir.file("v"), ann, "--format", "tex"});
  CHECK(named_tex.out.find("Answers of \\textbf{Ann Lee (ann)}") != std::string::npos);
  // A spreadsheet's cells as typed: 3.860, and 4,470 with ";" between cells.
  const std::string sheet = dir.write("one.csv", "student;flat.I_P;gouraud.I_P\nbob;3,860;4.470\n");
  const CliResult csv = run({"check", kRogers, sheet});
  CHECK(csv.out.find("| Flat: intensity at P, $I_{P}$ | $3.860$ |") != std::string::npos);
  CHECK(csv.out.find("| Gouraud: intensity at P, $I_{P}$ | $4.470$ |") != std::string::npos);
}

// Issue 30: a report for a student before the answers are out (--hide-expected, and the
// self-check page's checker) says what kind of thing is wrong and never a value of the key:
// Rogers' key is flat 3.86, Gouraud 4.47, Phong 4.49 (the notes' example).
TEST_CASE("check --hide-expected tells what is wrong without the key's values", "[check][reports]") {
  TempDir dir;
  // Flat with the ambient term I_a k_a = 0.15 left out (3.71), Gouraud wrong for no named
  // reason (4.60), Phong left out.
  const std::string sub = dir.write("s.json", R"({"answers": {"flat": 3.71, "gouraud": 4.60}})");
  const CliResult md = run({"check", kRogers, sub, "--hide-expected"});
  CHECK(md.status == 1);
  CHECK(md.out.find("3.86") == std::string::npos);
  CHECK(md.out.find("4.47") == std::string::npos);
  CHECK(md.out.find("4.49") == std::string::npos);
  CHECK(md.out.find("The step as the solution works it") == std::string::npos);
  // The mistake in words and what it gives, at the problem's places: nothing of the key's
  // (not the ambient term's value, nor the places at which the two would differ, nor a range).
  CHECK(md.out.find("You seem to have left out the ambient term I\\_a k\\_a. Worked that way, $I_{P} = 3.71$.\n") !=
        std::string::npos);
  CHECK(md.out.find("0.15") == std::string::npos);
  // No mistake explains 4.60: the step's inputs, by their symbols.
  CHECK(md.out.find("Not right. It is worked from $I_{Q}$ and $I_{R}$, with the problem's data: check those first, "
                    "then how the step puts them together.") != std::string::npos);
  const auto j = nlohmann::json::parse(run({"check", kRogers, sub, "--hide-expected", "--format", "json"}).out);
  CHECK(j["hints"] == true);
  CHECK(j["score"] == 0);
  for (const auto& v : j["verdicts"]) {
    CHECK(v["expected"].is_null());
    CHECK(v["accepted"].is_null());
  }
  // Without it, the same report gives the key.
  CHECK(run({"check", kRogers, sub}).out.find("the right value is 3.86.") != std::string::npos);
}
