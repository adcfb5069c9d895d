// The `check` subcommand: marks students' answers against a problem's derivation.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "check/render_check.h"
#include "cli/output_file.h"
#include "problem/limits.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace shadestep {

struct CheckArgs {
  enum class Format { Markdown, Json, Latex, Pdf };  // of the report
  std::string problem;
  std::vector<std::string> submissions;  // answer files, or folders of *.json
  Format format = Format::Markdown;
  std::string output;
  std::string tolerance;
  std::string gradebook;
  std::string variants;           // --variants DIR: mark each submission against its student's variant
  std::string out_dir;            // --out-dir DIR: a report per submission, DIR/STUDENT.EXT
  std::string moodle_responses;   // --moodle-responses FILE: a Moodle quiz's Responses report
  bool moodle_gradebook = false;  // --gradebook-format moodle: for Moodle's grade import
  enum class Attempts { Highest, First, Last };
  Attempts attempts = Attempts::Highest;       // --attempts: which of a user's finished attempts counts
  bool decimal_comma = false;                  // --decimal-comma: the attempts' language writes 1,20
  bool hide_expected = false;                  // --hide-expected: reports of hints (Detail::Hints)
  size_t max_output = kMaxOutputBytes;         // --max-output
  const CLI::Option* format_option = nullptr;  // given or not (else -o FILE's extension picks it)
};

// Adds `check PROBLEM ANSWERS… [--format md|json] [-o OUT] [--tolerance SPEC] [--gradebook CSV]
// [--max-output BYTES]`, or `check --variants DIR ANSWERS… --gradebook CSV`.
void add_check(CLI::App& app, CheckArgs& args);

// Runs it: 0 when every required step of every submission is correct or follow-through,
// 1 otherwise. Bad input throws InputError, a misuse of the options UsageError (exit 2).
// Lines for the lecturer (warn_indistinct: a step that cannot tell a named mistake from the
// right answer) go to err, once per problem or variant.
int run_check(CheckArgs args, std::ostream& out, std::ostream& err);

// A marked submission, and the marker that marked it (for its report).
struct Marked {
  Report report;
  const Marker* marker = nullptr;
};

// The report of one submission in the --format asked for (a PDF's bytes, typeset for output).
std::string report_content(const CheckArgs& a, const Marker& marker, const Report& report, const std::string& output);

// What a report is named in --out-dir: the student id made safe for a file name as `vary`
// makes it (vary/roster.h), or, with no student, the file's stem made so.
std::string report_stem(const std::string& student, const std::string& file);

// The reports of --out-dir DIR, one per submission, DIR/STEM.EXT, each written as its
// submission is marked. Two submissions whose reports would be one file (ignoring case) are
// refused before any is marked. Unless commit() is reached, the reports written are removed
// again, so that a run that fails leaves none.
class ReportFiles {
 public:
  // names: the (student, file) of every submission to be marked; inputs: the files read,
  // which no report may overwrite. Does nothing without --out-dir.
  ReportFiles(const CheckArgs& a, const std::vector<std::pair<std::string, std::string>>& names,
              const std::vector<std::string>& inputs);
  ~ReportFiles();
  ReportFiles(const ReportFiles&) = delete;
  ReportFiles& operator=(const ReportFiles&) = delete;
  bool on() const { return !dir_.empty(); }
  void write(const Marker& marker, const Report& report);
  void commit() { written_.clear(); }

 private:
  const CheckArgs& args_;
  std::string dir_, extension_;
  InputFiles inputs_;
  std::vector<std::string> written_;
};

// The (student, file) of each submission in files, for ReportFiles: a JSON file's "student"
// (none when it cannot be read: it is an error row, with no report), each row of a
// spreadsheet.
std::vector<std::pair<std::string, std::string>> submission_names(const std::vector<std::string>& files);

// Adds one submission's row to a gradebook: from the report `mark` gives, or, when it throws
// an InputError, a row that says why. Writes the row's line to out ("ann: 2 of 3", or "FILE:
// not marked: …"), its report to `reports` (when on), and clears all_passed for a row that is
// not all correct. The report is not kept.
void gradebook_row(Gradebook& book, const std::string& file, const std::function<Marked()>& mark, ReportFiles& reports,
                   std::ostream& out, bool& all_passed);

// What the reports and the gradebook are marked for: a report's words only when a report is written.
inline Detail detail_for(const CheckArgs& a) {
  return a.out_dir.empty() ? Detail::Gradebook : a.hide_expected ? Detail::Hints : Detail::Report;
}

// A gradebook for Moodle's grade import when --gradebook-format moodle asks for one.
std::optional<MoodleGrades> moodle_grades(const CheckArgs& a, const std::string& identity, double quiz_grade = 0);

// Writes one report to -o, or to out when -o is "" or "-"; inputs may not be overwritten.
void write_report(const CheckArgs& a, const Marker& marker, const Report& report,
                  const std::vector<std::string>& inputs, std::ostream& out);

// `check --moodle-responses FILE [PROBLEM | --variants DIR] --gradebook CSV` (cli_moodle.cpp).
int run_check_moodle(const CheckArgs& a, std::ostream& out, std::ostream& err);

}  // namespace shadestep
