#include "check/answers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "text/quote.h"

namespace shadestep {

namespace {

// A student's number from JSON (is_answer_number).
std::optional<double> finite_number(const nlohmann::json& value) {
  if (!value.is_number()) return std::nullopt;
  const double v = value.get<double>();
  return is_answer_number(v) ? std::optional(v) : std::nullopt;
}

// A student's answer as its step's kind of value: straight from the JSON when it is plainly
// right, else through a JsonReader at its pointer, which says what is wrong.
Value answer_value(ValueKind kind, const nlohmann::json& value, const JsonReader& answers, const std::string& key) {
  if (kind == ValueKind::Number) {
    const auto v = finite_number(value);
    return Value::number(v ? *v : answers.at(key).number());
  }
  Vec3 v;
  const bool plain = value.is_array() && value.size() == 3 && [&] {
    for (int i = 0; i < 3; ++i) {
      const auto x = finite_number(value[static_cast<size_t>(i)]);
      if (!x) return false;
      v[i] = *x;
    }
    return true;
  }();
  if (!plain) v = answers.at(key).vec3();
  return kind == ValueKind::Vector ? Value::vector(v) : Value::colour(v);
}

// The text of a JSON number as typed: a fraction's or exponent's from the parser's texts,
// else (a whole number, which reads back as written) its value's.
// `kept` is the parser's text for it, when it kept one.
std::string json_number_text(const nlohmann::json& value, const std::string* kept) {
  if (value.is_number_float()) return kept ? typed_text(*kept) : "";
  return value.is_number_unsigned() ? std::to_string(value.get<uint64_t>()) : std::to_string(value.get<int64_t>());
}

}  // namespace

std::string typed_text(std::string_view text) {
  if (text.size() > 32) return "";
  std::string out;
  size_t i = 0;
  auto digits = [&] {
    const size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') out += text[i++];
    return i - from;
  };
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
    if (text[i] == '-') out += '-';
    ++i;
  }
  size_t count = digits();
  if (i < text.size() && text[i] == '.') {
    out += text[i++];
    count += digits();
  }
  if (count == 0) return "";
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    out += 'e';
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
      if (text[i] == '-') out += '-';
      ++i;
    }
    if (digits() == 0) return "";
  }
  return i == text.size() ? out : "";
}

const std::vector<std::string>* typed_of(const TypedNumbers& typed, const std::string& id) {
  for (const auto& [written, texts] : typed) {
    if (written == id) return &texts;
  }
  return nullptr;
}

Submission parse_submission(const nlohmann::json& document, const std::string& file, const Derivation& d,
                            const std::string& point_name, const JsonNumberTexts* texts) {
  const JsonReader root(document, file);
  root.require_object({"student", "answers"});
  Submission s;
  s.file = file;
  if (root.has("student")) s.student = root.at("student").string();
  const JsonReader answers = root.at("answers");
  if (!answers.value().is_object()) answers.expected("an object of answers by step id");
  if (answers.value().size() > kMaxAnswers) {
    answers.fail(fmt::format("{} answers; at most {} are read, and this derivation has {} steps",
                             answers.value().size(), kMaxAnswers, d.steps().size()));
  }
  std::vector<std::pair<size_t, Value>> known;  // step index, answer
  known.reserve(answers.value().size());
  std::vector<const std::string*> key_of(d.steps().size(), nullptr);  // by step index: the key it came from
  for (const auto& [key, value] : answers.value().items()) {
    const Step* step = d.find_step(key);
    if (!step) {  // an alias ("gouraud"), or no step at all
      const std::string id = resolve_step_id(key, d, point_name);
      if (id.empty()) {
        s.unknown.emplace_back(key, value);
        continue;
      }
      step = d.find_step(id);
    }
    const size_t index = d.index(*step);
    if (key_of[index]) {
      answers.at(key).fail(fmt::format("{} and {} are the same step; give it once", quote(*key_of[index]), quote(key)));
    }
    key_of[index] = &key;
    if (value.is_null()) continue;  // left blank (shadestep blank writes null): not handed in
    known.emplace_back(index, answer_value(d.value(*step).kind, value, answers, key));
    // As typed: each number's text, when every one was kept.
    std::vector<std::string> typed;
    if (value.is_number()) {
      typed.push_back(json_number_text(value, texts ? texts->find(value) : nullptr));
    } else {
      for (size_t i = 0; i < value.size(); ++i)
        typed.push_back(json_number_text(value[i], texts ? texts->find(value, i) : nullptr));
    }
    if (std::none_of(typed.begin(), typed.end(), [](const std::string& t) { return t.empty(); }))
      s.typed.emplace_back(d.name(*step), std::move(typed));
  }
  std::sort(known.begin(), known.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  s.answers.reserve(known.size());
  for (auto& [index, answer] : known) s.answers.emplace_back(d.name(d.steps()[index]), std::move(answer));
  return s;
}

Value parse_answer(ValueKind kind, const nlohmann::json& value, const std::string& file, const std::string& id) {
  const nlohmann::json document{{"answers", {{id, value}}}};
  const JsonReader root(document, file);
  return answer_value(kind, value, root.at("answers"), id);
}

Submission load_submission(const std::string& path, const Derivation& d, const std::string& point_name) {
  const std::string file = path == "-" ? "<stdin>" : path;
  JsonNumberTexts texts;
  const nlohmann::json document = parse_json_text(read_input_file(path), file, &texts);
  return parse_submission(document, file, d, point_name, &texts);
}

}  // namespace shadestep
