#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli.h"

using namespace shadestep;

namespace {

using shadestep::testing::CliResult;

// `shadestep solve ARGS…`.
CliResult run_solve(std::vector<std::string> args) {
  args.insert(args.begin(), "solve");
  return shadestep::testing::run(args);
}

using shadestep::testing::kRogers;
const std::string kTwoLights = SHADESTEP_SOURCE_DIR "/problems/two-lights.json";

}  // namespace

TEST_CASE("solve --format tex writes a whole LaTeX document", "[cli]") {
  const CliResult r = run_solve({kRogers, "--format", "tex"});
  CHECK(r.status == 0);
  CHECK(r.out.rfind("% Written by shadestep.\n\\documentclass", 0) == 0);
  CHECK(r.out.find("\\begin{tikzpicture}") != std::string::npos);
  CHECK(r.out.find("\\end{document}") != std::string::npos);
}

TEST_CASE("solve with several files numbers the problems in one document", "[cli]") {
  const CliResult r = run_solve({kRogers, kTwoLights, "--part", "statement"});
  CHECK(r.status == 0);
  CHECK(r.out.find("## Problem 1: Rogers' four-plane surface") != std::string::npos);
  CHECK(r.out.find("## Problem 2: Key and fill lights on a bevelled panel") != std::string::npos);
  CHECK(r.out.find("Results") == std::string::npos);
}

TEST_CASE("solve rejects options that do not fit the format, in one line with exit 2", "[cli]") {
  // The command line is to blame, not the problem file or the output: no file is named.
  const CliResult fragment = run_solve({kRogers, "--fragment", "--format", "md"});
  CHECK(fragment.status == 2);
  CHECK(fragment.err == "shadestep: --fragment is for --format tex\n");
  CHECK(run_solve({kRogers, "--format", "json", "--part", "statement"}).err ==
        "shadestep: --part is for Markdown and LaTeX; the JSON derivation is always whole\n");
  const CliResult pdf = run_solve({kRogers, "--format", "md", "-o", "sheet.pdf"});
  CHECK(pdf.status == 2);
  CHECK(pdf.err ==
        "shadestep: --format md and -o \"sheet.pdf\" disagree: a .pdf file is --format pdf; give one of them\n");
  CHECK(run_solve({kRogers, "--fragment", "-o", "sheet.pdf"}).err ==
        "shadestep: a fragment is not a whole document and cannot be typeset alone\n");
}

TEST_CASE("a misuse of the options is reported before any file is read", "[cli]") {
  const CliResult r =
      run_solve({SHADESTEP_SOURCE_DIR "/problems/no-such-problem.json", "--fragment", "--format", "md"});
  CHECK(r.status == 2);
  CHECK(r.err == "shadestep: --fragment is for --format tex\n");
}

TEST_CASE("solve reads --format, --carry, --weights and --part as one of their words", "[cli]") {
  const std::string help = "Run 'shadestep --help' for usage.\n";
  const CliResult format = run_solve({kRogers, "--format", "docx"});
  CHECK(format.status == 2);
  CHECK(format.err ==
        "shadestep: --format: expected \"md\", \"json\", \"tex\", \"moodle\", \"pdf\" or \"page\", got \"docx\"\n" +
            help);
  CHECK(run_solve({kRogers, "--format", "jsn"}).err ==
        "shadestep: --format: expected \"md\", \"json\", \"tex\", \"moodle\", \"pdf\" or \"page\", got \"jsn\" (did "
        "you mean \"json\"?)\n" +
            help);
  // The enum's own numbers are not words of the option.
  CHECK(run_solve({kRogers, "--carry", "1"}).err ==
        "shadestep: --carry: expected \"exact\" or \"displayed\", got \"1\"\n" + help);
  CHECK(run_solve({kRogers, "--weights", "0"}).err ==
        "shadestep: --weights: expected \"linear\" or \"notes\", got \"0\"\n" + help);
  CHECK(run_solve({kRogers, "--part", "Both"}).err ==
        "shadestep: --part: expected \"statement\", \"solution\", \"both\" or \"results\", got \"Both\" (did you mean "
        "\"both\"?)\n" +
            help);
  CHECK(run_solve({kRogers, "--part", "a\nb"}).err ==
        "shadestep: --part: expected \"statement\", \"solution\", \"both\" or \"results\", got \"a\\nb\"\n" + help);
  // Each word gives what it says.
  CHECK(run_solve({kRogers, "--format", "json"}).out.rfind("{", 0) == 0);
  CHECK(run_solve({kRogers, "--format", "tex"}).out.rfind("% Written by shadestep.", 0) == 0);
  CHECK(run_solve({kRogers, "--format", "md"}).out.rfind("# Rogers' four-plane surface\n", 0) == 0);
  CHECK(run_solve({kRogers, "--format", "json", "--carry", "displayed"}).out.find("\"carry\": \"displayed\"") !=
        std::string::npos);
  CHECK(run_solve({kRogers, "--format", "json", "--carry", "exact"}).out.find("\"carry\": \"exact\"") !=
        std::string::npos);
  CHECK(run_solve({kRogers, "--part", "statement"}).out.find("## Results") == std::string::npos);
}

namespace {

// The lines of text from the line `from` up to the first line that starts with `until` (or the end).
std::string section(const std::string& text, const std::string& from, const std::string& until) {
  const size_t start = text.find(from);
  if (start == std::string::npos) return "";
  const size_t end = text.find("\n" + until, start + from.size());
  return text.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start);
}

}  // namespace

TEST_CASE("solve --part results is each technique's result and nothing else, as the whole solution has them",
          "[cli][results]") {
  const CliResult both = run_solve({kRogers});
  const CliResult results = run_solve({kRogers, "--part", "results"});
  REQUIRE(results.status == 0);
  // The title, then the table of results exactly as the whole solution ends.
  CHECK(results.out == "# Rogers' four-plane surface\n\n" + section(both.out, "## Results\n", "##"));
  CHECK(results.out.find("| Flat shading | 3.86 |") != std::string::npos);
  // Several points: the table of a row per point, and nothing of the steps.
  const std::string points = SHADESTEP_SOURCE_DIR "/problems/rogers-centroid-and-a-point.json";
  const CliResult many = run_solve({points, "--part", "results"});
  REQUIRE(many.status == 0);
  CHECK(many.out.find("| Point |") != std::string::npos);
  const std::string whole = run_solve({points}).out;
  CHECK(many.out == whole.substr(0, whole.find('\n') + 2) + section(whole, "## Results\n", "##"));
  // A set: "Results" as its title, each problem under its heading with its own table.
  const CliResult set = run_solve({kRogers, kTwoLights, "--part", "results"});
  CHECK(set.out.rfind("# Results\n", 0) == 0);
  CHECK(set.out.find("## Problem 2: Key and fill lights on a bevelled panel\n\n### Results\n") != std::string::npos);
  for (const CliResult* r : {&results, &many, &set}) {
    CHECK(r->out.find("Given") == std::string::npos);
    CHECK(r->out.find("**1.**") == std::string::npos);
    CHECK(r->out.find("Hand in") == std::string::npos);
  }
  // LaTeX too (the PDF is typeset from it: tests/latex_check.py results).
  const CliResult tex = run_solve({kRogers, "--format", "tex", "--part", "results"});
  REQUIRE(tex.status == 0);
  CHECK(tex.out.find("\\section*{Results}") != std::string::npos);
  CHECK(tex.out.find("Flat shading & 3.86 \\\\") != std::string::npos);
  CHECK(tex.out.find("Given") == std::string::npos);
  // The formats without --part refuse it as they refuse the others.
  CHECK(run_solve({kRogers, "--format", "json", "--part", "results"}).err ==
        "shadestep: --part is for Markdown and LaTeX; the JSON derivation is always whole\n");
}

TEST_CASE("solve names the bad file of a set and writes nothing", "[cli]") {
  const std::string missing = SHADESTEP_SOURCE_DIR "/problems/no-such-problem.json";
  const CliResult r = run_solve({kRogers, missing, "--format", "tex"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err == missing + ": cannot open the file\n");
}

TEST_CASE("solve validates the checking object as check does, step ids included", "[cli][checking]") {
  std::ifstream in(kRogers);
  nlohmann::json doc = nlohmann::json::parse(in);
  const std::string path = std::filesystem::temp_directory_path() / "shadestep-checking-test.json";
  auto solve_with = [&](const nlohmann::json& checking) {
    doc["checking"] = checking;
    std::ofstream(path) << doc.dump();
    return run_solve({path});
  };
  CliResult r = solve_with({{"requird", {"flat"}}});
  CHECK(r.status == 2);
  CHECK(r.err == path + ": /checking/requird: unknown key \"requird\" (did you mean \"required\"?)\n");
  r = solve_with({{"required", {"gouraud.I_Z"}}});
  CHECK(r.status == 2);
  CHECK(r.err == path + ": /checking/required/0: there is no step \"gouraud.I_Z\" (did you mean \"gouraud.I_A\"?)\n");
  r = solve_with({{"required", {"gouraud", "phong"}}, {"weights", {{"gouraud", 2}}}});
  CHECK(r.status == 0);
  CHECK(shadestep::testing::without_notes(r.err).empty());  // a problem to be marked gets notes on marking
  std::filesystem::remove(path);
}

TEST_CASE("solve --out-dir writes one output per problem and skips a bad one by name", "[cli][batch]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "shadestep-out-dir-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "in" / "other");
  const std::string bad = (dir / "in" / "bad.json").string();
  std::ofstream(bad) << R"({"title": 1})";
  // A second rogers-surface.json from another folder must not overwrite the first.
  const std::string copy = (dir / "in" / "other" / "rogers-surface.json").string();
  fs::copy_file(kRogers, copy);
  const std::string out = (dir / "out").string();
  const CliResult r = run_solve({kRogers, bad, kTwoLights, copy, "--out-dir", out, "--format", "json"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err == bad + ": /title: expected a string, got 1\n");
  CHECK(fs::exists(dir / "out" / "rogers-surface.json"));
  CHECK(fs::exists(dir / "out" / "rogers-surface-2.json"));
  CHECK(fs::exists(dir / "out" / "two-lights.json"));
  CHECK_FALSE(fs::exists(dir / "out" / "bad.json"));
  // Each output is that problem's derivation alone, as solve FILE --format json writes it.
  std::ifstream written(dir / "out" / "two-lights.json");
  std::stringstream text;
  text << written.rdbuf();
  CHECK(text.str() == run_solve({kTwoLights, "--format", "json"}).out);

  const CliResult md = run_solve({kRogers, "--out-dir", out});
  CHECK(md.status == 0);
  CHECK(fs::exists(dir / "out" / "rogers-surface.md"));
  const CliResult both = run_solve({kRogers, "--out-dir", out, "-o", (dir / "x.md").string()});
  CHECK(both.status == 2);
  CHECK(both.err ==
        "shadestep: --out-dir writes one file per problem; -o writes them all into one: give one of them\n");
  fs::remove_all(dir);
}

// Issue 28: problems/diamond-lamp-and-eye.json (a point light and an eye position) with its
// face named by its corners' vertices, as the README suggests, stopped every command with
// "internal error: no position for the point A" (exit 3): the first corner's position is
// quantity 0, which also meant "none".
TEST_CASE("a face named by its vertices works with a point light and an eye position in every command",
          "[cli][regression]") {
  shadestep::testing::TempDir dir;
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/diamond-lamp-and-eye.json");
  nlohmann::json p = nlohmann::json::parse(in);
  p["faces"] = nlohmann::json::parse(R"([{"name": "F", "vertices": ["A", "B", "C", "D"]}])");
  const std::string problem = dir.write("diamond.json", p.dump());
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--part", "statement"}, {"--format", "moodle"}, {"--format", "json"}}) {
    std::vector<std::string> args{problem};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_solve(args);
    INFO(r.err);
    CHECK(r.status == 0);
  }
  // The corners A, B, C, D lie in z = 0, counter-clockwise from the front: Newell's normal is
  // along +z, as the face's given normal (0, 0, 1) was, so every result is the original's.
  const CliResult by_names = run_solve({problem, "--format", "json"});
  const CliResult given = run_solve({SHADESTEP_SOURCE_DIR "/problems/diamond-lamp-and-eye.json", "--format", "json"});
  REQUIRE(by_names.status == 0);
  REQUIRE(given.status == 0);
  CHECK(nlohmann::json::parse(by_names.out)["results"] == nlohmann::json::parse(given.out)["results"]);
  // vary over it as a template, and check of its own key.
  p["vary"] = nlohmann::json::parse(R"({"/lights/0/intensity": {"int": [1, 3]}})");
  const CliResult varied =
      shadestep::testing::run({"vary", dir.write("t.json", p.dump()), "--count", "2", "--out-dir", dir.file("v")});
  INFO(varied.err);
  CHECK(varied.status == 0);
}
