// A student's submission: the numbers of their working, by step id.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "derive/derivation.h"
#include "problem/json_reader.h"  // JsonNumberTexts
#include "problem/limits.h"       // kMaxAnswers

namespace shadestep {

// A spreadsheet's cell, or a part of a Moodle response, that holds no number a student may
// give ("n/a", "-", "4.4x", "1e999"): its step is marked incorrect for it, and it is never a
// value anything else is worked from.
struct BadCell {
  std::string id;       // the step (its canonical id) or the scan-line table's entry it is for
  std::string written;  // the cell as written, blanks at its ends taken away
  std::string where;    // "class.csv: row 4, column C \"gouraud.I_P\"", for the gradebook
  std::string why;      // in lower case, what is wrong, quoting it: "not a number: \"n/a\""
};

// What a student typed for a step's numbers: each component's decimal places as written,
// and the texts themselves only where the value at those places would not print them back
// (an exponent, more digits than a double keeps): "86.00" is kept as 2 places, "1.5e-3" as
// its text. For the step's canonical id, or a scan-line table's entry.
struct Typed {
  std::string id;
  std::array<signed char, 3> places{};
  std::vector<std::string> texts;  // empty, or one a component, in typed_text's plain form
  // Component c as typed, for the value read from it: its text, else v[c] at its places.
  std::string text(const Value& v, int c) const;
};
using TypedNumbers = std::vector<Typed>;

// The Typed of a step whose components were typed as `texts` (typed_text's plain forms, none
// empty) and read as v.
Typed typed_from(std::string id, const std::vector<std::string>& texts, const Value& v);

struct Submission {
  std::string file;
  std::string student;  // "student" from the file, else empty
  // Answers for steps of the derivation, by canonical id ("gouraud" becomes "gouraud.I_P"),
  // in the order of the derivation.
  std::vector<std::pair<std::string, Value>> answers;
  // Ids that are no step of the derivation, as written, with what was given for them.
  std::vector<std::pair<std::string, nlohmann::json>> unknown;
  // Cells that hold no number, in the order of the file (a spreadsheet and Moodle's responses
  // have them; an answers file in JSON with a string for a number is refused whole).
  std::vector<BadCell> bad;
  // The numbers as typed, where the reader kept them (a step absent is shown by its value);
  // in the order of `answers` where it can be, which finds each the quickest.
  TypedNumbers typed;
  // The student's name, where the file gives it (Moodle's "First name" and "Last name").
  std::string name;
  // A word on how a number was read, where one is needed, by step id ("Read as 447: Moodle
  // reads a comma as a thousands separator here."): the report puts it before the verdict's.
  std::vector<std::pair<std::string, std::string>> read_as;
};

// A number's text as typed, in the plain form a report shows it in: an optional "-", digits
// with an optional "." and digits, an optional "e", "-" and digits ("+" dropped, "E" made
// "e"). Empty when text is not one, or longer than 32 characters (its value is shown then).
std::string typed_text(std::string_view text);

// What the student typed for the numbers of id, or null when it was not kept.
const Typed* typed_of(const TypedNumbers& typed, const std::string& id);

// Whether v may be a student's number: any finite number, however large or small (1.1e-16
// where the key is 0 is a student's number, not an attack on the marker). The one rule for
// an answers file in JSON and a spreadsheet's cells alike.
inline bool is_answer_number(double v) { return std::isfinite(v); }

// Validates {"student": …, "answers": {id: number or [x, y, z]}} against the derivation:
// each answer must have its step's shape, or be null for a step not handed in. Throws
// InputError naming file and pointer.
// With `texts` (parse_json_text's), each answer's text as typed is kept.
Submission parse_submission(const nlohmann::json& document, const std::string& file, const Derivation& d,
                            const std::string& point_name, const JsonNumberTexts* texts = nullptr);

// An answer given for the id `id` of file's answers, as a value of the kind; InputError at
// /answers/id when it is not one.
Value parse_answer(ValueKind kind, const nlohmann::json& value, const std::string& file, const std::string& id);

// Reads and parses the file at path ("-" is standard input).
Submission load_submission(const std::string& path, const Derivation& d, const std::string& point_name);

}  // namespace shadestep
