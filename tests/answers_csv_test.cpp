// Answers from a spreadsheet (check/answers_csv.h): each row the submission its JSON would
// be, a decimal comma with ";", one line for each bad cell, and a class marked into a gradebook.
#include "check/answers_csv.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "check/answers.h"
#include "test_support.h"
#include "text/quote.h"

using namespace shadestep;
using namespace shadestep::testing;
namespace fs = std::filesystem;

namespace {

// The simple problem (every intensity 9.1) solved once, and its marker.
const Marker& simple_marker() {
  static const Marker m(parse(simple_problem()));
  return m;
}
const Derivation& simple() { return simple_marker().key(); }

std::vector<std::pair<std::string, Value>> answers_of(const std::string& csv, size_t row = 0) {
  TempDir dir;
  const AnswersTable table(dir.write("a.csv", csv));
  return table.submission(row, simple_marker()).answers;
}

// The message of a row that cannot be read, the folder left out.
std::string cell_error(const std::string& csv, size_t row = 0) {
  TempDir dir;
  try {
    const AnswersTable table(dir.write("a.csv", csv));
    table.submission(row, simple_marker());
  } catch (const InputError& e) {
    return std::string(e.what()).substr(dir.path.string().size() + 1);
  }
  return "";
}

// The bad cells of row `row`: "where: why" each, the folder left out.
std::vector<std::string> bad_cells_of(const std::string& csv, size_t row = 0) {
  TempDir dir;
  const AnswersTable table(dir.write("a.csv", csv));
  std::vector<std::string> out;
  for (const BadCell& b : table.submission(row, simple_marker()).bad) {
    out.push_back(b.id + " " + quote(b.written) + " " + b.where.substr(dir.path.string().size() + 1) + ": " + b.why);
  }
  return out;
}

bool same(const std::vector<std::pair<std::string, Value>>& a, const std::vector<std::pair<std::string, Value>>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].first != b[i].first || a[i].second.kind != b[i].second.kind) return false;
    for (int k = 0; k < 3; ++k) {
      if (a[i].second[k] != b[i].second[k]) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("a spreadsheet row is the submission its JSON would be", "[answers-csv]") {
  TempDir dir;
  const AnswersTable table(dir.write("a.csv",
                                     "student,phong.I_P,gouraud,flat.N_P.x,flat.N_P.y,flat.N_P.z,remark\n"
                                     "ann,9.1,9.10,0,0,1,late\n"
                                     "bob,,8,,,,\n"));
  REQUIRE(table.rows() == 2);
  CHECK(table.student(1) == "bob");
  CHECK(table.row(1) == 3);
  const Submission ann = table.submission(0, simple_marker());
  const Submission json = parse_submission(
      nlohmann::json::parse(
          R"({"student": "ann", "answers": {"phong.I_P": 9.1, "gouraud": 9.10, "flat.N_P": [0, 0, 1], "remark": "late"}})"),
      "ann.json", simple(), "P");
  CHECK(ann.student == "ann");
  CHECK(ann.file == table.file() + ":2");
  CHECK(same(ann.answers, json.answers));
  REQUIRE(ann.unknown.size() == 1);
  CHECK(ann.unknown[0].first == "remark");
  CHECK(ann.unknown[0].second == "late");
  // Empty cells are not handed in.
  const Submission bob = table.submission(1, simple_marker());
  REQUIRE(bob.answers.size() == 1);
  CHECK(bob.answers[0].first == "gouraud.I_P");
  CHECK(bob.answers[0].second.num() == 8);
  CHECK(bob.unknown.empty());
}

TEST_CASE("with semicolons between cells a decimal comma is a decimal point", "[answers-csv]") {
  const auto a = answers_of("\xEF\xBB\xBFstudent;flat.I_P;gouraud.I_P\r\nann;9,1;\"-0,25e1\"\r\n");
  REQUIRE(a.size() == 2);
  CHECK(a[0].second.num() == 9.1);
  CHECK(a[1].second.num() == -2.5);
  CHECK(answers_of("student;flat.I_P\nann; 9.1 \n")[0].second.num() == 9.1);  // a point is read too, blanks go
  CHECK(bad_cells_of("student,flat.I_P\nann,\"9,1\"\n") ==
        std::vector<std::string>{
            "flat.I_P \"9,1\" a.csv: row 2, column B \"flat.I_P\": not a number: \"9,1\" (with \",\" "
            "between cells, a decimal point is \".\")"});
}

// Issue 28: a cell that holds no number is that cell's step marked incorrect; the row's
// other cells are read as ever.
TEST_CASE("each cell of a spreadsheet that holds no number is a bad cell naming its row and column", "[answers-csv]") {
  CHECK(bad_cells_of("student,flat.I_P\nann,9.1x\n") ==
        std::vector<std::string>{"flat.I_P \"9.1x\" a.csv: row 2, column B \"flat.I_P\": not a number: \"9.1x\""});
  CHECK(bad_cells_of("student,flat.I_P\nann,1e999\n") ==
        std::vector<std::string>{
            "flat.I_P \"1e999\" a.csv: row 2, column B \"flat.I_P\": a number too large to represent: \"1e999\""});
  CHECK(bad_cells_of("student,flat.I_P\nann,-1e999\n") ==
        std::vector<std::string>{
            "flat.I_P \"-1e999\" a.csv: row 2, column B \"flat.I_P\": a number too large to represent: \"-1e999\""});
  CHECK(bad_cells_of("student,flat.I_P\nann,inf\n") ==
        std::vector<std::string>{"flat.I_P \"inf\" a.csv: row 2, column B \"flat.I_P\": not a number: \"inf\""});
  CHECK(bad_cells_of("student,flat.I_P\nann,nan\n") ==
        std::vector<std::string>{"flat.I_P \"nan\" a.csv: row 2, column B \"flat.I_P\": not a number: \"nan\""});
  // The rest of the row is read as ever: n/a at gouraud (an alias), 9.1 at flat, a vector
  // with a dash in one cell is one bad cell of its step, and a blank is not handed in.
  TempDir dir;
  const AnswersTable table(dir.write("a.csv",
                                     "student,flat.I_P,gouraud,phong.I_P,flat.N_P.x,flat.N_P.y,flat.N_P.z\n"
                                     "ann,9.1,n/a,,0,-,1\n"));
  const Submission ann = table.submission(0, simple_marker());
  CHECK(ann.student == "ann");
  REQUIRE(ann.answers.size() == 1);
  CHECK(ann.answers[0].first == "flat.I_P");
  CHECK(ann.answers[0].second.num() == 9.1);
  REQUIRE(ann.bad.size() == 2);
  CHECK(ann.bad[0].id == "gouraud.I_P");
  CHECK(ann.bad[0].written == "n/a");
  CHECK(ann.bad[0].where == table.file() + ": row 2, column C \"gouraud\"");
  CHECK(ann.bad[0].why == "not a number: \"n/a\"");
  CHECK(ann.bad[1].id == "flat.N_P");
  CHECK(ann.bad[1].written == "-");
  CHECK(ann.bad[1].where == table.file() + ": row 2, column F \"flat.N_P.y\"");
  // Still a row's error, not a cell's: no student, a vector given in part, a cell beyond the header.
  CHECK(cell_error("flat.I_P,student\n9.1,\n") == "a.csv: row 2, column B \"student\": no student id");
  CHECK(cell_error("student,flat.N_P.x,flat.N_P.y,flat.N_P.z\nann,0,,1\n") ==
        "a.csv: row 2, column C \"flat.N_P.y\": empty, but \"flat.N_P.x\" is given: give all three or none");
  CHECK(cell_error("student,flat.I_P,\nann,9.1,3\n") == "a.csv: row 2, column C \"\": a cell under no header");
  CHECK(cell_error("student,flat.I_P\nann,9.1,3\n") ==
        "a.csv: row 2, column C \"\": a cell beyond the header's 2 columns");
  // The second row, counted as a spreadsheet counts rows: the blank line is row 3.
  CHECK(bad_cells_of("student,flat.I_P\nann,9.1\n\nbob,x\n", 1) ==
        std::vector<std::string>{"flat.I_P \"x\" a.csv: row 4, column B \"flat.I_P\": not a number: \"x\""});
}

// Issue 28: rows are a spreadsheet's rows (RFC 4180 records), not lines of the file: a quoted
// cell with a line break in it is one cell of one row.
TEST_CASE("a spreadsheet's rows are its records, a cell with a line break one row", "[answers-csv]") {
  const std::string csv =
      "student,remark,flat.I_P\n"
      "ann,\"late:\nsee the\r\nnote\",9.1\n"  // row 2, lines 2 to 4
      "bob,,n/a\n"                            // row 3, line 5
      "carl,,9.1,4\n";                        // row 4, line 6
  TempDir dir;
  const AnswersTable table(dir.write("a.csv", csv));
  REQUIRE(table.rows() == 3);
  CHECK(table.row(0) == 2);
  CHECK(table.row(1) == 3);
  CHECK(table.row(2) == 4);
  CHECK(table.submission(1, simple_marker()).file == table.file() + ":3");
  CHECK(bad_cells_of(csv, 1) ==
        std::vector<std::string>{"flat.I_P \"n/a\" a.csv: row 3, column C \"flat.I_P\": not a number: \"n/a\""});
  CHECK(cell_error(csv, 2) == "a.csv: row 4, column D \"\": a cell beyond the header's 3 columns");
}

// Issue 18: an answers file may hold any finite number, in a spreadsheet as in JSON. The key
// of cube-corner writes 1.1e-16 where a component is 0 up to rounding; a student's 5e12 is a
// wrong answer to mark, not a file to refuse.
TEST_CASE("a spreadsheet's cell may hold any finite number, as JSON may", "[answers-csv]") {
  const auto a =
      answers_of("student,flat.N_P.x,flat.N_P.y,flat.N_P.z,flat.I_P,gouraud.I_P\nann,1.1e-16,-2e-300,1,5e12,-3e9\n");
  const Submission json = parse_submission(
      nlohmann::json::parse(
          R"({"answers": {"flat.N_P": [1.1e-16, -2e-300, 1], "flat.I_P": 5e12, "gouraud.I_P": -3e9}})"),
      "a.json", simple(), "P");
  REQUIRE(a.size() == 3);
  CHECK(a[0].second[0] == 1.1e-16);
  CHECK(a[0].second[1] == -2e-300);
  CHECK(a[1].second.num() == 5e12);
  CHECK(a[2].second.num() == -3e9);
  CHECK(same(a, json.answers));
  // Marked, not refused: N_P (1.1e-16, −2e-300, 1) is the key's (0, 0, 1) and I_P 9.1 the
  // key's 9.1 (the simple problem's every dot product is 1); 5e12 is not 9.1.
  TempDir dir;
  const std::string problem = dir.write("simple.json", simple_problem().dump());
  const std::string sheet = dir.write(
      "one.csv", "student,flat.N_P.x,flat.N_P.y,flat.N_P.z,flat.I_P,gouraud.I_P\nann,1.1e-16,-2e-300,1,9.1,5e12\n");
  const CliResult r = run({"check", problem, sheet, "--format", "json"});
  CHECK(r.status == 1);
  CHECK(r.err.empty());
  std::map<std::string, std::string> status;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  for (const auto& v : report["verdicts"]) status[v["id"]] = v["status"];
  CHECK(status["flat.N_P"] == "correct");
  CHECK(status["flat.I_P"] == "correct");
  CHECK(status["gouraud.I_P"] == "incorrect");
}

TEST_CASE("a spreadsheet's header must fit the problem's steps", "[answers-csv]") {
  auto header_error = [](const std::string& csv) {
    TempDir dir;
    try {
      AnswersTable(dir.write("a.csv", csv)).check_columns(simple_marker());
    } catch (const InputError& e) {
      return std::string(e.what()).substr(dir.path.string().size() + 1);
    }
    return std::string();
  };
  CHECK(header_error("name,flat.I_P\n") == "a.csv: row 1: the header has no \"student\" column");
  CHECK(header_error("student,flat.N_P\n") ==
        "a.csv: row 1, column B \"flat.N_P\": \"flat.N_P\" is a vector: give it in three columns, flat.N_P.x, "
        "flat.N_P.y and flat.N_P.z");
  CHECK(header_error("student,flat.N_P.x,flat.N_P.z\n") ==
        "a.csv: row 1, column B \"flat.N_P.x\": no column \"flat.N_P.y\" beside it");
  CHECK(header_error("student,flat.N_P.r,flat.N_P.g,flat.N_P.b\n") ==
        "a.csv: row 1, column B \"flat.N_P.r\": \"flat.N_P\" is a vector: its columns end in .x, .y and .z");
  CHECK(header_error("student,flat.I_P.x\n") ==
        "a.csv: row 1, column B \"flat.I_P.x\": \"flat.I_P\" is a number: its column is \"flat.I_P\"");
  CHECK(header_error("student,gouraud,gouraud.I_P\n") ==
        "a.csv: row 1, column C \"gouraud.I_P\": the same as column B; give each step once");
  CHECK(header_error("student,flat.I_P,nonsense\n").empty());  // an unknown step, reported as JSON's is
  CHECK(header_error("").rfind("a.csv: the spreadsheet is empty", 0) == 0);
}

TEST_CASE("check marks a spreadsheet into a gradebook, a cell that holds no number marked incorrect",
          "[answers-csv][cli]") {
  TempDir dir;
  // The notes' values for Rogers' example (answers_test.cpp): 3.86, 4.47, 4.49. Carol's
  // Gouraud cell is no number: that step is incorrect, her other two correct, 2 of 3. Erin's
  // row cannot be read (no student): its error row names the file.
  const std::string sheet = dir.write("class.csv",
                                      "student,flat.I_P,gouraud.I_P,phong.I_P\n"
                                      "alice,3.86,4.47,4.49\n"
                                      "bob,3.86,4.60,\n"
                                      "carol,3.86,4.4x,4.49\n"
                                      "dave,,,\n"
                                      ",3.86,,\n");
  const std::string grades = dir.file("grades.csv");
  const CliResult r = run({"check", kRogers, sheet, "--gradebook", grades});
  CHECK(r.status == 1);
  CHECK(r.out == "alice: 3 of 3\nbob: 1 of 3\ncarol: 2 of 3 (" + sheet +
                     ": row 4, column C \"gouraud.I_P\": not a number: \"4.4x\")\n"
                     "dave: 0 of 3\n" +
                     sheet + ": not marked: row 6, column A \"student\": no student id\n");
  // The rule for a repeated mistake (checking.repeated_mistake, "once" by default) is a column of its own.
  CHECK(read(grades) ==
        "student,file,score,max,repeated_mistake,flat.I_P,gouraud.I_P,phong.I_P,error\n"
        "alice," +
            sheet +
            ":2,3,3,once,correct,correct,correct,\n"
            "bob," +
            sheet +
            ":3,1,3,once,correct,incorrect,missing,\n"
            "carol," +
            sheet + ":4,2,3,once,correct,incorrect,correct,\"" + sheet +
            ": row 4, column C \"\"gouraud.I_P\"\": not a number: \"\"4.4x\"\"\"\n"
            "dave," +
            sheet + ":5,0,3,once,missing,missing,missing,\n" + sheet + "," + sheet + ",,,once,,,,\"" + sheet +
            ": row 6, column A \"\"student\"\": no student id\"\n");
  // Carol's report: the step she wrote n/a for is incorrect, quoting it, and loses its mark.
  const std::string carol_csv = dir.write("carol.csv", "student,flat.I_P,gouraud.I_P,phong.I_P\ncarol,3.86,n/a,4.49\n");
  const CliResult carol = run({"check", kRogers, carol_csv, "--format", "json"});
  CHECK(carol.status == 1);
  const nlohmann::json report = nlohmann::json::parse(carol.out);
  CHECK(report["student"] == "carol");
  CHECK(report["score"] == 2);
  CHECK(report["max"] == 3);
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& v : report["verdicts"]) by_id[v["id"]] = v;
  REQUIRE(by_id.size() == 3);
  CHECK(by_id["gouraud.I_P"]["status"] == "incorrect");
  CHECK(by_id["gouraud.I_P"]["message"] == "Not a number: \"n/a\".");
  CHECK(by_id["gouraud.I_P"]["given"] == "n/a");
  CHECK(by_id["gouraud.I_P"]["credit"] == 0);
  CHECK(by_id["gouraud.I_P"]["marks"] == 1);
  CHECK(by_id["flat.I_P"]["status"] == "correct");
  CHECK(by_id["phong.I_P"]["status"] == "correct");
  // The same class with ";" and decimal commas gives the same marks.
  const std::string semi = dir.write("semi.csv",
                                     "student;flat.I_P;gouraud.I_P;phong.I_P\r\n"
                                     "alice;3,86;4,47;4,49\r\nbob;3,86;4,60;\r\n");
  const CliResult s = run({"check", kRogers, semi, "--gradebook", dir.file("semi-grades.csv")});
  CHECK(s.out == "alice: 3 of 3\nbob: 1 of 3\n");
  // Without a gradebook, a spreadsheet of one row is one report, as its JSON would be.
  const std::string one = dir.write("one.csv", "student,flat.I_P,gouraud.I_P,phong.I_P\nalice,3.86,4.47,4.49\n");
  const std::string json = dir.write(
      "one.json", R"({"student": "alice", "answers": {"flat.I_P": 3.86, "gouraud.I_P": 4.47, "phong.I_P": 4.49}})");
  const CliResult from_csv = run({"check", kRogers, one, "--format", "json"});
  const CliResult from_json = run({"check", kRogers, json, "--format", "json"});
  CHECK(from_csv.status == 0);
  nlohmann::json a = nlohmann::json::parse(from_csv.out), b = nlohmann::json::parse(from_json.out);
  CHECK(a["file"] == one + ":2");
  a.erase("file");
  b.erase("file");
  CHECK(a == b);
  CHECK(run({"check", kRogers, sheet}).err ==
        "shadestep: " + sheet + " holds 5 rows of answers: give --gradebook FILE to write their marks to\n");
  // A header that does not fit is the file's error: nothing is marked, nothing written.
  const std::string bad = dir.write("bad.csv", "student,flat.N_P\nann,1\n");
  const CliResult h = run({"check", kRogers, bad, "--gradebook", dir.file("bad-grades.csv")});
  CHECK(h.status == 2);
  CHECK_FALSE(fs::exists(dir.file("bad-grades.csv")));
}

TEST_CASE("check --variants marks each row of a spreadsheet against its student's variant", "[answers-csv][vary]") {
  TempDir dir;
  const std::string roster = dir.write("roster.csv", "student\nann\nbob\n");
  REQUIRE(
      run({"vary", source_path("examples/vary/rogers-surface.json"), "--roster", roster, "--out-dir", dir.file("v")})
          .status == 0);
  // Each hands in ann's key to 2 places; zed has no variant. The marks must be those of the
  // same answers as JSON files.
  const Problem ann = load_problem(dir.file("v/rogers-surface-ann.json"));
  const Derivation key = solve(ann);
  std::vector<double> values;
  for (const auto& [t, q] : key.results()) values.push_back(std::round(key.quantity(q).value.num() * 100) / 100);
  REQUIRE(values.size() == 3);
  std::string csv = "student,flat.I_P,gouraud.I_P,phong.I_P\n";
  fs::create_directories(dir.file("json"));
  for (const char* who : {"ann", "bob", "zed"}) {
    csv += fmt::format("{},{},{},{}\n", who, values[0], values[1], values[2]);
    dir.write(std::string("json/") + who + ".json",
              nlohmann::json{{"student", who},
                             {"answers", {{"flat", values[0]}, {"gouraud", values[1]}, {"phong", values[2]}}}}
                  .dump());
  }
  const std::string sheet = dir.write("class.csv", csv);
  const CliResult from_csv = run({"check", "--variants", dir.file("v"), sheet, "--gradebook", dir.file("g1.csv")});
  const CliResult from_json =
      run({"check", "--variants", dir.file("v"), dir.file("json"), "--gradebook", dir.file("g2.csv")});
  CHECK(from_csv.status == 1);
  CHECK(from_csv.out.rfind("ann: 3 of 3\nbob: ", 0) == 0);
  CHECK(from_csv.out.find(sheet + ": not marked: row 4: student \"zed\" has no variant in " + dir.file("v") + "\n") !=
        std::string::npos);
  // Line by line, the scores and verdicts are the JSON's (the file column aside).
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
      out.push_back(text.substr(start, end - start));
    return out;
  };
  const auto g1 = lines(read(dir.file("g1.csv"))), g2 = lines(read(dir.file("g2.csv")));
  REQUIRE(g1.size() == 4);
  REQUIRE(g2.size() == 4);
  CHECK(g1[0] == g2[0]);
  for (size_t i = 1; i < 3; ++i) {
    auto after_file = [](const std::string& row) { return row.substr(row.find(',', row.find(',') + 1)); };
    CHECK(g1[i].substr(0, g1[i].find(',')) == g2[i].substr(0, g2[i].find(',')));
    CHECK(after_file(g1[i]) == after_file(g2[i]));
  }
}

namespace {

// Each verdict's status of a `check --format json` report, by id.
std::map<std::string, std::string> statuses_of(const CliResult& r) {
  INFO(r.err);
  CHECK(r.err.empty());
  std::map<std::string, std::string> out;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  for (const auto& v : report["verdicts"]) out[v["id"]] = v["status"];
  return out;
}

}  // namespace

// Issue 28: every id `solve --format json` lists, the scan-line table's rows and their
// vectors among them, is a column of a spreadsheet (as blank writes its columns:
// answer_columns) that check reads as it reads the same answer in JSON. The key's own values,
// handed back at full precision, are each correct; phong.N[4,7] (a pixel of the table, no step
// of the derivation) given 0.5 off in its x is incorrect, in both.
TEST_CASE("every id solve lists is a spreadsheet column, a scan-table vector in three", "[answers-csv][cli]") {
  const std::string problem = source_path("problems/rogers-scanlines.json");
  const CliResult solved = run({"solve", problem, "--format", "json"});
  REQUIRE(solved.status == 0);
  const nlohmann::json steps = nlohmann::json::parse(solved.out)["steps"];
  std::string header = "student", row = "ann", wrong = "ann";
  nlohmann::json answers = nlohmann::json::object(), wrong_answers;
  size_t vectors_in_table = 0;
  for (const auto& step : steps) {
    const std::string id = step["id"];
    const ValueKind kind = step["kind"] == "vector" ? ValueKind::Vector : ValueKind::Number;
    if (kind == ValueKind::Vector && id.find('[') != std::string::npos) ++vectors_in_table;
    answers[id] = step["value"];
    const std::vector<std::string> columns = answer_columns(id, kind);
    REQUIRE(columns.size() == (kind == ValueKind::Vector ? 3u : 1u));
    for (size_t i = 0; i < columns.size(); ++i) {
      header += "," + csv_field(columns[i]);
      const double v = kind == ValueKind::Vector ? step["value"][i].get<double>() : step["value"].get<double>();
      row += fmt::format(",{}", v);
      wrong += fmt::format(",{}", id == "phong.N[4,7]" && i == 0 ? v + 0.5 : v);
    }
  }
  CHECK(vectors_in_table > 50);  // the table's normals: phong.N_BA[7], …, phong.N[4,7], …
  wrong_answers = answers;
  wrong_answers["phong.N[4,7]"][0] = answers["phong.N[4,7]"][0].get<double>() + 0.5;
  TempDir dir;
  const std::string csv = dir.write("ann.csv", header + "\n" + row + "\n");
  const std::string json = dir.write("ann.json", nlohmann::json{{"student", "ann"}, {"answers", answers}}.dump());
  const auto from_csv = statuses_of(run({"check", problem, csv, "--format", "json"}));
  const auto from_json = statuses_of(run({"check", problem, json, "--format", "json"}));
  CHECK(from_csv.size() == steps.size());
  CHECK(from_csv == from_json);
  for (const auto& [id, status] : from_csv) {
    INFO(id);
    CHECK(status == "correct");
  }
  const std::string csv_wrong = dir.write("wrong.csv", header + "\n" + wrong + "\n");
  const std::string json_wrong =
      dir.write("wrong.json", nlohmann::json{{"student", "ann"}, {"answers", wrong_answers}}.dump());
  const auto wrong_csv = statuses_of(run({"check", problem, csv_wrong, "--format", "json"}));
  CHECK(wrong_csv.at("phong.N[4,7]") == "incorrect");
  CHECK(wrong_csv == statuses_of(run({"check", problem, json_wrong, "--format", "json"})));
  // A table's vector is a vector: in three columns, ending as a vector's do.
  const Marker marker(load_problem(problem));
  CHECK(marker.table_entry_kind("phong.N[4,7]") == ValueKind::Vector);
  CHECK(marker.table_entry_kind("gouraud.I[4,7]") == ValueKind::Number);
  CHECK_FALSE(marker.table_entry_kind("phong.N[99,7]"));
  auto header_error = [&](const std::string& text) {
    try {
      AnswersTable(dir.write("h.csv", text)).check_columns(marker);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(dir.path.string().size() + 1);
    }
    return std::string();
  };
  CHECK(header_error("student,\"phong.N[4,7]\"\n") ==
        "h.csv: row 1, column B \"phong.N[4,7]\": \"phong.N[4,7]\" is a vector: give it in three columns, "
        "phong.N[4,7].x, phong.N[4,7].y and phong.N[4,7].z");
  CHECK(header_error("student,\"phong.N[4,7].x\",\"phong.N[4,7].y\"\n") ==
        "h.csv: row 1, column B \"phong.N[4,7].x\": no column \"phong.N[4,7].z\" beside it");
  CHECK(header_error("student,\"phong.N[4,7].r\",\"phong.N[4,7].g\",\"phong.N[4,7].b\"\n") ==
        "h.csv: row 1, column B \"phong.N[4,7].r\": \"phong.N[4,7]\" is a vector: its columns end in .x, .y and .z");
  CHECK(
      header_error("student,\"gouraud.I[4,7].x\"\n") ==
      "h.csv: row 1, column B \"gouraud.I[4,7].x\": \"gouraud.I[4,7]\" is a number: its column is \"gouraud.I[4,7]\"");
  CHECK(header_error("student,\"phong.N[99,7].x\"\n").empty());  // no entry of the table: an unknown step
  // A table entry's cell that holds no number costs that entry alone.
  const std::string bad = dir.write(
      "bad.csv",
      fmt::format("student,\"phong.N[4,7].x\",\"phong.N[4,7].y\",\"phong.N[4,7].z\",gouraud\nann,-,0.26,0.95,{}\n",
                  answers["gouraud.I_P"].get<double>()));
  const auto bad_statuses = statuses_of(run({"check", problem, bad, "--format", "json"}));
  CHECK(bad_statuses.size() == 3);  // and phong.I_P missing
  CHECK(bad_statuses.at("phong.N[4,7]") == "incorrect");
  CHECK(bad_statuses.at("gouraud.I_P") == "correct");
}
