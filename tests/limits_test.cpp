// The limits of problem/limits.h: each gets one line that says the limit and exit status 2,
// just past it, and just at it the input is still read.
#include "problem/limits.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "cli/output_file.h"
#include "derive/scanlines.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "render/scan_table.h"
#include "test_support.h"

using namespace shadestep;
using namespace shadestep::testing;
namespace fs = std::filesystem;

namespace {

// n arrays inside one another.
std::string nested(int n) {
  return std::string(static_cast<size_t>(n), '[') + std::string(static_cast<size_t>(n), ']');
}

std::string text_error(const std::string& text) {
  try {
    parse_json_text(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A regular polygon of n corners in the plane z = 0, to 3 places (cos 90° is not 6e-17).
nlohmann::json polygon(int n) {
  nlohmann::json corners = nlohmann::json::array();
  auto round3 = [](double x) { return std::round(x * 1000) / 1000; };
  for (int k = 0; k < n; ++k)
    corners.push_back({round3(std::cos(2 * M_PI * k / n)), round3(std::sin(2 * M_PI * k / n)), 0});
  return corners;
}

}  // namespace

TEST_CASE("An input file over 10 MiB is refused before it is parsed", "[limits]") {
  TempDir dir;
  const std::string problem = read(kRogers);
  REQUIRE(kMaxInputBytes == 10u << 20);
  // Padded with spaces to exactly 10 MiB it is read; one byte more and it is not.
  const std::string at_limit = dir.write("at-limit.json", problem + std::string(kMaxInputBytes - problem.size(), ' '));
  CHECK(run({"solve", at_limit, "--format", "json"}).status == 0);
  const std::string over = dir.write("over.json", problem + std::string(kMaxInputBytes + 1 - problem.size(), ' '));
  const CliResult r = run({"solve", over});
  CHECK(r.status == 2);
  CHECK(r.err == over + ": the file is larger than 10 MiB, the most shadestep reads\n");
  CHECK(r.out == "");
  // An answer file likewise.
  const CliResult c = run({"check", kRogers, over});
  CHECK(c.status == 2);
  CHECK(c.err == over + ": the file is larger than 10 MiB, the most shadestep reads\n");
}

TEST_CASE("JSON nested 64 levels deep is read, 65 is refused", "[limits]") {
  CHECK(text_error(nested(64)) == "");
  CHECK(text_error(nested(65)) == "t.json: JSON nested deeper than 64 levels");
  std::string objects;
  for (int i = 0; i < 65; ++i) objects += R"({"a": )";
  objects += "1" + std::string(65, '}');
  CHECK(text_error(objects) == "t.json: JSON nested deeper than 64 levels");
}

TEST_CASE("More than 10,000 faces or vertices are refused", "[limits]") {
  nlohmann::json j = simple_problem();
  for (int i = 2; i <= 10000; ++i) j["faces"].push_back({{"name", "f" + std::to_string(i)}, {"normal", {0, 0, 1}}});
  REQUIRE(j["faces"].size() == kMaxFaces);
  CHECK(parse_error(j) == "");
  j["faces"].push_back({{"name", "one too many"}, {"normal", {0, 0, 1}}});
  CHECK(parse_error(j) == "t.json: /faces: 10001 faces; at most 10000 are read");

  nlohmann::json v = simple_problem();
  for (int i = 4; i <= 10001; ++i) v["vertices"].push_back({{"name", "v" + std::to_string(i)}, {"faces", {"1"}}});
  CHECK(parse_error(v) == "t.json: /vertices: 10001 vertices; at most 10000 are read");
}

TEST_CASE("A mesh's names are found, refused and suggested as an exercise's are", "[limits]") {
  // Past 32 faces the names are looked up by hash (and a vertex's faces checked for repeats
  // so): the same answers as the search that an exercise's few get.
  for (const int count : {5, 200}) {
    INFO(count << " faces");
    nlohmann::json j = simple_problem();
    nlohmann::json all = nlohmann::json::array({"1"});
    for (int i = 2; i <= count; ++i) {
      j["faces"].push_back({{"name", "f" + std::to_string(i)}, {"normal", {0, 0, 1}}});
      all.push_back("f" + std::to_string(i));
    }
    for (auto& v : j["vertices"]) v["faces"] = all;
    j["point"]["face"] = "f" + std::to_string(count);
    CHECK(parse_error(j) == "");
    const Problem p = parse_problem(j, "t.json");
    CHECK(&p.face("f" + std::to_string(count)) == &p.faces.back());
    CHECK(&p.vertex("C") == &p.vertices.back());
    nlohmann::json twice = j;
    twice["vertices"][1]["faces"].push_back("f2");
    CHECK(parse_error(twice) == "t.json: /vertices/1/faces/" + std::to_string(count) + ": face \"f2\" is listed twice");
    nlohmann::json unknown = j;
    unknown["vertices"][2]["faces"][1] = "f0";
    CHECK(parse_error(unknown).rfind("t.json: /vertices/2/faces/1: no face is named \"f0\" (did you mean \"f", 0) == 0);
  }
}

TEST_CASE("A face given by more than 64 corners is refused", "[limits]") {
  nlohmann::json j = simple_problem();
  j["faces"][0] = {{"name", "1"}, {"vertices", polygon(64)}};
  CHECK(parse_error(j) == "");
  j["faces"][0]["vertices"] = polygon(65);
  CHECK(parse_error(j) == "t.json: /faces/0/vertices: 65 points; a face has at most 64");
}

TEST_CASE("More than 30,000 corners in all are refused where the faces pass them", "[limits]") {
  // 468 faces of 64 corners and one of 48 come to 30,000 corners, read; three more, refused.
  nlohmann::json j = simple_problem();
  j["faces"][0] = {{"name", "1"}, {"vertices", polygon(64)}};
  for (int i = 2; i <= 468; ++i) j["faces"].push_back({{"name", "f" + std::to_string(i)}, {"vertices", polygon(64)}});
  j["faces"].push_back({{"name", "last"}, {"vertices", polygon(48)}});
  REQUIRE(468 * 64 + 48 == kMaxCornersInAll);
  CHECK(parse_error(j) == "");
  j["faces"].push_back({{"name", "over"}, {"vertices", polygon(3)}});
  CHECK(parse_error(j) ==
        "t.json: /faces/469/vertices: the faces up to here have 30003 corners; at most 30000 are "
        "read in all");
}

TEST_CASE("An output over --max-output is refused, and nothing is written", "[limits][cli]") {
  TempDir dir;
  const std::string full = run({"solve", kRogers}).out;
  REQUIRE(full.size() > 1000);
  const std::string size = std::to_string(full.size());
  const std::string message =
      "the output would be " + size + " bytes, more than the limit of 1000 bytes; --max-output BYTES raises it\n";

  CliResult r = run({"solve", kRogers, "--max-output", "1000"});
  CHECK(r.status == 2);
  CHECK(r.err == "<stdout>: " + message);
  CHECK(r.out == "");
  // Just enough, and in a unit.
  CHECK(run({"solve", kRogers, "--max-output", size}).out == full);
  CHECK(run({"solve", kRogers, "--max-output", "1MiB"}).out == full);
  CHECK(run({"solve", kRogers, "--max-output", "1KiB"}).err ==
        "<stdout>: the output would be " + size +
            " bytes, more than the limit of 1024 bytes; --max-output BYTES raises it\n");
  // The limit is the run's: the next run has the default again.
  CHECK(run({"solve", kRogers}).out == full);

  const std::string out = (dir.path / "rogers.md").string();
  r = run({"solve", kRogers, "-o", out, "--max-output", "1000"});
  CHECK(r.status == 2);
  CHECK(r.err == out + ": " + message);
  CHECK_FALSE(fs::exists(out));

  // --out-dir: the file too large is reported and skipped.
  r = run({"solve", kRogers, "--out-dir", (dir.path / "keys").string(), "--max-output", "1000"});
  CHECK(r.status == 2);
  CHECK(r.err == (dir.path / "keys" / "rogers-surface.md").string() + ": " + message);
  CHECK_FALSE(fs::exists(dir.path / "keys" / "rogers-surface.md"));

  // check: the report, and the gradebook.
  const std::string answers = source_path("tests/answers/notes-rogers.json");
  r = run({"check", kRogers, answers, "--max-output", "100"});
  CHECK(r.status == 2);
  CHECK(r.err.rfind("<stdout>: the output would be ", 0) == 0);
  CHECK(r.err.find(" bytes, more than the limit of 100 bytes; --max-output BYTES raises it\n") != std::string::npos);
  const std::string csv = (dir.path / "marks.csv").string();
  r = run({"check", kRogers, answers, "--gradebook", csv, "--max-output", "10"});
  CHECK(r.status == 2);
  CHECK(r.err.rfind(csv + ": the output would be ", 0) == 0);
  CHECK_FALSE(fs::exists(csv));

  for (const std::string bad : {"0", "abc", "12 MiB", "5TiB", "-1", "99999999999999MiB"}) {
    r = run({"solve", kRogers, "--max-output", bad});
    CHECK(r.status == 2);
    CHECK(r.err ==
          "shadestep: --max-output: expected a number of bytes of at least 1, such as 100000000 or 200MiB, got \"" +
              bad + "\"\nRun 'shadestep --help' for usage.\n");
  }
}

TEST_CASE("The default output limit is 64 MiB", "[limits]") {
  set_max_output_bytes(kMaxOutputBytes);
  REQUIRE(kMaxOutputBytes == 64u << 20);
  CHECK_NOTHROW(check_output_size("big.md", std::string(kMaxOutputBytes, 'x')));
  try {
    check_output_size("big.md", std::string(kMaxOutputBytes + 1, 'x'));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "big.md: the output would be 67108865 bytes, more than the limit of 64 MiB; --max-output BYTES raises it");
  }
}

namespace {

// Rogers' surface on the screen scaled by k, its table the whole triangle from the top down.
nlohmann::json scaled_rogers_table(double k) {
  std::ifstream in(source_path("problems/rogers-scanlines.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["point"]["screen"] = {{"A", {0, 5 * k}}, {"B", {10 * k, 20 * k}}, {"C", {20 * k, 0}}, {"P", {9.5 * k, 14 * k}}};
  j["point"]["scanlines"] = {{"from", static_cast<int>(20 * k)}, {"to", 0}};
  return j;
}

}  // namespace

TEST_CASE("The least size of a scan-line table is below its size, and not far below", "[limits]") {
  for (const double k : {1.0, 3.0, 10.0}) {
    const Derivation d = solve(parse(scaled_rogers_table(k)));
    REQUIRE(d.scan_plan());
    const std::vector<const Derivation*> ds{&d};
    // A document of the tables alone: Gouraud's and Phong's in text, the steps of both in JSON.
    const ScanPlan& plan = *d.scan_plan();
    for (const TableFormat format : {TableFormat::Markdown, TableFormat::Latex, TableFormat::Json}) {
      DocumentText doc;
      doc.format = format;
      if (format == TableFormat::Json) {
        doc.tables.push_back({0, {&d, Technique::Given}, 2});
      } else {
        if (!plan.gouraud_after.empty()) doc.tables.push_back({0, {&d, Technique::Gouraud}, 0});
        if (!plan.phong_after.empty()) doc.tables.push_back({0, {&d, Technique::Phong}, 0});
      }
      INFO("scale " << k << ", format " << static_cast<int>(format));
      const size_t tables = size_with_tables(doc);
      const size_t least = scan_tables_least_size(ds, format);
      CHECK(least <= tables);
      if (k > 1) CHECK(least * 2 >= tables);  // (the notes' 76 pixels take less than their rows' words)
    }
  }
}

TEST_CASE("A scan-line table far over the output limit is refused from its scan lines, at once", "[limits][cli]") {
  auto refused = [](const CliResult& r, const std::string& output, const std::string& limit) {
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    const std::string prefix = output + ": the output would be more than ";
    REQUIRE(r.err.rfind(prefix, 0) == 0);
    const std::string rest = r.err.substr(prefix.size());
    CHECK(rest == std::to_string(std::stoull(rest)) + " bytes, more than the limit of " + limit +
                      "; --max-output BYTES raises it\n");
    return std::stoull(rest);
  };
  TempDir dir;
  // 60 times the notes' triangle, 175 · 60² = 630,000 pixels: each of its two tables takes more
  // than 8 bytes a pixel in any format, more than 4 MiB.
  const std::string file = dir.write("triangle.json", scaled_rogers_table(60).dump());
  for (const std::string format : {"md", "json", "tex"}) {
    INFO(format);
    const std::string out = dir.file("out." + format);
    for (const bool to_file : {false, true}) {
      std::vector<std::string> args{"solve", file, "--format", format, "--max-output", "4MiB"};
      if (to_file) args.insert(args.end(), {"-o", out});
      CHECK(refused(run(args), to_file ? out : "<stdout>", "4 MiB") > 2 * 8 * 600'000u);
      CHECK_FALSE(fs::exists(out));
    }
  }
  // The PDF too, before pdflatex is run.
  refused(run({"solve", file, "-o", dir.file("out.pdf"), "--max-output", "4MiB"}), dir.file("out.pdf"), "4 MiB");
  CHECK_FALSE(fs::exists(dir.file("out.pdf")));
  // 220 times, 8.5 million pixels inside --max-pixels (10 million) and 64 MiB: the JSON, which
  // took 29 s to be generated in full before the limit refused it, is refused from its estimate:
  // the size it names is the least size, below what the tables would really take.
  const std::string big = dir.write("big-triangle.json", scaled_rogers_table(220).dump());
  CHECK(refused(run({"solve", big, "--format", "json"}), "<stdout>", "64 MiB") > 64u << 20);
}
