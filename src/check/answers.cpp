#include "check/answers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "text/numbers.h"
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

// Whether text, typed_text's plain form of a number, is its value printed at its places: a
// sign, digits (no 0 before another digit) and a fraction, 15 digits at most, which a double
// keeps.
bool prints_back(std::string_view text) {
  size_t i = text.empty() || text[0] != '-' ? 0 : 1, digits = 0;
  if (i + 1 < text.size() && text[i] == '0' && text[i + 1] >= '0' && text[i + 1] <= '9') return false;
  for (; i < text.size(); ++i) {
    if (text[i] >= '0' && text[i] <= '9')
      ++digits;
    else if (text[i] != '.')
      return false;
  }
  return digits > 0 && digits <= 15;
}

// Component c of a JSON answer as typed into t: a fraction's or exponent's from the parser's
// texts (`kept`), a whole number's from its value. False when it was not kept.
bool json_typed(const nlohmann::json& value, std::optional<std::string_view> kept, Typed& t, int c) {
  if (!value.is_number_float()) {  // a whole number reads back as written
    t.places[static_cast<size_t>(c)] = 0;
    return true;
  }
  if (!kept) return false;
  if (prints_back(*kept)) {
    t.places[static_cast<size_t>(c)] = static_cast<signed char>(decimals_written(*kept));
    return true;
  }
  std::string text = typed_text(*kept);
  if (text.empty()) return false;
  t.places[static_cast<size_t>(c)] = static_cast<signed char>(std::min(decimals_written(text), 127));
  t.texts.resize(3);
  t.texts[static_cast<size_t>(c)] = std::move(text);
  return true;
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

const Typed* typed_of(const TypedNumbers& typed, const std::string& id) {
  for (const Typed& t : typed) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

std::string Typed::text(const Value& v, int c) const {
  if (!texts.empty() && !texts[static_cast<size_t>(c)].empty()) return texts[static_cast<size_t>(c)];
  return format_fixed(v[c], places[static_cast<size_t>(c)]);
}

Typed typed_from(std::string id, const std::vector<std::string>& texts, const Value& v) {
  Typed t;
  t.id = std::move(id);
  for (int c = 0; c < v.size(); ++c) {
    const std::string& text = texts[static_cast<size_t>(c)];
    t.places[static_cast<size_t>(c)] = static_cast<signed char>(std::min(decimals_written(text), 127));
    if (!prints_back(text) || format_fixed(v[c], t.places[static_cast<size_t>(c)]) != text) {
      t.texts.resize(3);
      t.texts[static_cast<size_t>(c)] = text;
    }
  }
  return t;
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
    // As typed: each number's places (and text, where they do not print it back), when every one was kept.
    Typed t;
    bool kept = true;
    if (value.is_number()) {
      kept = json_typed(value, texts ? texts->find(value) : std::nullopt, t, 0);
    } else {
      for (size_t i = 0; kept && i < value.size(); ++i)
        kept = json_typed(value[i], texts ? texts->find(value, i) : std::nullopt, t, static_cast<int>(i));
    }
    if (kept) {
      t.id = d.name(step);
      s.typed.push_back(std::move(t));
    }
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
