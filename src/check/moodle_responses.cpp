#include "check/moodle_responses.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "problem/error.h"
#include "problem/json_reader.h"
#include "text/numbers.h"
#include "text/quote.h"

namespace shadestep {

namespace {

// The slot N of a header "WORD N" (Response 3 → 3), or 0.
size_t slot_of(std::string_view header, std::string_view word) {
  if (header.size() <= word.size() || ascii_lower(header.substr(0, word.size())) != word) return 0;
  size_t n = 0;
  for (const char c : header.substr(word.size())) {
    if (c < '0' || c > '9' || n > 100000) return 0;
    n = n * 10 + static_cast<size_t>(c - '0');
  }
  return n;
}

bool digit(char c) { return c >= '0' && c <= '9'; }

// The line "Variant: ID · template: STEM" in a question's text.
std::optional<std::pair<std::string, std::string>> variant_line(std::string_view text) {
  static constexpr std::string_view kVariant = "Variant: ", kTemplate = " \xC2\xB7 template: ";  // U+00B7
  const size_t at = text.find(kVariant);
  if (at == std::string_view::npos) return std::nullopt;
  std::string_view line = text.substr(at + kVariant.size());
  line = line.substr(0, line.find_first_of("\r\n"));
  // Moodle's download writes each line break of a cell as three spaces
  // (table_default_export_format_parent::format_text, lib/table/classes/base_export_format.php):
  // the line ends at the first two spaces together, which no variant's id or stem holds.
  line = line.substr(0, line.find("  "));
  const size_t t = line.rfind(kTemplate);
  if (t == std::string_view::npos) return std::nullopt;
  const std::string id(trim_blanks(line.substr(0, t))), stem(trim_blanks(line.substr(t + kTemplate.size())));
  if (id.empty()) return std::nullopt;
  return std::pair(id, stem);
}

}  // namespace

std::optional<double> moodle_number(std::string_view text, std::string& why, std::string* typed, bool decimal_comma,
                                    std::string* note) {
  // As qtype_numerical_answer_processor::apply_units (question/type/numerical/questiontype.php)
  // takes a response: every space removed, and an exponent's other forms made "e".
  std::string s;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ' ') continue;
    if (text.substr(i, 3) == "\xE2\x88\x92") {  // U+2212, the minus sign, read as the "-" it means
      s += '-', i += 2;
      continue;
    }
    s += text[i];
  }
  std::string t;  // with "e" for each exponent's form (and "X10^" too, which Moodle's pattern leaves out)
  for (size_t i = 0; i < s.size();) {
    const size_t times = s[i] == 'x' || s[i] == 'X' || s[i] == '*' ? 1 : s.compare(i, 2, "\xC3\x97") == 0 ? 2 : 0;
    size_t skip = s[i] == 'e' || s[i] == 'E' ? 1 : 0;
    if (times && s.compare(i + times, 4, "10**") == 0) skip = times + 4;
    if (times && s.compare(i + times, 3, "10^") == 0) skip = times + 3;
    if (skip) {
      size_t j = i + skip;
      if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
      if (j < s.size() && digit(s[j])) {
        t += 'e', i += skip;
        continue;
      }
    }
    t += s[i++];
  }
  // A "." present, or several ",": each "," separates thousands. One "," alone is the
  // attempt's language's: a decimal point where that is a comma, else a thousands separator.
  const auto commas = std::count(t.begin(), t.end(), ',');
  bool thousands = false;
  if (t.find('.') == std::string::npos && commas == 1 && decimal_comma) {
    std::replace(t.begin(), t.end(), ',', '.');
  } else if (commas > 0) {
    thousands = t.find('.') == std::string::npos && commas == 1;
    t.erase(std::remove(t.begin(), t.end(), ','), t.end());
  }
  // Then the number: [+-]?(\d+(\.\d*)?|\.\d+)(e[-+]?\d+)?, and nothing after it.
  std::string plain;
  size_t i = 0, digits = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) {
    if (t[i] == '-') plain += '-';
    ++i;
  }
  for (; i < t.size() && digit(t[i]); ++i) plain += t[i], ++digits;
  if (i < t.size() && t[i] == '.') {
    plain += t[i++];
    for (; i < t.size() && digit(t[i]); ++i) plain += t[i], ++digits;
  }
  bool ok = digits > 0;
  if (ok && i < t.size() && t[i] == 'e') {
    plain += t[i++];
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) plain += t[i++];
    const size_t from = i;
    for (; i < t.size() && digit(t[i]); ++i) plain += t[i];
    ok = i > from;
  }
  double v = 0;
  if (!ok || i != t.size()) {
    why = "not a number: " + quote(text);
    return std::nullopt;
  }
  if (!read_decimal(plain, v)) v = std::strtod(plain.c_str(), nullptr);  // beyond a double's range
  if (!std::isfinite(v) || std::fabs(v) > kMaxMagnitude) {
    why = "a number out of range (at most 1e9 in size): " + quote(text);
    return std::nullopt;
  }
  if (v != 0 && std::fabs(v) < kMinMagnitude) {
    why = "a number too small (0, or at least 1e-9 in size): " + quote(text);
    return std::nullopt;
  }
  if (typed) *typed = typed_text(plain);
  if (note && thousands) {
    *note = fmt::format("Read as {}: Moodle reads a comma as a thousands separator here.", typed_text(plain));
  }
  return v;
}

MoodleResponses::MoodleResponses(const std::string& path, bool decimal_comma)
    : file_(path == "-" ? "<stdin>" : path), decimal_comma_(decimal_comma) {
  const std::string text = read_input_file(path);
  records_ = parse_csv(text, file_, sniff_csv_separator(text));
  if (records_.empty()) throw InputError(file_, "", "empty; expected a Moodle quiz's Responses report (CSV)");
  const auto& header = records_[0].fields;
  std::vector<std::pair<size_t, size_t>> responses, questions;  // (slot, column)
  for (size_t k = 0; k < header.size(); ++k) {
    const std::string h = ascii_lower(trim_blanks(header[k]));
    if (const size_t n = slot_of(h, "response ")) responses.emplace_back(n, k);
    if (const size_t n = slot_of(h, "question ")) questions.emplace_back(n, k);
    if (h == "first name" || h == "firstname") first_name_ = k;
    if (h == "last name" || h == "surname" || h == "lastname") last_name_ = k;
    if (h == "status" || h == "state") status_ = k;
    if (h.rfind("grade/", 0) == 0) {
      std::string why;
      quiz_grade_ = moodle_number(h.substr(6), why).value_or(0);
    }
  }
  for (const auto& [id, names] :
       {std::pair<const char*, std::vector<std::string>>{"ID number", {"id number", "idnumber"}},
        {"Email address", {"email address", "email"}},
        {"Username", {"username"}}}) {
    for (size_t k = 0; k < header.size(); ++k) {
      const std::string h = ascii_lower(trim_blanks(header[k]));
      if (std::find(names.begin(), names.end(), h) != names.end()) {
        identities_.emplace_back(id, k);
        break;
      }
    }
  }
  if (responses.empty()) {
    throw InputError(file_, "",
                     fmt::format("row {}: no \"Response 1\" column: not a Moodle quiz's Responses report "
                                 "(download it from the quiz's Results → Responses)",
                                 records_[0].row));
  }
  std::sort(responses.begin(), responses.end());
  for (const auto& response : responses) {
    const size_t slot = response.first;
    responses_.push_back(response.second);
    slot_numbers_.push_back(slot);
    const auto q = std::find_if(questions.begin(), questions.end(), [&](const auto& p) { return p.first == slot; });
    questions_.push_back(q == questions.end() ? kNoColumn : q->second);
  }
  if (responses_.size() > 1 && questions.empty()) {
    throw InputError(file_, "",
                     fmt::format("row {}: {} \"Response\" columns, and no question text to tell which is "
                                 "shadestep's: download the report with \"Question\" included",
                                 records_[0].row, responses_.size()));
  }
  for (size_t r = 1; r < records_.size(); ++r) {
    if (records_[r].fields.size() > header.size()) {
      fail(r, header.size(), fmt::format("a cell beyond the header's {} columns", header.size()));
    }
  }
}

std::string MoodleResponses::cell(size_t r, size_t k) const {
  const auto& fields = records_.at(r + 1).fields;
  return k < fields.size() ? std::string(trim_blanks(fields[k])) : std::string();
}

std::string MoodleResponses::name(size_t r) const {
  const std::string first = first_name_ == kNoColumn ? "" : cell(r, first_name_);
  const std::string last = last_name_ == kNoColumn ? "" : cell(r, last_name_);
  return first.empty() || last.empty() ? first + last : first + " " + last;
}

bool MoodleResponses::has_question_text() const {
  return std::any_of(questions_.begin(), questions_.end(), [](size_t k) { return k != kNoColumn; });
}

std::optional<std::pair<std::string, std::string>> MoodleResponses::named_variant(size_t r, size_t slot) const {
  const size_t k = questions_.at(slot);
  const auto& fields = records_.at(r + 1).fields;
  if (k == kNoColumn || k >= fields.size()) return std::nullopt;
  return variant_line(fields[k]);
}

const std::pair<std::string, size_t>* MoodleResponses::grade_key() const {
  for (const auto& id : identities_) {
    bool all = true;
    for (size_t r = 0; r < rows() && all; ++r) all = !cell(r, id.second).empty();
    if (all) return &id;
  }
  return identities_.empty() ? nullptr : &identities_[0];
}

std::string MoodleResponses::where(size_t record, size_t k) const {
  const auto& header = records_[0].fields;
  return fmt::format("row {}, column {} {}", records_[record].row, column_letters(k),
                     quote(k < header.size() ? trim_blanks(header[k]) : ""));
}

void MoodleResponses::fail(size_t record, size_t k, const std::string& message) const {
  throw InputError(file_, "", where(record, k) + ": " + message);
}

size_t MoodleResponses::only_slot(size_t r) const {
  if (responses_.size() == 1) return 0;
  for (size_t i = 0; i < responses_.size(); ++i) {
    if (named_variant(r, i)) return i;
  }
  fail(r + 1, responses_[0],
       "no question of this attempt names a variant (\"Variant: ID · template: STEM\"), so "
       "which response is shadestep's is not known");
}

Submission MoodleResponses::submission(size_t r, size_t slot, const Marker& marker, const std::string& student) const {
  const size_t record = r + 1, k = responses_.at(slot);
  const std::string summary = cell(r, k);
  const Derivation& key = marker.key();
  Submission s;
  s.file = fmt::format("{}:{}", file_, records_[record].row);
  s.student = student;
  s.name = name(r);
  size_t boxes = 0;
  for (const auto& id : marker.rules().required) boxes += static_cast<size_t>(marker.accepted(id).size());
  if (summary == "-" || summary.empty()) return s;  // the question was never answered: nothing handed in

  // "part 1: A; part 2: B; …", part I's text running to "; part I+1:".
  std::vector<std::string> parts;
  size_t pos = 0;
  for (size_t i = 1; i <= boxes; ++i) {
    const std::string head = fmt::format("part {}:", i);
    if (summary.compare(pos, head.size(), head) != 0) {
      fail(record, k,
           i == 1
               ? fmt::format("expected a Cloze question's response, \"part 1: …; part 2: …\", got {}", quote(summary))
               : fmt::format("{} parts, where the question has {} boxes", i - 1, boxes));
    }
    pos += head.size();
    const size_t end = i < boxes ? summary.find(fmt::format("; part {}:", i + 1), pos) : summary.size();
    if (end == std::string::npos) fail(record, k, fmt::format("{} parts, where the question has {} boxes", i, boxes));
    parts.emplace_back(trim_blanks(std::string_view(summary).substr(pos, end - pos)));
    pos = end + 2;
  }
  if (parts.back().find(fmt::format("; part {}:", boxes + 1)) != std::string::npos) {
    fail(record, k, fmt::format("more parts than the question's {} boxes", boxes));
  }
  size_t part = 0;
  for (const auto& id : marker.rules().required) {
    const Step* step = key.find_step(id);
    Value v;
    v.kind = key.value(*step).kind;
    const size_t first = part;
    int given = 0;
    bool bad = false;  // a part that holds no number: the step is marked incorrect for it
    std::vector<std::string> typed(static_cast<size_t>(v.size()));
    for (int c = 0; c < v.size(); ++c, ++part) {
      if (parts[part].empty()) continue;
      std::string why, note;
      const std::optional<double> x =
          moodle_number(parts[part], why, &typed[static_cast<size_t>(c)], decimal_comma_, &note);
      if (!note.empty()) s.read_as.emplace_back(key.name(*step), note);
      if (!x) {
        if (!bad) {
          s.bad.push_back(
              {key.name(*step), parts[part], fmt::format("{}: {}: part {}", file_, where(record, k), part + 1), why});
        }
        bad = true;
        continue;
      }
      v[c] = *x;
      ++given;
    }
    if (given == 0 || bad) continue;
    if (given != v.size()) {
      for (size_t p = first; p < part; ++p) {
        if (parts[p].empty()) {
          fail(record, k,
               fmt::format("part {} is blank, but another box of {} is not: a {} is marked whole", p + 1, quote(id),
                           value_kind_name(v.kind)));
        }
      }
    }
    s.answers.emplace_back(key.name(*step), v);
    if (std::none_of(typed.begin(), typed.end(), [](const std::string& t) { return t.empty(); }))
      s.typed.push_back(typed_from(key.name(*step), typed, v));
  }
  std::sort(s.answers.begin(), s.answers.end(), [&](const auto& a, const auto& b) {
    return key.index(*key.find_step(a.first)) < key.index(*key.find_step(b.first));
  });
  return s;
}

}  // namespace shadestep
