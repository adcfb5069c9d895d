// CSV as spreadsheets write it (RFC 4180), read for rosters (vary/roster.h) and answers
// (check/answers_csv.h) alike: fields separated by "," or ";", records by CRLF or LF, a
// field in double quotes may hold the separator, line breaks and "" for a quote.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep {

struct CsvRecord {
  size_t line = 0;  // the line of the file it starts on, from 1
  // Its row in a spreadsheet, from 1: the records before it counted, a blank line among them
  // (a spreadsheet shows it as an empty row) and a quoted line break not (it is inside a cell).
  size_t row = 0;
  std::vector<std::string> fields;
};

// The separator of a CSV file: ";" when its header line (to the first line break outside
// quotes) holds more semicolons than commas outside quotes, as a spreadsheet set to a decimal
// comma writes it; else ",".
char sniff_csv_separator(std::string_view text);

// The records of CSV text, each with the line it starts on and its row. A UTF-8 byte-order
// mark, a final line break and blank lines are ignored (a blank line still counts as a row). InputError naming file and
// the line for a quote left open, text after a closing quote, or a quote inside an unquoted field.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file, char separator = ',');

// s as one CSV field: as it is, or in double quotes (with "" for a quote) when it holds the
// separator, a quote or a line break, or starts or ends with a space.
std::string csv_field(std::string_view s, char separator = ',');

// s with the spaces and tabs at its ends taken away.
std::string_view trim_blanks(std::string_view s);

// s with its ASCII capitals made small, to compare headers and names whatever their case.
std::string ascii_lower(std::string_view s);

// A spreadsheet's name for column k (from 0): A, …, Z, AA, AB, ….
std::string column_letters(size_t k);

}  // namespace shadestep
