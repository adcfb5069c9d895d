#include "check/answers_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/limits.h"
#include "text/numbers.h"
#include "text/quote.h"

namespace shadestep {

struct AnswersTable::Column {
  enum class Kind : unsigned char { Skip, Unknown, Step, Table };
  Kind kind = Kind::Skip;
  size_t step = 0;    // a step's index in the derivation
  std::string entry;  // a table entry's id
  ValueKind value = ValueKind::Number;
  int component = 0;  // 0 for a number; 0, 1, 2 for x, y, z or r, g, b
  // The answer it is part of: the step's id, or the entry's.
  const std::string& id(const Derivation& d) const { return kind == Kind::Step ? d.name(d.steps()[step]) : entry; }
};

namespace {

// The number a cell holds: an optional sign, digits with an optional fraction (after "." or,
// with decimal_comma, ","), an optional exponent, its value finite (is_answer_number); with
// its text as typed (typed_text). The reason it is none, else, in words a student reads
// ("not a number: "n/a"").
std::optional<double> cell_number(std::string_view cell, bool decimal_comma, std::string& why, std::string& typed) {
  std::string text(cell);
  size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  const size_t digits_from = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  size_t digits = i - digits_from;
  if (i < text.size() && (text[i] == '.' || (decimal_comma && text[i] == ','))) {
    text[i++] = '.';
    const size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    digits += i - from;
  }
  bool ok = digits > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    const size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    ok = i > from;
  }
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  double v = 0;
  // read_decimal, not std::from_chars: the page's WebAssembly build has no floating-point from_chars.
  const bool read = ok && i == text.size() &&
                    read_decimal(std::string_view(begin, static_cast<size_t>(text.data() + text.size() - begin)), v);
  if (!ok || i != text.size()) {
    why = "not a number: " + quote(cell);
    if (!decimal_comma && cell.find(',') != std::string_view::npos)
      why += " (with \",\" between cells, a decimal point is \".\")";
    return std::nullopt;
  }
  if (!read) v = std::strtod(begin, nullptr);  // beyond a double's range: ±HUGE_VAL, or 0 or a subnormal below it
  // The rule of an answers file in JSON: any finite number.
  if (!is_answer_number(v)) {
    why = "a number too large to represent: " + quote(cell);
    return std::nullopt;
  }
  typed = typed_text(text);
  return v;
}

}  // namespace

bool is_answers_csv(const std::string& path) {
  return path.size() >= 4 && ascii_lower(path.substr(path.size() - 4)) == ".csv";
}

AnswersTable::AnswersTable(const std::string& path) : file_(path == "-" ? "<stdin>" : path) {
  const std::string text = read_input_file(path);
  separator_ = sniff_csv_separator(text);
  records_ = parse_csv(text, file_, separator_);
  if (records_.empty())
    throw InputError(file_, "", "the spreadsheet is empty; expected a header with a \"student\" column");
  const auto& header = records_[0].fields;
  if (header.size() > kMaxAnswers) {
    throw InputError(file_, "", fmt::format("{} columns; at most {} are read", header.size(), kMaxAnswers));
  }
  const auto it = std::find_if(header.begin(), header.end(),
                               [](const std::string& h) { return ascii_lower(trim_blanks(h)) == "student"; });
  if (it == header.end())
    throw InputError(file_, "", fmt::format("row {}: the header has no \"student\" column", records_[0].row));
  student_ = static_cast<size_t>(it - header.begin());
}

std::string AnswersTable::student(size_t r) const {
  const auto& fields = records_.at(r + 1).fields;
  std::string id(student_ < fields.size() ? trim_blanks(fields[student_]) : std::string_view());
  if (id.empty()) fail(r + 1, student_, "no student id");
  return id;
}

std::string AnswersTable::where(size_t record, size_t k) const {
  const auto& header = records_[0].fields;
  return fmt::format("row {}, column {} {}", records_[record].row, column_letters(k),
                     quote(k < header.size() ? trim_blanks(header[k]) : ""));
}

void AnswersTable::fail(size_t record, size_t k, const std::string& message) const {
  throw InputError(file_, "", where(record, k) + ": " + message);
}

std::vector<std::string> answer_columns(const std::string& id, ValueKind kind) {
  if (kind == ValueKind::Number) return {id};
  const char* const axes = kind == ValueKind::Colour ? "rgb" : "xyz";
  return {id + "." + axes[0], id + "." + axes[1], id + "." + axes[2]};
}

std::vector<AnswersTable::Column> AnswersTable::columns(const Marker& marker) const {
  const Derivation& d = marker.key();
  const std::string& point_name = marker.problem().point.name;
  const auto& header = records_[0].fields;
  std::vector<Column> out(header.size());
  std::vector<int> seen(d.steps().size() * 3, -1);       // by step and component: the column that gives it
  std::map<std::string, std::array<int, 3>> seen_entry;  // likewise by table entry
  auto step_named = [&](const std::string& id) -> const Step* {
    if (const Step* s = d.find_step(id)) return s;
    const std::string resolved = resolve_step_id(id, d, point_name);
    return resolved.empty() ? nullptr : d.find_step(resolved);
  };
  // The kind of value of a step or table entry named id, or nothing.
  auto kind_of = [&](const std::string& id, const Step*& step) -> std::optional<ValueKind> {
    step = step_named(id);
    if (step) return d.value(*step).kind;
    return marker.table_entry_kind(id);
  };
  for (size_t k = 0; k < header.size(); ++k) {
    if (k == student_) continue;
    const std::string h(trim_blanks(header[k]));
    if (h.empty()) continue;  // a column with no header: its cells must be empty (submission says so)
    Column& c = out[k];
    const Step* step = nullptr;
    std::string id = h;
    std::optional<ValueKind> kind = kind_of(h, step);
    if (kind && *kind != ValueKind::Number) {
      const std::vector<std::string> three = answer_columns(h, *kind);
      fail(0, k,
           fmt::format("{} is a {}: give it in three columns, {}, {} and {}", quote(h),
                       *kind == ValueKind::Colour ? "colour" : "vector", three[0], three[1], three[2]));
    }
    if (!kind && h.size() > 2 && h[h.size() - 2] == '.') {
      const std::string base = h.substr(0, h.size() - 2);
      const std::string_view xyz = "xyz", rgb = "rgb";
      const char axis = h.back();
      const bool colour_axis = rgb.find(axis) != rgb.npos;
      if (xyz.find(axis) != xyz.npos || colour_axis) {
        if (const auto base_kind = kind_of(base, step)) {
          if (*base_kind == ValueKind::Number)
            fail(0, k, fmt::format("{} is a number: its column is {}", quote(base), quote(base)));
          if ((*base_kind == ValueKind::Colour) != colour_axis) {
            fail(0, k,
                 fmt::format("{} is a {}: its columns end in {}", quote(base), value_kind_name(*base_kind),
                             *base_kind == ValueKind::Colour ? ".r, .g and .b" : ".x, .y and .z"));
          }
          kind = base_kind;
          id = base;
          c.component = static_cast<int>((colour_axis ? rgb : xyz).find(axis));
        }
      }
    }
    if (!kind) {
      c.kind = Column::Kind::Unknown;
      continue;
    }
    c.value = *kind;
    int* first = nullptr;
    if (step) {
      c.kind = Column::Kind::Step;
      c.step = d.index(*step);
      first = &seen[c.step * 3 + static_cast<size_t>(c.component)];
    } else {
      c.kind = Column::Kind::Table;
      c.entry = id;
      first = &seen_entry.try_emplace(id, std::array<int, 3>{-1, -1, -1}).first->second[c.component];
    }
    if (*first >= 0) {
      fail(0, k,
           fmt::format("the same as column {}; give each step once", column_letters(static_cast<size_t>(*first))));
    }
    *first = static_cast<int>(k);
  }
  // A vector or colour has all three of its columns, or none.
  for (size_t k = 0; k < out.size(); ++k) {
    const Column& c = out[k];
    if ((c.kind != Column::Kind::Step && c.kind != Column::Kind::Table) || c.value == ValueKind::Number) continue;
    for (int i = 0; i < 3; ++i) {
      const int at =
          c.kind == Column::Kind::Step ? seen[c.step * 3 + static_cast<size_t>(i)] : seen_entry.at(c.entry)[i];
      if (at >= 0) continue;
      const std::string h(trim_blanks(header[k]));
      fail(0, k,
           fmt::format("no column {} beside it",
                       quote(h.substr(0, h.size() - 1) + (c.value == ValueKind::Colour ? "rgb" : "xyz")[i])));
    }
  }
  return out;
}

void AnswersTable::check_columns(const Marker& marker) const { columns(marker); }

Submission AnswersTable::submission(size_t r, const Marker& marker) const {
  const Derivation& d = marker.key();
  const size_t record = r + 1;
  const auto& fields = records_.at(record).fields;
  const auto& header = records_[0].fields;
  const std::vector<Column> cols = columns(marker);
  if (fields.size() > header.size()) {
    fail(record, header.size(), fmt::format("a cell beyond the header's {} columns", header.size()));
  }
  Submission s;
  s.file = fmt::format("{}:{}", file_, records_[record].row);
  s.student = student(r);
  // Each step's or table entry's answer as its cells give it, in the order of the header.
  struct Given {
    const Column* column = nullptr;  // the first column seen, for a message
    size_t k = 0;                    // and its index
    Value value;
    std::vector<std::string> typed;
    int count = 0;     // components given
    bool bad = false;  // a cell that holds no number
  };
  std::vector<Given> given;
  for (size_t k = 0; k < fields.size(); ++k) {
    if (k == student_) continue;
    const std::string_view cell = trim_blanks(fields[k]);
    const Column& c = cols[k];
    if (c.kind == Column::Kind::Skip) {
      if (!cell.empty()) fail(record, k, "a cell under no header");
      continue;
    }
    if (cell.empty()) continue;  // not handed in
    std::string why, typed;
    const std::optional<double> v = cell_number(cell, separator_ == ';', why, typed);
    if (c.kind == Column::Kind::Unknown) {
      s.unknown.emplace_back(std::string(trim_blanks(header[k])),
                             v ? nlohmann::json(*v) : nlohmann::json(std::string(cell)));
      continue;
    }
    const std::string& id = c.id(d);
    auto it = std::find_if(given.begin(), given.end(), [&](const Given& g) { return g.column->id(d) == id; });
    if (it == given.end()) {
      Given g;
      g.column = &c;
      g.k = k;
      g.value.kind = c.value;
      g.typed.resize(static_cast<size_t>(g.value.size()));
      given.push_back(std::move(g));
      it = given.end() - 1;
    }
    if (!v) {
      if (!it->bad) s.bad.push_back({id, std::string(cell), file_ + ": " + where(record, k), why});
      it->bad = true;
      continue;
    }
    it->value[c.component] = *v;
    it->typed[static_cast<size_t>(c.component)] = typed;
    ++it->count;
  }
  // A vector or colour is handed in whole or not at all (one with a cell that holds no number is marked incorrect).
  for (const Given& g : given) {
    if (g.bad || g.count == g.value.size()) continue;
    for (size_t k = 0; k < cols.size(); ++k) {
      const bool empty = k >= fields.size() || trim_blanks(fields[k]).empty();
      if (cols[k].kind == g.column->kind && cols[k].kind != Column::Kind::Unknown && cols[k].id(d) == g.column->id(d) &&
          empty) {
        fail(record, k, fmt::format("empty, but {} is given: give all three or none", quote(trim_blanks(header[g.k]))));
      }
    }
  }
  // The steps in derivation order, as JSON's are; a table entry goes where JSON puts one.
  std::vector<const Given*> steps;
  for (const Given& g : given) {
    if (g.bad) continue;
    const std::string& id = g.column->id(d);
    if (std::none_of(g.typed.begin(), g.typed.end(), [](const std::string& t) { return t.empty(); }))
      s.typed.push_back(typed_from(id, g.typed, g.value));
    if (g.column->kind == Column::Kind::Step) {
      steps.push_back(&g);
    } else if (g.value.is_number()) {
      s.unknown.emplace_back(id, nlohmann::json(g.value.num()));
    } else {
      s.unknown.emplace_back(id, nlohmann::json{g.value[0], g.value[1], g.value[2]});
    }
  }
  std::sort(steps.begin(), steps.end(),
            [](const Given* a, const Given* b) { return a->column->step < b->column->step; });
  s.answers.reserve(steps.size());
  for (const Given* g : steps) s.answers.emplace_back(d.name(d.steps()[g->column->step]), g->value);
  return s;
}

}  // namespace shadestep
