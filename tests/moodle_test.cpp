#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include "check/answers.h"
#include "check/moodle_bank.h"
#include "check/moodle_responses.h"
#include "cli/cli.h"
#include "derive/solver.h"
#include "render/render_moodle.h"
#include "test_support.h"
#include "text/quote.h"
#include "text/xml.h"

using namespace shadestep;

namespace {

using shadestep::testing::CliResult;
using shadestep::testing::kRogers;

// What Moodle's Cloze parser does to a sub-question's feedback once it has found its end
// (question/type/multianswer/questiontype.php): html_entity_decode, for the references this
// writer uses (&amp; and &#N;), then \} to } and \# to #.
std::string moodle_decodes(const std::string& raw) {
  std::string out;
  for (size_t i = 0; i < raw.size();) {
    if (raw.compare(i, 5, "&amp;") == 0) {
      out += '&';
      i += 5;
    } else if (raw.compare(i, 2, "&#") == 0 && raw.find(';', i) != std::string::npos) {
      const size_t end = raw.find(';', i);
      out += static_cast<char>(std::stoi(raw.substr(i + 2, end - i - 2)));
      i = end + 1;
    } else {
      out += raw[i++];
    }
  }
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\\}", "}"}, {"\\#", "#"}}) {
    for (size_t at = 0; (at = out.find(from, at)) != std::string::npos;) out.replace(at, from.size(), to);
  }
  return out;
}

// The bank's XML with the XML's escaping undone, then the Cloze text's braces: the HTML Moodle shows.
std::string shown(std::string xml) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                 {"&gt;", ">"},
                                 {"&amp;", "&"},
                                 {"&#123;", "{"},
                                 {"&#125;", "}"}}) {
    for (size_t at = 0; (at = xml.find(from, at)) != std::string::npos; at += to.size())
      xml.replace(at, from.size(), to);
  }
  return xml;
}

Problem load_file(const std::string& path) {
  std::ifstream in(path);
  return parse_problem(nlohmann::json::parse(in), path);
}

// The answer Moodle gives x in a box: the first whose interval, as Moodle stores and compares
// it, holds x (qtype_numerical_question::get_matching_answer); null for none.
const MoodleAnswer* first_match(const MoodleBox& box, double x) {
  for (const auto& a : box.answers) {
    if (moodle_accepts(cloze_range(a.lo, a.hi)).contains(x)) return &a;
  }
  return nullptr;
}

// Numbers across each answer of a box, 1e-9 of their size inside and outside its ends and
// each of the checker's (the mistakes' values and ranges), and the accepted range's own ends;
// within 1e-11 of an end as written none (there the outward rounding, at most 1e-12, decides).
std::vector<double> probes(const MoodleBox& box, const Marker& marker, const std::string& id) {
  std::vector<double> at, written;
  for (const auto& a : box.answers) {
    const Interval m = moodle_accepts(cloze_range(a.lo, a.hi));
    written.insert(written.end(), {m.lo, m.hi});
    for (double t : {0.1, 0.5, 0.9}) at.push_back(a.lo + t * (a.hi - a.lo));
  }
  for (const auto& m : marker.mistaken_values(id)) at.insert(at.end(), {m.value[0], m.named[0].lo, m.named[0].hi});
  at.insert(at.end(), written.begin(), written.end());
  std::vector<double> out{box.answers[0].lo, box.answers[0].hi};
  for (double x : at) {
    const double e = 1e-9 * std::max(1.0, std::fabs(x));
    for (double y : {x - e, x, x + e}) {
      const bool clear = std::all_of(written.begin(), written.end(),
                                     [y](double w) { return std::fabs(y - w) > 1e-11 * std::max(1.0, std::fabs(w)); });
      if (clear && std::fabs(y) <= 1e9) out.push_back(y);
    }
  }
  return out;
}

// Every number probed in every box of a number (not a vector's) of the problem's bank: the
// marks and the message Moodle gives it are check's for the step handed in alone (none where
// check names no mistake, or a pair, which the bank does not write). The disagreements.
std::vector<std::string> disagreements(const Problem& problem) {
  const Marker marker(problem);
  const MoodleQuestion q = moodle_question(marker, "c");
  std::vector<std::string> out;
  for (size_t i = 0; i < q.steps.size(); ++i) {
    const std::string& id = marker.rules().required[i];
    if (q.steps[i].boxes.size() != 1) continue;
    const MoodleBox& box = q.steps[i].boxes[0];
    for (double x : probes(box, marker, id)) {
      const Submission sub = parse_submission({{"answers", {{id, x}}}}, "a.json", marker.key(), problem.point.name);
      const Report report = marker.mark(sub);
      const Verdict& v = report.verdicts.at(0);
      const MoodleAnswer* hit = first_match(box, x);
      const bool ok = v.status == Status::Correct ? hit && hit->percent == 100
                      : v.mistake && !v.also      ? hit && hit->percent == 0 && hit->feedback == v.message
                                                  : hit == nullptr;
      if (!ok) {
        out.push_back(fmt::format("{} {} = {}: Moodle {}, check {}", problem.file, id, x,
                                  hit ? hit->feedback : "nothing", v.message));
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("cloze_range writes a range rounded outward, at the fewest places, as Moodle stores it", "[moodle]") {
  // 3.894 ± 0.0075 widened by 1e-9 each side, ends as doubles: no float noise.
  const ClozeRange r = cloze_range(3.894 - 0.007500001, 3.894 + 0.007500001);
  CHECK(r.value == "3.894");
  CHECK(r.tolerance == "0.007500001");
  CHECK(cloze_range(4.599999995355837, 4.7413400046441625).value == "4.67067");
  CHECK(cloze_range(4.599999995355837, 4.7413400046441625).tolerance == "0.070670004645");
  CHECK(cloze_range(2, 2).value == "2");
  CHECK(cloze_range(2, 2).tolerance == "0");
  CHECK(cloze_range(-0.0, 0.0).value == "0");
  CHECK(cloze_range(1000, 3000).value == "2000");
  CHECK(cloze_range(1000, 3000).tolerance == "1000");
  // What Moodle accepts holds the range, ends and all, and at most 1e-11 of its size more.
  for (const auto& [lo, hi] : {std::pair(0.1 + 0.2, 0.7), std::pair(-1e9, -999999999.5), std::pair(1e-7, 1.0000001e-7),
                               std::pair(-0.012345678901234, 0.0), std::pair(143470.91999999998, 143470.92000000001)}) {
    const Interval m = moodle_accepts(cloze_range(lo, hi));
    const double size = std::max({1.0, std::fabs(lo), std::fabs(hi)});
    CHECK(m.lo <= lo);
    CHECK(hi <= m.hi);
    CHECK(lo - m.lo <= 1e-11 * size);
    CHECK(m.hi - hi <= 1e-11 * size);
  }
}

TEST_CASE("moodle_accepts keeps 14 significant digits and adds 1e-14 of the value, as Moodle does", "[moodle]") {
  // get_tolerance_interval: 3.8939 ± (0.005 + 1e-14 · 3.8939).
  const Interval a = moodle_accepts({"3.8939", "0.005"});
  CHECK(a.lo == 3.8939 - (0.005 + 1e-14 * 3.8939));
  CHECK(a.hi == 3.8939 + (0.005 + 1e-14 * 3.8939));
  // 2.00000000000004 has 15 digits: stored as 2, it then rejects itself.
  const Interval b = moodle_accepts({"2.00000000000004", "0"});
  CHECK(b.contains(2.0));
  CHECK(!b.contains(2.00000000000004));
}

TEST_CASE("the bank's answers name what check names for every number probed, in Moodle's order", "[moodle]") {
  // rogers-blinn's phong.I_P: 4.742 lies past the accepted range's top, in the range of
  // no-renormalize, whose value (4.62) the accepted range holds: it cannot be told from the
  // key, so it is named nowhere (issue 28), in the bank as in check.
  const Problem blinn = load_file(SHADESTEP_SOURCE_DIR "/problems/rogers-blinn.json");
  {
    const Marker marker(blinn);
    const MoodleQuestion q = moodle_question(marker, "c");
    const auto& required = marker.rules().required;
    const size_t at = std::find(required.begin(), required.end(), "phong.I_P") - required.begin();
    REQUIRE(at < required.size());
    const MoodleAnswer* hit = first_match(q.steps[at].boxes[0], 4.742);
    CHECK((hit == nullptr || (hit->percent == 0 && hit->feedback.rfind("You used the interpolated normal", 0) != 0)));
    for (const auto& mv : marker.mistaken_values("phong.I_P")) CHECK(mv.mistake != Mistake::NoRenormalize);
  }
  std::vector<Problem> problems{load_file(kRogers), blinn, load_file(SHADESTEP_SOURCE_DIR "/problems/two-lights.json")};
  shadestep::testing::TempDir dir;
  REQUIRE(shadestep::testing::run({"vary", SHADESTEP_SOURCE_DIR "/examples/vary/rogers-surface.json", "--count", "6",
                                   "--out-dir", dir.path.string()})
              .status == 0);
  for (const auto& entry : std::filesystem::directory_iterator(dir.path))
    problems.push_back(load_file(entry.path().string()));
  for (const Problem& p : problems) {
    const std::vector<std::string> wrong = disagreements(p);
    INFO(p.file << ": " << wrong.size() << " disagreements" << (wrong.empty() ? "" : ", the first " + wrong[0]));
    CHECK(wrong.empty());
  }
}

TEST_CASE("a box names a mistake once, or over stretches apart where check's choice interleaves", "[moodle]") {
  int once = 0;
  for (const char* name : {"rogers-surface", "rogers-blinn", "two-lights", "rogers-scanlines"}) {
    const Marker marker(load_file(std::string(SHADESTEP_SOURCE_DIR "/problems/") + name + ".json"));
    for (const auto& s : moodle_question(marker, "c").steps) {
      for (const auto& box : s.boxes) {
        std::map<std::string, std::vector<std::pair<double, double>>> by;
        for (size_t i = 1; i < box.answers.size(); ++i)
          by[box.answers[i].feedback].emplace_back(box.answers[i].lo, box.answers[i].hi);
        once += by.size() == box.answers.size() - 1;
        for (auto& [message, spans] : by) {
          std::sort(spans.begin(), spans.end());
          for (size_t i = 1; i < spans.size(); ++i) CHECK(spans[i - 1].second < spans[i].first);
        }
      }
    }
  }
  CHECK(once > 0);
  // rogers-blinn's phong.I_P named no-renormalize twice, cut about the accepted range: now once.
  const Marker blinn(load_file(SHADESTEP_SOURCE_DIR "/problems/rogers-blinn.json"));
  const MoodleQuestion q = moodle_question(blinn, "c");
  const MoodleBox& box = q.steps.back().boxes[0];
  std::set<std::string> seen;
  for (size_t i = 1; i < box.answers.size(); ++i) CHECK(seen.insert(box.answers[i].feedback).second);
}

TEST_CASE("each box is labelled with its step's words and symbol, not the solution's sentence", "[moodle]") {
  const Problem p = load_file(kRogers);
  const std::string xml = shown(moodle_bank({p}));
  CHECK(xml.find("<b>1.</b> Flat: intensity at P, \\(I_{P} =\\)") != std::string::npos);
  CHECK(xml.find("<b>2.</b> Gouraud: intensity at P, \\(I_{P} =\\)") != std::string::npos);
  CHECK(xml.find("<b>3.</b> Phong: intensity at P, \\(I_{P} =\\)") != std::string::npos);
  // No step's sentence is in the question text (it is in the general feedback, the solution).
  const std::string text = xml.substr(0, xml.find("<generalfeedback"));
  const Derivation d = solve(p);
  for (const auto& s : d.steps()) {
    const std::string words = s.title.substr(0, 30);
    if (words.size() == 30 && html_escape(words) == words) CHECK(text.find(words) == std::string::npos);
  }
  CHECK(text.find("An average of unit vectors") == std::string::npos);
}

TEST_CASE("cloze_feedback writes what ends or escapes a feedback as references", "[moodle]") {
  CHECK(cloze_feedback("a}b~c{d") == "a&#125;b&#126;c&#123;d");
  CHECK(cloze_feedback("\\(I_{P}\\)") == "&#92;(I_&#123;P&#125;&#92;)");
  CHECK(cloze_feedback("&lt;b&gt; #1") == "&amp;lt;b&amp;gt; #1");
  // A \ before } or #: Moodle would turn \} into }, so the } stays a reference after decoding.
  CHECK(cloze_feedback("\\}") == "&#92;&amp;#125;");
  CHECK(cloze_feedback("\\#") == "&#92;&amp;#35;");
  // No raw ~ or } is left to end the feedback early, and no \ to escape the sub-question's own }.
  const std::string hostile = "}#~/\"\\ &lt;&amp;&gt; ]]&gt; {1:NUMERICAL:=5} {#1} \\} \\# \\text{a\\}b} \\";
  const std::string raw = cloze_feedback(hostile);
  CHECK(raw.find_first_of("~}{\\") == std::string::npos);
  // Moodle's decoding gives the HTML back, character for character; the \} became \&#125;,
  // which a browser shows as \}.
  std::string expected = hostile;
  for (size_t at = 0; (at = expected.find("\\}", at)) != std::string::npos; at += 7)
    expected.replace(at, 2, "\\&#125;");
  for (size_t at = 0; (at = expected.find("\\#", at)) != std::string::npos; at += 6) expected.replace(at, 2, "\\&#35;");
  CHECK(moodle_decodes(raw) == expected);
}

TEST_CASE("cloze_text keeps the problem's braces from opening a sub-question", "[moodle]") {
  CHECK(cloze_text("{1:NUMERICAL:=5} {#1}") == "&#123;1:NUMERICAL:=5&#125; &#123;#1&#125;");
  CHECK(cloze_text("a ~ # \\ b") == "a ~ # \\ b");  // outside a sub-question these mean nothing
}

TEST_CASE("html_escape escapes markup and drops control characters", "[moodle]") {
  CHECK(html_escape("<&>\"'") == "&lt;&amp;&gt;&quot;'");
  CHECK(html_escape("a\x01"
                    "b\x03"
                    "c\nd\te") == "abc\nd\te");
}

TEST_CASE("base64 gives RFC 4648's test vectors", "[moodle]") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
  CHECK(base64(std::string("\xff\x00\x80", 3)) == "/wCA");  // 11111111 00000000 10000000
}

TEST_CASE("cloze_number writes numbers as Moodle's NUMBER_REGEX reads them", "[moodle]") {
  const std::regex number(R"(-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?))");
  CHECK(cloze_number(0.5) == "0.5");
  CHECK(cloze_number(-0.0) == "0");
  CHECK(cloze_number(3.8939) == "3.8939");
  for (double x : {1e-7, -2.5e20, 143470.91999999998, 1.0 / 3}) {
    CHECK(std::regex_match(cloze_number(x), number));
    CHECK(std::stod(cloze_number(x)) == x);  // round trip
  }
}

TEST_CASE("Moodle marks are checking's weights scaled to whole numbers", "[moodle]") {
  std::ifstream in(kRogers);
  nlohmann::json j = nlohmann::json::parse(in);
  // flat 0.25, gouraud 1, the vector phong.Nhat_P 1 over three boxes: scaled by 12, 3, 12, 4 4 4.
  j["checking"] = {{"required", {"flat", "gouraud", "phong.Nhat_P"}}, {"weights", {{"flat", 0.25}}}};
  const Marker marker(parse_problem(j, "rogers.json"));
  const MoodleQuestion q = moodle_question(marker, "rogers");
  std::vector<int> marks;
  for (const auto& s : q.steps) {
    for (const auto& b : s.boxes) marks.push_back(b.marks);
  }
  CHECK(marks == std::vector<int>{3, 12, 4, 4, 4});
  // Each box's right answer is the checker's accepted range of that component.
  CHECK(q.steps[2].boxes[1].answers[0].lo == marker.accepted("phong.Nhat_P")[1].lo);
  CHECK(q.steps[2].boxes[1].answers[0].hi == marker.accepted("phong.Nhat_P")[1].hi);
  CHECK(q.steps[0].boxes[0].answers[0].percent == 100);
}

TEST_CASE("solve --format moodle refuses the options of documents, in one line", "[moodle][cli]") {
  const std::string message =
      "shadestep: --format moodle writes a question bank: --part, --figures, --pictures, --template, --title, "
      "--course and --date are not for it\n";
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--part", "statement"},
                                                {"--figures", "figs"},
                                                {"--title", "T"},
                                                {"--template", "x"}}) {
    std::vector<std::string> args{"solve", kRogers, "--format", "moodle"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = shadestep::testing::run(args);
    CHECK(r.status == 2);
    CHECK(r.err == message);
    CHECK(r.out.empty());
  }
}

TEST_CASE("solve --format moodle --out-dir writes STEM.xml, and a bad problem is one line", "[moodle][cli]") {
  shadestep::testing::TempDir dir;
  const std::string bad = (dir.path / "bad.json").string();
  std::ofstream(bad) << R"({"title": "x"})";
  const CliResult r =
      shadestep::testing::run({"solve", kRogers, bad, "--format", "moodle", "--out-dir", (dir.path / "out").string()});
  CHECK(r.status == 2);
  CHECK(std::filesystem::exists(dir.path / "out" / "rogers-surface.xml"));
  CHECK(!std::filesystem::exists(dir.path / "out" / "bad.xml"));
  const std::string err = shadestep::testing::without_notes(r.err);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK(err.rfind(bad + ": ", 0) == 0);
  const CliResult one = shadestep::testing::run({"solve", bad, "--format", "moodle"});
  CHECK(one.status == 2);
  CHECK(one.out.empty());
  CHECK(std::count(one.err.begin(), one.err.end(), '\n') == 1);
}

TEST_CASE("a problem from standard input is in a category named after its title, / doubled", "[moodle]") {
  std::ifstream in(kRogers);
  nlohmann::json j = nlohmann::json::parse(in);
  j["title"] = "Week 7/Rogers & <co>";
  const std::string xml = moodle_bank({parse_problem(j, "<stdin>")});
  CHECK(xml.find("<category><text>$course$/top/Week 7//Rogers &amp; &lt;co&gt;</text></category>") !=
        std::string::npos);
  CHECK(xml.find("<name><text>Week 7/Rogers &amp;amp; &amp;lt;co&amp;gt;</text></name>") != std::string::npos);
}

TEST_CASE("the variants of one template share its category, each question named with its student", "[moodle][vary]") {
  std::ifstream in(kRogers);
  nlohmann::json j = nlohmann::json::parse(in);
  std::vector<Problem> variants;
  for (const char* student : {"ann", "bob"}) {
    j["variant"] = {{"template", "week7-rogers.json"}, {"seed", 1}, {"student", student}};
    variants.push_back(parse_problem(j, std::string("out/week7-rogers-") + student + ".json"));
  }
  const std::string xml = moodle_bank(variants);
  const std::string category = "<category><text>$course$/top/week7-rogers</text></category>";
  const size_t first = xml.find(category);
  REQUIRE(first != std::string::npos);
  CHECK(xml.find(category, first + 1) == std::string::npos);  // one category for both
  CHECK(xml.find("<name><text>Rogers' four-plane surface (ann)</text></name>") != std::string::npos);
  CHECK(xml.find("<name><text>Rogers' four-plane surface (bob)</text></name>") != std::string::npos);
  // Each question's text begins with whose variant it is, for the quiz's responses report.
  CHECK(shown(xml).find("<text><p>Variant: ann \xc2\xb7 template: week7-rogers</p>\n") != std::string::npos);
  CHECK(shown(xml).find("<text><p>Variant: bob \xc2\xb7 template: week7-rogers</p>\n") != std::string::npos);
  // A plain problem has no such line.
  CHECK(moodle_bank({load_file(kRogers)}).find("Variant:") == std::string::npos);
}

TEST_CASE("a scan-line problem's bank holds the table's first steps, neither its token nor a Markdown table",
          "[moodle]") {
  std::ifstream in(SHADESTEP_SOURCE_DIR "/problems/rogers-scanlines.json");
  const std::string xml = moodle_bank({parse_problem(nlohmann::json::parse(in), "rogers-scanlines.json")});
  CHECK(xml.find("ShadestepScanTable") == std::string::npos);
  CHECK(xml.find("| y |") == std::string::npos);
  CHECK(xml.find("\\Delta x_{\\mathrm{BA}}") != std::string::npos);  // scan.dx_BA, a first step
  CHECK(xml.find("\\[\\[") == std::string::npos);                    // each display equation opened once
}

// Issue 28: a Responses download's rows are a spreadsheet's (the question text, with its
// line breaks, is one cell); a part that is no number costs its step alone, the attempt's
// other parts marked; the student's name and each number as typed are kept for the report.
TEST_CASE("a Moodle attempt's part that is no number is marked incorrect, the rest as ever", "[moodle]") {
  shadestep::testing::TempDir dir;
  // The simple problem: flat, Gouraud and Phong I_P are each 9.1, three boxes.
  const Marker marker(shadestep::testing::parse(shadestep::testing::simple_problem()));
  const std::string question = "\"One polygon\nVariant: ann · template: simple\n\nFind I_P.\"";
  const std::string file =
      dir.write("responses.csv",
                "\xEF\xBB\xBF"
                "Last name,First name,ID number,State,Grade/10.00,Question 1,Response 1\n"
                "Lee,Ann,s1,Finished,6.67," +
                    question + ",part 1: 9.10; part 2: n/a; part 3: 9.1\n" + "Rao,Dev,s2,Finished,0," + question +
                    ",\"part 1: 4,470.50; part 2: 1.5x10^-3; part 3: -\"\n");
  const MoodleResponses responses(file);
  REQUIRE(responses.rows() == 2);
  CHECK(responses.row(0) == 2);  // lines 2 to 5
  CHECK(responses.row(1) == 3);  // lines 6 to 9
  const Submission ann = responses.submission(0, marker, "s1");
  CHECK(ann.file == file + ":2");
  CHECK(ann.name == "Ann Lee");
  REQUIRE(ann.answers.size() == 2);
  CHECK(ann.answers[0].first == "flat.I_P");
  CHECK(ann.answers[1].first == "phong.I_P");
  REQUIRE(ann.bad.size() == 1);
  CHECK(ann.bad[0].id == "gouraud.I_P");
  CHECK(ann.bad[0].written == "n/a");
  CHECK(ann.bad[0].where == file + ": row 2, column G \"Response 1\": part 2");
  CHECK(ann.bad[0].why == "not a number: \"n/a\"");
  REQUIRE(ann.typed.size() == 2);
  CHECK(ann.typed[0].text(ann.answers[0].second, 0) == "9.10");
  const Report r = marker.mark(ann);
  CHECK(r.score == 2);
  CHECK(r.max == 3);
  CHECK(r.student_name == "Ann Lee");
  REQUIRE(r.verdicts.size() == 3);
  CHECK(r.verdicts[0].typed == std::vector<std::string>{"9.10"});
  CHECK(r.verdicts[2].id == "gouraud.I_P");
  CHECK(r.verdicts[2].status == Status::Incorrect);
  CHECK(r.verdicts[2].message == "Not a number: \"n/a\".");
  CHECK(r.verdicts[2].credit == 0);
  // Moodle's thousands separator and its exponent, as typed; a dash is no number.
  const Submission dev = responses.submission(1, marker, "s2");
  CHECK(dev.file == file + ":3");
  REQUIRE(dev.answers.size() == 2);
  CHECK(dev.answers[0].second.num() == 4470.5);
  CHECK(dev.answers[1].second.num() == Approx(1.5e-3).epsilon(1e-15));
  REQUIRE(dev.typed.size() == 2);
  CHECK(dev.typed[0].text(dev.answers[0].second, 0) == "4470.50");
  CHECK(dev.typed[0].texts.empty());  // 4470.5 at 2 places prints it back
  CHECK(dev.typed[1].texts == std::vector<std::string>{"1.5e-3", "", ""});
  REQUIRE(dev.bad.size() == 1);
  CHECK(dev.bad[0].where == file + ": row 3, column G \"Response 1\": part 3");
  CHECK(dev.bad[0].why == "not a number: \"-\"");
  std::string why;
  CHECK_FALSE(moodle_number("2e10", why));
  CHECK(why == "a number out of range (at most 1e9 in size): \"2e10\"");
}

// Issue 29: numbers as Moodle's numerical question reads them (apply_units in
// question/type/numerical/questiontype.php): every space removed, the exponent's forms, a
// separator at the end, and one comma alone as the attempt's language has it.
TEST_CASE("moodle_number reads what Moodle reads, and says when a comma was a thousands separator", "[moodle]") {
  const auto read = [](const char* text, bool comma = false) {
    std::string why, typed, note;
    const auto v = moodle_number(text, why, &typed, comma, &note);
    return std::tuple(v, typed, note);
  };
  CHECK(read("1.23X10^0") == std::tuple(std::optional(1.23), std::string("1.23e0"), std::string()));
  CHECK(std::get<0>(read("2.01 x 10^0")) == 2.01);
  CHECK(std::get<0>(read("- 0.15")) == -0.15);
  CHECK(std::get<0>(read("\xE2\x88\x92"
                         "0.15")) == -0.15);  // U+2212, the minus sign
  CHECK(read("0.44,") == std::tuple(std::optional(0.44), std::string("0.44"), std::string()));
  CHECK(std::get<0>(read(".5")) == 0.5);
  CHECK(std::get<0>(read("4.")) == 4.0);
  CHECK(std::get<0>(read("386 x 10^-2")) == Approx(3.86).epsilon(1e-15));
  // One comma alone: English reads thousands (and says so); a language that writes 1,20 a point.
  CHECK(read("4,47") == std::tuple(std::optional(447.0), std::string("447"),
                                   std::string("Read as 447: Moodle reads a comma as a thousands separator here.")));
  CHECK(read("4,47", true) == std::tuple(std::optional(4.47), std::string("4.47"), std::string()));
  // With a "." or several commas, every comma separates thousands, in either language.
  CHECK(std::get<0>(read("1,234,567", true)) == 1234567.0);
  CHECK(std::get<0>(read("1.234,5", true)) == 1.2345);
  CHECK(std::get<2>(read("4,470.50")).empty());
  for (const char* no : {"n/a", "-", "4.4x", "e5", "1e", "x10^2", ""}) {
    std::string why;
    CHECK_FALSE(moodle_number(no, why));
    CHECK(why == "not a number: " + quote(no));
  }
}

// Issue 29: the question cell as Moodle's download writes it (format_text: each line break
// three spaces, tags stripped), the attempt's state, and each slot's variant.
TEST_CASE("a Responses download's question text names its variant whatever follows, slot by slot", "[moodle]") {
  shadestep::testing::TempDir dir;
  const std::string file =
      dir.write("responses.csv",
                "\xEF\xBB\xBF"
                "Email address,Status,Question 1,Response 1,Question 2,Response 2\n"
                "a@x.example,Finished,\"Say hello. _____\",part 1: hello,"
                "\"Variant: s1 \xC2\xB7 template: rogers-surface      Polygon 1 lies in the plane \\(2z - 4 = 0\\)…\","
                "part 1: 3.86\n"
                "b@x.example,In progress,-,-,-,-\n"
                "c@x.example,-,-,-,-,-\n");
  const MoodleResponses responses(file);
  REQUIRE(responses.slots() == 2);
  CHECK(responses.has_question_text());
  CHECK_FALSE(responses.named_variant(0, 0));
  CHECK(responses.named_variant(0, 1) == std::pair<std::string, std::string>("s1", "rogers-surface"));
  CHECK(responses.only_slot(0) == 1);
  CHECK(responses.status(0) == "Finished");
  CHECK(responses.status(1) == "In progress");
  CHECK(responses.status(2) == "-");
  CHECK(responses.slot_number(1) == 2);
}
