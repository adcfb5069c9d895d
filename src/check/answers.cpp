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
std::string json_number_text(const nlohmann::json& value, std::optional<std::string_view> kept) {
  if (value.is_number_float()) {
    if (!kept) return "";
    // JSON's own form is the plain one but for an exponent's "E" and "+": most need no change.
    if (kept->size() <= 32 && kept->find_first_of("E+") == std::string_view::npos) return std::string(*kept);
    return typed_text(*kept);
  }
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
  // By step index: the key each step's answer came from, and that answer (null: left blank,
  // as shadestep blank writes it, so not handed in).
  std::vector<const std::string*> key_of(d.steps().size(), nullptr);
  std::vector<const nlohmann::json*> value_of(d.steps().size(), nullptr);
  size_t handed_in = 0;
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
    if (!value.is_null()) value_of[index] = &value, ++handed_in;
  }
  // In the order of the derivation, the numbers as typed beside them.
  s.answers.reserve(handed_in);
  s.typed.reserve(handed_in);
  for (size_t index = 0; index < value_of.size(); ++index) {
    if (!value_of[index]) continue;
    const nlohmann::json& value = *value_of[index];
    const Step& step = d.steps()[index];
    s.answers.emplace_back(d.name(step), answer_value(d.value(step).kind, value, answers, *key_of[index]));
    // As typed: each number's text, when every one was kept.
    std::vector<std::string> typed;
    if (value.is_number()) {
      typed.push_back(json_number_text(value, texts ? texts->find(value) : std::nullopt));
    } else {
      typed.reserve(value.size());
      for (size_t i = 0; i < value.size(); ++i)
        typed.push_back(json_number_text(value[i], texts ? texts->find(value, i) : std::nullopt));
    }
    if (std::none_of(typed.begin(), typed.end(), [](const std::string& t) { return t.empty(); }))
      s.typed.emplace_back(d.name(step), std::move(typed));
  }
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
