// A marked submission as Markdown ("the marker's report"), as JSON ("shadestep-check/1"),
// and many of them as a gradebook CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "check/checker.h"

namespace shadestep {

std::string check_markdown(const Marker& marker, const Report& report);
nlohmann::json check_json(const Marker& marker, const Report& report);
// The report as a LaTeX document (article, amsmath, longtable), for pdflatex
// (render_check_latex.cpp: not in the self-check page's WebAssembly, which has no LaTeX).
std::string check_latex(const Marker& marker, const Report& report);

// The pieces the reports share.
namespace report_parts {
// Enough decimals to tell the ends of a range apart, at least base.
int range_decimals(const IntervalValue& r, int base);
// An accepted range in LaTeX math, and a student's number as they wrote it: as typed
// (Verdict::typed: "86.00", "1.5e-3" as 1.5 \times 10^{-3}), else its shortest form.
std::string range_latex(const IntervalValue& r, int decimals);
std::string typed_latex(const std::string& typed);
std::string given_latex(const Value& v, const std::vector<std::string>& typed = {});
// Who the answers are of: "Ann Lee (ann)" when the name is known, else the student id, else the file.
std::string student_words(const Report& report);
// The credit a verdict earned out of its marks, "0.5 / 1"; "" for a step that is not required.
std::string marks_text(const Verdict& v);
// A score to 3 decimals at most ("2", "1.5").
std::string score_text(double x);
}  // namespace report_parts

// The cells of the report's submission that hold no number, where each is and what is wrong,
// "; " between them ("" for none): `class.csv: row 4, column C "gouraud.I_P": not a number: "n/a"`.
// The gradebook's error column, and the line a gradebook prints for the submission.
std::string bad_cells_text(const Report& r);

// The columns of a gradebook for Moodle's grade import (Grades → Import → CSV): the header
// of the column that identifies each student, and the quiz's grade (the responses report's
// "Grade/10.00"), 0 when not known.
struct MoodleGrades {
  std::string identity = "ID number";
  double quiz_grade = 0;
};

// A required step's column in a gradebook: its id ("gouraud.I_A", or "2:gouraud.I_A" for
// question 2 of a quiz), and the step in words for a student ("Gouraud: intensity at A").
struct GradebookColumn {
  std::string id, words;
};

// A gradebook's CSV, written a row at a time as each submission is marked: student, file,
// score, max, repeated_mistake (the rule the marks were given by: "once" or "every"), the
// score of each question of a quiz ("question 1", …, when there are several), one verdict
// column per required step, error (why a submission could not be read, or which of its
// cells hold no number: bad_cells_text). A class's submissions, their reports and verdicts
// need not outlive their marking; only the text of the rows is kept. With `moodle`, the CSV
// Moodle's grade import takes: the identity (as it is, with no spreadsheet's formula guard,
// or Moodle would match no user), Score, Out of, the score scaled to the quiz's grade (when
// known), and Feedback (each required step's verdict in words); a submission that could not
// be marked has no row, since an empty grade would clear the student's grade there.
class Gradebook {
 public:
  explicit Gradebook(const Marker& columns, std::optional<MoodleGrades> moodle = std::nullopt);
  // questions: the number of a quiz's questions, whose scores have columns (0: one, with none).
  Gradebook(std::vector<GradebookColumn> columns, bool repeated_once, std::optional<MoodleGrades> moodle,
            size_t questions = 0);
  // identity: the student's in the Moodle form (an email or ID number), else the report's
  // name; question_scores: each question's score, with several.
  void add(const Report& report, const std::string& identity = "", const std::vector<double>& question_scores = {});
  // A submission that could not be read, or was not marked: its file, why, and the student
  // when known (else the file stands for them).
  void add_error(const std::string& file, const std::string& error, const std::string& student = "");
  const std::vector<std::string>& columns() const { return required_; }
  const std::string& csv() const { return csv_; }

 private:
  std::vector<std::string> required_, words_;
  std::string repeated_;  // the rule for a repeated mistake: "once" or "every"
  std::optional<MoodleGrades> moodle_;
  size_t questions_ = 0;
  std::string csv_;
};

// One marked submission, or one that could not be read (error set).
struct GradebookRow {
  std::string file;
  std::optional<Report> report;
  std::string error;
};

// The gradebook of rows already marked.
std::string gradebook_csv(const Marker& marker, const std::vector<GradebookRow>& rows);

}  // namespace shadestep
