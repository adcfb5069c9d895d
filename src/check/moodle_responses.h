// A Moodle quiz's Responses report, as its download writes it (Quiz → Results → Responses →
// Download table data as CSV): a header, then a row per attempt with the student's identity
// columns ("Last name", "First name", "ID number", "Email address", "Username", as the site
// shows them), the attempt's state, times and grade, and for each question slot N its
// "Response N" (and, when the report includes them, "Question N" and "Right answer N").
//
// Shapes from Moodle's source: a Cloze question's response summary
// (qtype_multianswer_question::summarise_response) is each part's summary as
// "part I: RESPONSE" (the string subqresponse) joined by "; "; a numerical part's summary is
// what was typed (qtype_numerical_question::summarise_response), an empty part nothing; the
// cell is that summary trimmed, or "-" when the slot has no response
// (quiz_last_responses_table::data_col). The question text (get_question_summary) is plain
// text, where the bank's line "Variant: ID · template: STEM" names the variant.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "check/answers.h"
#include "check/checker.h"
#include "problem/csv.h"

namespace shadestep {

class MoodleResponses {
 public:
  // Reads the file (a UTF-8 byte-order mark, "," or ";" between cells, CRLF or LF). With
  // decimal_comma, a "," alone in a number is a decimal point (moodle_number).
  // InputError naming the file for CSV it cannot read, or a header with no "Response N".
  explicit MoodleResponses(const std::string& path, bool decimal_comma = false);

  const std::string& file() const { return file_; }
  size_t rows() const { return records_.size() - 1; }
  // Row r's row in a spreadsheet (the header is row 1), counted as a spreadsheet counts it: a
  // question text that holds line breaks is one cell of one row.
  size_t row(size_t r) const { return records_.at(r + 1).row; }

  // The identity columns present, in the order they are tried: "ID number", "Email address",
  // "Username" (Moodle's headers, compared ignoring case).
  const std::vector<std::pair<std::string, size_t>>& identities() const { return identities_; }
  // Row r's cell of column k, blanks at its ends taken away.
  std::string cell(size_t r, size_t k) const;
  // The attempt's name, "First Last", or "" when the report has no name columns.
  std::string name(size_t r) const;
  // The attempt's state as the "Status" column writes it (quiz_attempt::state_name: "Finished",
  // "In progress", "Overdue", "Never submitted"; "-" for a user with no attempt); "" when the
  // report has no such column ("State" in Moodle before 4).
  std::string status(size_t r) const { return status_ == kNoColumn ? "" : cell(r, status_); }

  // The question slots, in the order of their numbers: slot i's column "Response N".
  size_t slots() const { return responses_.size(); }
  size_t slot_number(size_t slot) const { return slot_numbers_.at(slot); }
  // Whether the report includes the question text (a "Question N" column).
  bool has_question_text() const;
  // The variant slot's question text names ("Variant: ID · template: STEM"): the id and the
  // template's stem, when the report includes the question text and it has the line.
  std::optional<std::pair<std::string, std::string>> named_variant(size_t r, size_t slot) const;
  // The slot that is shadestep's when one problem marks every attempt: the only one, or the
  // one whose question names a variant. InputError "FILE: row N, …" when none is.
  size_t only_slot(size_t r) const;
  // The quiz's grade, from the header "Grade/10.00"; 0 when the report has none.
  double quiz_grade() const { return quiz_grade_; }
  // The identity the grade import is keyed by: the first of identities() that every row
  // fills, else the first present; nullptr when the report shows none.
  const std::pair<std::string, size_t>* grade_key() const;

  // Row r's response in `slot` as a submission of `student` against the marker's problem:
  // part I of the Cloze question is box I of the bank (each required step in order, a vector
  // or colour three boxes). A blank part is not handed in; a vector or colour is given whole
  // or not at all; a part that holds no number is a bad cell (Submission::bad), marked
  // incorrect; a number read with a word to say is noted (Submission::read_as). The
  // attempt's name is its "First name" and "Last name". InputError "FILE: row N, column C
  // "Response 1": …" for a response with another number of parts, or a vector given in part.
  Submission submission(size_t r, size_t slot, const Marker& marker, const std::string& student) const;
  Submission submission(size_t r, const Marker& marker, const std::string& student) const {
    return submission(r, only_slot(r), marker, student);
  }

 private:
  static constexpr size_t kNoColumn = static_cast<size_t>(-1);
  // "row N, column C "Response 1"": where a record's cell is.
  std::string where(size_t record, size_t column) const;
  [[noreturn]] void fail(size_t record, size_t column, const std::string& message) const;

  std::string file_;
  bool decimal_comma_;
  std::vector<CsvRecord> records_;  // the header first
  std::vector<std::pair<std::string, size_t>> identities_;
  std::vector<size_t> responses_,
      questions_;  // "Response N" and "Question N" columns, by slot (questions_: kNoColumn when absent)
  std::vector<size_t> slot_numbers_;
  size_t first_name_ = kNoColumn, last_name_ = kNoColumn, status_ = kNoColumn;
  double quiz_grade_ = 0;
};

// A number as Moodle's numerical question reads it (qtype_numerical_answer_processor::apply_units,
// question/type/numerical/questiontype.php): every space removed; a sign, digits, a
// fraction, an exponent written e-3, E-3, x10^-3, ×10^-3 or *10**-3; and, beyond what
// Moodle reads (so the re-mark is kinder than Moodle's grade there), X10^-3 and a "−" (U+2212)
// as "-". With a "." or several ",", each "," separates thousands; one "," alone is a
// decimal point with decimal_comma (an attempt in a language that writes 1,20), else a
// thousands separator, and then `note` says so ("Read as 447: Moodle reads a comma as a
// thousands separator here."). With typed, its text in the plain form a report shows
// (typed_text: "4,470.50" is "4470.50", "1.5x10^-3" "1.5e-3"). The reason it is none, else,
// in words a student reads ("not a number: "n/a"").
std::optional<double> moodle_number(std::string_view text, std::string& why, std::string* typed = nullptr,
                                    bool decimal_comma = false, std::string* note = nullptr);

}  // namespace shadestep
