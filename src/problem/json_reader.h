// Reading user JSON with errors that name the file and the JSON pointer.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "math/vec.h"
#include "problem/exact_number.h"
#include "problem/limits.h"

namespace shadestep {

using nlohmann::json;

// The texts of a JSON document's numbers with a fraction or an exponent, as written
// (nlohmann::json keeps their values only): "4.470" for the number at "/answers/gouraud.I_A".
// Each is found by where it lies in the parsed document: an object's member by its value's
// address, an array's element by the array's and its index (an array nested in an array,
// which can move as its own array grows, keeps none). Kept as they are read, and sorted once.
class JsonNumberTexts {
 public:
  // The text of `value`, the member of an object; of element `index` of the array `value`
  // (nothing when none was kept).
  std::optional<std::string_view> find(const json& value) const { return find(&value, kMember); }
  std::optional<std::string_view> find(const json& array, size_t index) const { return find(&array, index); }

 private:
  friend class JsonTextsBuilder;
  static constexpr size_t kMember = static_cast<size_t>(-1);
  std::optional<std::string_view> find(const json* at, size_t index) const;
  struct Entry {  // plain, so that sorting moves no strings
    const json* at;
    size_t index;
    uint32_t from, size;  // in text_
  };
  std::vector<Entry> entries_;  // sorted by (at, index) once the document is read
  std::string text_;            // every text kept, one after another
};

// Parses text as JSON. Syntax errors, an empty document and nesting deeper than
// kMaxJsonDepth become an InputError naming `file` with the line and column. With
// number_texts, the text of each number with a fraction or an exponent is kept there.
json parse_json_text(const std::string& text, const std::string& file, JsonNumberTexts* number_texts = nullptr);

// Reads a whole file ("-" is standard input), refusing anything over kMaxInputBytes (limits.h).
std::string read_input_file(const std::string& path);

// Every input number must lie within ±kMaxMagnitude: enough for any exercise, and far
// enough from overflow that no sum of squares of them can become infinite.
inline constexpr double kMaxMagnitude = 1e9;
// and be 0 or at least kMinMagnitude in size: given numbers are printed as decimals in
// full, and 1e-300 would print 300 digits (and, in a denominator, overflow).
inline constexpr double kMinMagnitude = 1e-9;

// The value of a JSON number as JsonReader::number() takes it without a word: finite,
// within kMaxMagnitude, and 0 or at least kMinMagnitude in size. Nothing for any other
// value, of which a JsonReader says what is wrong.
std::optional<double> plain_number(const json& value);

// A position inside a JSON document: the value, its file and its pointer.
// Its accessors check types and throw an InputError that says where and what.
// With a table of written numbers, a number may also be given as a string holding an
// expression ("1/sqrt(3)", see exact_number.h), which is recorded in the table by pointer;
// without one (answers, the checking rules) numbers are JSON numbers only.
class JsonReader {
 public:
  JsonReader(const json& value, std::string file, std::string pointer = "", WrittenNumbers* written = nullptr)
      : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)), written_(written) {}

  const json& value() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }

  [[noreturn]] void fail(const std::string& message) const;
  // "expected WHAT, got VALUE".
  [[noreturn]] void expected(const std::string& what) const;

  // The object's members; an unknown key fails with a "did you mean".
  void require_object(const std::vector<std::string>& allowed_keys) const;
  bool has(const std::string& key) const;
  JsonReader at(const std::string& key) const;  // fails when the key is missing
  JsonReader at(size_t index) const;
  size_t array_size(size_t min_size, const std::string& what) const;

  // The same position, where numbers are JSON numbers only.
  JsonReader plain() const { return JsonReader(*value_, file_, pointer_); }

  std::string string() const;
  // Whether the value is one number() reads: a JSON number, or a string when expressions
  // are allowed. Whether it is a good one, number() says.
  bool holds_number() const;
  double number() const;
  double number_at_least(double min, const std::string& what) const;
  double number_between(double min, double max, const std::string& what) const;
  int integer_between(int min, int max) const;
  Vec3 vec3() const;
  Vec3 nonzero_vec3() const;
  std::vector<double> numbers(size_t count) const;
  // One of `choices`, with a "did you mean" when it is none of them.
  std::string choice(const std::vector<std::string>& choices) const;

 private:
  [[noreturn]] void out_of_range(const std::string& what, double v) const;

  const json* value_;
  std::string file_, pointer_;
  WrittenNumbers* written_;
};

// A short rendering of a JSON value for error messages ("\"0.8\"", "[1, 2]", "an object"),
// on one line: strings in it are quoted by quote().
std::string describe_json(const json& value);

// The JSON pointer token for key: "~" and "/" escaped (RFC 6901). The pointer is for a
// message, so a key longer than quote() shows is cut as it cuts it, with "…".
std::string pointer_token(const std::string& key);

}  // namespace shadestep
