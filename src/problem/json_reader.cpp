#include "problem/json_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <tuple>

#include "problem/error.h"
#include "problem/suggest.h"
#include "text/numbers.h"
#include "text/quote.h"
#include "text/utf8.h"

namespace shadestep {

namespace {

// Line and column (both from 1) of byte offset `offset` in text.
std::pair<int, int> line_column(const std::string& text, size_t offset) {
  int line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return {line, column};
}

// nlohmann's messages start "[json.exception.parse_error.101] parse error at line 1, column 2: ".
std::string bare_parse_message(const std::string& what) {
  const auto colon = what.find(": ");
  std::string rest = colon == std::string::npos ? what : what.substr(colon + 2);
  if (rest.rfind("syntax error while parsing ", 0) == 0) rest = rest.substr(27);
  // The parser quotes what it last read, which may be any bytes: keep the line printable.
  std::string printable;
  for (unsigned char c : rest) {
    if (c < 0x20 || c >= 0x7f)
      printable += fmt::format("\\x{:02X}", c);
    else
      printable += static_cast<char>(c);
  }
  return printable;
}

struct TooDeep {};

struct DuplicateKey {
  std::string pointer, key;
};

// nlohmann's own DOM builder, as a SAX handler that also refuses a key given twice in one
// object (otherwise the last one silently wins) and nesting deeper than kMaxJsonDepth (the
// parser itself is not recursive, but no later walk may be driven into deep recursion by a
// hostile file), as it goes: with no callback per event and no set of keys per object.
}  // namespace

// What DomBuilder adds to a JsonNumberTexts, and its sorting at the end.
class JsonTextsBuilder {
 public:
  static constexpr size_t kMember = JsonNumberTexts::kMember;
  static void add(JsonNumberTexts& t, const json* at, size_t index, std::string_view text) {
    if (!at) return;
    t.entries_.push_back({at, index, static_cast<uint32_t>(t.text_.size()), static_cast<uint32_t>(text.size())});
    t.text_ += text;
  }
  // Room for the texts of a document of `size` bytes, so that few are moved as it is read:
  // one number in every twelve bytes, of seven characters, as an answers file's are.
  static void reserve(JsonNumberTexts& t, size_t size) {
    t.entries_.reserve(size / 12);
    t.text_.reserve(size / 12 * 7);
  }
  static void sort(JsonNumberTexts& t) {
    std::sort(t.entries_.begin(), t.entries_.end(),
              [](const auto& a, const auto& b) { return std::tie(a.at, a.index) < std::tie(b.at, b.index); });
  }
};

std::optional<std::string_view> JsonNumberTexts::find(const json* at, size_t index) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), std::tie(at, index),
                                   [](const Entry& e, const auto& k) { return std::tie(e.at, e.index) < k; });
  if (it == entries_.end() || it->at != at || it->index != index) return std::nullopt;
  return std::string_view(text_).substr(it->from, it->size);
}

namespace {

class DomBuilder {
 public:
  DomBuilder(json& root, JsonNumberTexts* number_texts) : root_(root), number_texts_(number_texts) {}

  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(json::number_integer_t v) { return put(v); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v); }
  bool number_float(json::number_float_t v, const json::string_t& text) {
    json* at = place(v);
    if (number_texts_) {
      const Open* o = open_.empty() ? nullptr : &open_.back();
      if (o && o->value->is_array())
        JsonTextsBuilder::add(*number_texts_, o->movable ? nullptr : o->value, o->value->size() - 1, text);
      else if (o)
        JsonTextsBuilder::add(*number_texts_, at, JsonTextsBuilder::kMember, text);
    }
    return true;
  }
  bool string(json::string_t& v) { return put(std::move(v)); }
  bool binary(json::binary_t& v) {  // never from JSON text
    json b(json::value_t::binary);
    b.get_binary() = std::move(v);
    return put(std::move(b));
  }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Open& o = open_.back();
    const auto [it, added] = o.value->get_ref<json::object_t&>().try_emplace(std::move(k), nullptr);
    o.key = &it->first;
    if (!added) throw DuplicateKey{pointer(), it->first};
    o.member = &it->second;
    return true;
  }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& e) {
    throw e;
  }

 private:
  // An open object or array; of an object, the member being read and its key.
  struct Open {
    json* value;
    const std::string* key = nullptr;
    json* member = nullptr;
    bool movable = false;  // an element of an array, whose address changes as the array grows
  };

  // Puts v where the next value goes (the root, the end of the open array, or the open
  // object's member), and says where that is.
  json* place(json&& v) {
    if (open_.empty()) return &(root_ = std::move(v));
    Open& o = open_.back();
    if (o.value->is_array()) {
      auto& array = o.value->get_ref<json::array_t&>();
      array.push_back(std::move(v));
      return &array.back();
    }
    return &(*o.member = std::move(v));
  }
  bool put(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (open_.size() >= static_cast<size_t>(kMaxJsonDepth)) throw TooDeep{};
    const bool movable = !open_.empty() && open_.back().value->is_array();
    json* at = place(std::move(container));
    open_.push_back({at, nullptr, nullptr, movable});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  // The JSON pointer of the member being read: each open object's key, each open array's
  // element (its last, the one open inside it).
  std::string pointer() const {
    std::string out;
    for (const Open& o : open_) {
      out += "/" + (o.value->is_array() ? std::to_string(o.value->size() - 1) : pointer_token(*o.key));
    }
    return out;
  }

  json& root_;
  JsonNumberTexts* number_texts_;
  std::vector<Open> open_;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& file, JsonNumberTexts* number_texts) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "", "the file is empty; expected a JSON object");
  }
  try {
    json document;
    DomBuilder builder(document, number_texts);
    if (number_texts) JsonTextsBuilder::reserve(*number_texts, text.size());
    json::sax_parse(text, &builder);
    if (number_texts) JsonTextsBuilder::sort(*number_texts);
    return document;
  } catch (const DuplicateKey& d) {
    throw InputError(file, d.pointer, fmt::format("the key {} is given twice", quote(d.key)));
  } catch (const TooDeep&) {
    throw InputError(file, "", fmt::format("JSON nested deeper than {} levels", kMaxJsonDepth));
  } catch (const json::parse_error& e) {
    auto [line, column] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    throw InputError(file, "",
                     fmt::format("line {}, column {}: invalid JSON: {}", line, column, bare_parse_message(e.what())));
  } catch (const json::out_of_range&) {
    // Raised for a number too large for a double, such as 1e999.
    throw InputError(file, "", "invalid JSON: a number is too large to represent");
  }
}

std::string read_input_file(const std::string& path) {
  const std::string name = path == "-" ? "<stdin>" : path;
  std::string text;
  char buffer[1 << 16];
  // Appends what a read gave, refusing a file that grows past the limit.
  auto add = [&](size_t count) {
    text.append(buffer, count);
    if (text.size() > kMaxInputBytes) {
      throw InputError(name, "",
                       fmt::format("the file is larger than {} MiB, the most shadestep reads", kMaxInputBytes >> 20));
    }
  };
  if (path == "-") {
    while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) add(static_cast<size_t>(std::cin.gcount()));
    if (std::cin.bad()) throw InputError(name, "", "cannot be read");
    return text;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a file");
  // A file through stdio rather than a stream: a class's answer files are many and small.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!in) throw InputError(path, "", "cannot open the file");
  while (const size_t count = std::fread(buffer, 1, sizeof buffer, in.get())) add(count);
  if (std::ferror(in.get())) throw InputError(path, "", "cannot be read");
  return text;
}

std::string pointer_token(const std::string& key) {
  const std::string_view shown = utf8_prefix(key, kMaxQuotedLength);
  std::string out;
  for (char c : shown) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  if (shown.size() < key.size()) out += "…";
  return out;
}

namespace {

// value as JSON on one line, spaced as people write it ([1, 2], not [1,2]), with every
// string quoted by quote(): escaped, and cut when long.
std::string one_line(const json& value) {
  std::string s;
  switch (value.type()) {
    case json::value_t::string:
      return quote(value.get_ref<const std::string&>());
    case json::value_t::array:
      for (const auto& element : value) s += (s.empty() ? "" : ", ") + one_line(element);
      return "[" + s + "]";
    case json::value_t::object:
      for (const auto& [key, member] : value.items())
        s += (s.empty() ? "" : ", ") + quote(key) + ": " + one_line(member);
      return "{" + s + "}";
    default:
      return value.dump();
  }
}

}  // namespace

std::string describe_json(const json& value) {
  switch (value.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::null:
      return "null";
    case json::value_t::array: {
      if (value.size() > 6) return fmt::format("an array of {} values", value.size());
      const std::string s = one_line(value);
      return s.size() > 60 ? fmt::format("an array of {}", value.size()) : s;
    }
    default:
      return one_line(value);
  }
}

void JsonReader::fail(const std::string& message) const { throw InputError(file_, pointer_, message); }

void JsonReader::expected(const std::string& what) const {
  fail("expected " + what + ", got " + describe_json(*value_));
}

void JsonReader::require_object(const std::vector<std::string>& allowed_keys) const {
  if (!value_->is_object()) expected("an object");
  for (const auto& [key, member] : value_->items()) {
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key) == allowed_keys.end()) {
      JsonReader(member, file_, pointer_ + "/" + pointer_token(key), written_)
          .fail("unknown key " + quote(key) + did_you_mean(key, allowed_keys));
    }
  }
}

bool JsonReader::has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

JsonReader JsonReader::at(const std::string& key) const {
  if (!value_->is_object()) expected("an object");
  auto it = value_->find(key);
  if (it == value_->end()) fail("missing required key \"" + key + "\"");
  return JsonReader(*it, file_, pointer_ + "/" + pointer_token(key), written_);
}

JsonReader JsonReader::at(size_t index) const {
  return JsonReader(value_->at(index), file_, pointer_ + "/" + std::to_string(index), written_);
}

size_t JsonReader::array_size(size_t min_size, const std::string& what) const {
  if (!value_->is_array() || value_->size() < min_size) expected(what);
  return value_->size();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) expected("a string");
  const std::string& s = value_->get_ref<const std::string&>();
  // U+FFFE and U+FFFF, the two noncharacters XML 1.0 excludes: the Moodle bank and the SVG
  // would not parse. Refused where they are, rather than dropped from what the lecturer wrote.
  for (size_t i = s.find("\xEF\xBF"); i != std::string::npos; i = s.find("\xEF\xBF", i + 1)) {
    if (i + 2 < s.size() && (s[i + 2] == '\xBE' || s[i + 2] == '\xBF')) {
      fail(fmt::format("U+{} at character {} is a noncharacter, which XML (Moodle, SVG) cannot hold",
                       s[i + 2] == '\xBE' ? "FFFE" : "FFFF", utf8_length(std::string_view(s).substr(0, i)) + 1));
    }
  }
  return s;
}

bool JsonReader::holds_number() const { return value_->is_number() || (written_ && value_->is_string()); }

std::optional<double> plain_number(const json& value) {
  if (!value.is_number()) return std::nullopt;
  const double v = value.get<double>();
  if (!std::isfinite(v) || std::fabs(v) > kMaxMagnitude || (v != 0 && std::fabs(v) < kMinMagnitude))
    return std::nullopt;
  return v;
}

double JsonReader::number() const {
  if (const auto v = plain_number(*value_)) return *v;
  if (!holds_number()) expected(written_ ? "a number or an expression" : "a number");
  double v = 0;
  if (value_->is_string()) {
    const std::string& text = value_->get_ref<const std::string&>();
    try {
      const ExactNumber exact = parse_exact_number(text);
      v = exact.value;
      (*written_)[pointer_] = {exact, is_plain_decimal(text)};
    } catch (const ExpressionError& e) {
      fail(quote(text) + ": " + e.what());
    }
  } else {
    v = value_->get<double>();
  }
  // An expression's value is checked as a number would be; "1/3" is its own description.
  if (!std::isfinite(v)) expected("a finite number");
  if (std::fabs(v) > kMaxMagnitude)
    fail(fmt::format("{} is out of range (at most 1e9 in size)", describe_json(*value_)));
  if (v != 0 && std::fabs(v) < kMinMagnitude) expected("0 or a number of magnitude ≥ 1e-9");
  return v;
}

// "expected WHAT, got VALUE", with the value of an expression: got "cos(120)" = -0.5.
void JsonReader::out_of_range(const std::string& what, double v) const {
  fail("expected " + what + ", got " + describe_json(*value_) +
       (value_->is_string() ? " = " + format_given(v) : std::string()));
}

double JsonReader::number_at_least(double min, const std::string& what) const {
  if (!holds_number()) expected(what);
  const double v = number();
  if (v < min) out_of_range(what, v);
  return v;
}

double JsonReader::number_between(double min, double max, const std::string& what) const {
  if (!holds_number()) expected(what);
  const double v = number();
  if (v < min || v > max) out_of_range(what, v);
  return v;
}

int JsonReader::integer_between(int min, int max) const {
  const std::string what = fmt::format("a whole number from {} to {}", min, max);
  if (!value_->is_number_integer()) expected(what);
  const auto v = value_->get<long long>();
  if (v < min || v > max) expected(what);
  return static_cast<int>(v);
}

std::vector<double> JsonReader::numbers(size_t count) const {
  const auto what = [count] { return fmt::format("{} numbers", count); };
  if (!value_->is_array() || value_->size() != count) expected(what());
  std::vector<double> out;
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    if (const auto v = plain_number((*value_)[i])) {  // no element's pointer is needed
      out.push_back(*v);
      continue;
    }
    const JsonReader element = at(i);
    if (!element.holds_number()) expected(what());
    out.push_back(element.number());
  }
  return out;
}

Vec3 JsonReader::vec3() const {
  auto v = numbers(3);
  return {v[0], v[1], v[2]};
}

Vec3 JsonReader::nonzero_vec3() const {
  const Vec3 v = vec3();
  if (length(v) < 1e-9) expected("a vector of non-zero length");
  return v;
}

std::string JsonReader::choice(const std::vector<std::string>& choices) const {
  std::string listed;
  for (size_t i = 0; i < choices.size(); ++i) {
    listed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("\"" + choices[i] + "\"");
  }
  if (!value_->is_string()) expected(listed);
  const std::string s = value_->get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    fail("expected " + listed + ", got " + quote(s) + did_you_mean(s, choices));
  }
  return s;
}

}  // namespace shadestep
