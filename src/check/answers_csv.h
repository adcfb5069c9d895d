// Answers from a spreadsheet: one row per student, a "student" column and one column per
// step or scan-line table entry, or per component of a vector (ID.x, ID.y, ID.z) or colour
// (ID.r, ID.g, ID.b), as `shadestep blank --format csv` writes them (answer_columns). An
// empty cell is not handed in; a cell that holds no number is a bad cell (Submission::bad),
// marked incorrect. Each row becomes the Submission that the same answers in JSON make
// (check/answers.h), so that marking does not know where they came from.
#pragma once

#include <string>
#include <vector>

#include "check/answers.h"
#include "check/checker.h"
#include "problem/csv.h"

namespace shadestep {

// The columns of an answer of this kind in a spreadsheet: "ID" for a number, "ID.x", "ID.y",
// "ID.z" for a vector and "ID.r", "ID.g", "ID.b" for a colour; what blank writes and
// AnswersTable reads, for a step and a scan-line table's entry alike.
std::vector<std::string> answer_columns(const std::string& id, ValueKind kind);

class AnswersTable {
 public:
  // Reads the file ("," or ";" between cells, sniffed from the header; with ";" a decimal
  // comma is read as a decimal point). InputError naming the file for CSV it cannot read or
  // a header with no "student" column.
  explicit AnswersTable(const std::string& path);

  const std::string& file() const { return file_; }
  size_t rows() const { return records_.size() - 1; }
  // Row r's student id (r from 0, below the header), blanks at its ends taken away; InputError
  // "FILE: row N, column A "student": no student id" when its cell is empty.
  std::string student(size_t r) const;
  // Row r's row in a spreadsheet, counted as there (the header is row 1; a quoted cell that
  // holds a line break is one row, a blank line is one).
  size_t row(size_t r) const { return records_.at(r + 1).row; }

  // Whether the header's columns fit the marker's derivation: each names a step (an alias
  // such as "gouraud" allowed), an entry of its scan-line table, or a component of one, each
  // vector or colour with all of its three columns, and none twice. A column that names none
  // is read as an unknown step, as in JSON. InputError "FILE: row 1, column C "ID": …".
  void check_columns(const Marker& marker) const;

  // Row r as a submission against the marker's derivation; its file is "FILE:ROW". A cell
  // that holds no number is one of its bad cells; InputError "FILE: row N, column C "ID": …"
  // for a row that cannot be read (no student, a vector given in part, a cell beyond the
  // header, a header that does not fit as check_columns says).
  Submission submission(size_t r, const Marker& marker) const;

 private:
  struct Column;
  std::vector<Column> columns(const Marker& marker) const;
  // "row N, column C "ID"": where a record's cell is.
  std::string where(size_t record, size_t column) const;
  [[noreturn]] void fail(size_t record, size_t column, const std::string& message) const;

  std::string file_;
  char separator_ = ',';
  std::vector<CsvRecord> records_;  // the header first
  size_t student_ = 0;              // the student column
};

// Whether path names a spreadsheet of answers (it ends in ".csv", in any case).
bool is_answers_csv(const std::string& path);

}  // namespace shadestep
