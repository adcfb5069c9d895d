// The one CSV reader (problem/csv.h) rosters and spreadsheets of answers share.
#include "problem/csv.h"

#include <catch2/catch.hpp>

#include "problem/error.h"

using namespace shadestep;

namespace {

std::string csv_error(const std::string& text, char separator) {
  try {
    parse_csv(text, "a.csv", separator);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a CSV file's separator is the one its header line holds more of", "[csv]") {
  CHECK(sniff_csv_separator("First name;Surname;ID number\r\nAnn;Lee;1\r\n") == ';');
  CHECK(sniff_csv_separator("student,name\nann,\"Lee; Ann; B\"\n") == ',');
  CHECK(sniff_csv_separator("\xEF\xBB\xBF\"a,b\";c;d\n") == ';');  // the quoted comma is no separator
  CHECK(sniff_csv_separator("\"a;b;c\",d\n") == ',');
  CHECK(sniff_csv_separator("student\nx;y;z\n") == ',');         // only the header line counts, and a tie is ","
  CHECK(sniff_csv_separator("\"two\nlines;\";x,y,z\n") == ',');  // a quoted line break does not end the header
  CHECK(sniff_csv_separator("") == ',');
}

TEST_CASE("a semicolon-separated file is read as RFC 4180 with semicolons for commas", "[csv]") {
  const auto records =
      parse_csv("\xEF\xBB\xBFstudent;name;I\r\nann;\"Lee; Ann\";4,5\r\n\r\nbob;\"Rao \"\"B\"\"\";\n", "a.csv", ';');
  REQUIRE(records.size() == 3);
  CHECK(records[0].fields == std::vector<std::string>{"student", "name", "I"});
  CHECK(records[1].fields == std::vector<std::string>{"ann", "Lee; Ann", "4,5"});
  CHECK(records[2].line == 4);
  CHECK(records[2].fields == std::vector<std::string>{"bob", "Rao \"B\"", ""});
  CHECK(csv_error("a;b\n\"x\",y\n", ';') ==
        "a.csv: line 2: text after a closing quote; a quote inside a quoted field is written \"\"");
  CHECK(csv_error("a;b\n\"x\";\"y\n", ';') == "a.csv: line 2: a quoted field is never closed");
}

TEST_CASE("a CSV field is quoted only when it must be", "[csv]") {
  CHECK(csv_field("gouraud.I_A") == "gouraud.I_A");
  CHECK(csv_field("gouraud.I[9,14]") == "\"gouraud.I[9,14]\"");
  CHECK(csv_field("gouraud.I[9,14]", ';') == "gouraud.I[9,14]");
  CHECK(csv_field("a;b", ';') == "\"a;b\"");
  CHECK(csv_field("Dev \"D\" Rao") == "\"Dev \"\"D\"\" Rao\"");
  CHECK(csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(csv_field(" padded") == "\" padded\"");
  CHECK(csv_field("") == "");
  // What it writes reads back as it was.
  const std::string line = csv_field("a,\"b\"") + "," + csv_field("c") + "\n";
  CHECK(parse_csv(line, "x.csv")[0].fields == std::vector<std::string>{"a,\"b\"", "c"});
}

TEST_CASE("blanks at a CSV field's ends are taken away for an id", "[csv]") {
  CHECK(trim_blanks(" \tann  ") == "ann");
  CHECK(trim_blanks("   ").empty());
  CHECK(trim_blanks("a b") == "a b");
}

// Issue 28: a record's row is the spreadsheet's, whatever lines its cells hold: a quoted
// line break is inside one cell of one row, and a blank line is an empty row.
TEST_CASE("a CSV record's row counts records as a spreadsheet counts rows", "[csv]") {
  const auto records =
      parse_csv("student,remark\nann,\"two\nlines\"\r\nbob,\"three\r\nlines\nhere\"\n\ncarl,x\n", "a.csv");
  REQUIRE(records.size() == 4);
  CHECK(records[0].row == 1);
  CHECK(records[1].row == 2);
  CHECK(records[1].line == 2);
  CHECK(records[2].row == 3);
  CHECK(records[2].line == 4);
  CHECK(records[3].fields == std::vector<std::string>{"carl", "x"});
  CHECK(records[3].row == 5);  // the blank line is row 4
  CHECK(records[3].line == 8);
}
