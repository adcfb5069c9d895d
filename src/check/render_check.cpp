#include "check/render_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "derive/mistakes.h"
#include "derive/step_id.h"
#include "problem/csv.h"
#include "problem/json_reader.h"
#include "render/render_json.h"
#include "text/markdown.h"
#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

namespace report_parts {

// Enough decimals to tell the ends of a range apart: one more than the width needs.
int range_decimals(const IntervalValue& r, int base) {
  // The narrowest component that is a range at all: one that is a single value but for the
  // slack guarding its edges prints at the base places.
  double w = INFINITY;
  for (int i = 0; i < r.size(); ++i) {
    if (r[i].hi - r[i].lo > 1e-6) w = std::min(w, r[i].hi - r[i].lo);
  }
  if (!std::isfinite(w)) return base;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(w))) + 1, base, 10);
}

std::string range_latex(const IntervalValue& r, int decimals) {
  auto one = [&](Interval i) { return "[" + format_fixed(i.lo, decimals) + ", " + format_fixed(i.hi, decimals) + "]"; };
  switch (r.kind) {
    case ValueKind::Number:
      return one(r[0]);
    case ValueKind::Vector:
      return one(r[0]) + "\\hat{i} + " + one(r[1]) + "\\hat{j} + " + one(r[2]) + "\\hat{k}";
    case ValueKind::Colour:
      return "(" + one(r[0]) + ", " + one(r[1]) + ", " + one(r[2]) + ")";
  }
  return "";
}

std::string typed_latex(const std::string& typed) {
  const size_t e = typed.find('e');
  if (e == std::string::npos) return typed;
  return typed.substr(0, e) + " \\times 10^{" + typed.substr(e + 1) + "}";
}

// A student's number as they wrote it: as typed, when the reader kept it, else its shortest form.
std::string given_latex(const Value& v, const std::vector<std::string>& typed) {
  const bool as_typed = static_cast<int>(typed.size()) == v.size();
  auto one = [&](int i) { return as_typed ? typed_latex(typed[static_cast<size_t>(i)]) : format_given(v[i]); };
  switch (v.kind) {
    case ValueKind::Number:
      return one(0);
    case ValueKind::Vector:
      return vector_latex({one(0), one(1), one(2)}, false);
    case ValueKind::Colour:
      return "(" + one(0) + ", " + one(1) + ", " + one(2) + ")";
  }
  return "";
}

std::string student_words(const Report& report) {
  if (report.student_name.empty() || report.student.empty()) return report.name();
  return report.student_name + " (" + report.student + ")";
}

std::string marks_text(const Verdict& v) {
  return v.required ? score_text(v.credit) + " / " + score_text(v.marks) : "";
}

std::string score_text(double x) { return fmt::format("{}", std::round(x * 1000) / 1000); }

}  // namespace report_parts

using namespace report_parts;

namespace {

std::string md(const std::string& rich) {
  std::string out;
  append_rich(out, rich, append_markdown_escaped, append_dollar_math);
  return out;
}

std::string step_words_of(const Marker& marker, const std::string& id) {
  const Derivation& key = marker.key();
  const Step* step = key.find_step(id);
  if (!step) return markdown_escape_line(id, 64);  // an unknown id, as written
  return markdown_escape(step_words(key.quantity(*step).id)) + ", $" + key.quantity(*step).symbol + "$";
}

std::string words(const Marker& marker, const Verdict& v) { return step_words_of(marker, v.id); }

// A cell of free text, quoted as csv_field quotes it, where one a spreadsheet would run as a
// formula is kept as text: a tab or a carriage return may come before the formula (OWASP's CSV
// injection rules), so a cell starting with one is too. (An id in Moodle's gradebook is written
// by csv_field alone: Moodle matches it letter for letter.)
std::string text_cell(std::string s) {
  if (!s.empty() && std::string_view("=+-@\t\r").find(s[0]) != std::string_view::npos) s = "'" + s;
  return csv_field(s);
}

}  // namespace

std::string check_markdown(const Marker& marker, const Report& report) {
  const Derivation& key = marker.key();
  const int base = key.decimals();
  std::string out = "# Marking: " + markdown_escape_line(key.title()) + "\n\n";
  out +=
      "Answers of **" + markdown_escape_line(student_words(report)) + "**" +
      (report.student.empty() ? "" : " (" + markdown_escape_line(report.file) + ")") + ": **" +
      score_text(report.score) + " out of " + score_text(report.max) + "**. Tolerance `" +
      marker.rules().tolerance.spec() + "`: " + marker.rules().tolerance.describe() + ". " +
      (marker.rules().repeated_once ? "A mistake repeated at a later step costs marks once (`repeated_mistake: once`)."
                                    : "A mistake costs marks at every step it is made (`repeated_mistake: every`).") +
      "\n\n";
  // The lecturer's notes on the tolerance give the key's values: not in a report of hints.
  for (const auto& ill : report.hints ? std::vector<IllConditioned>() : marker.ill_conditioned()) {
    const Step* step = key.find_step(ill.id);
    const int places = marker.rules().tolerance.digits;
    out += "**Note:** at " + std::to_string(places) + " decimal place" + (places == 1 ? "" : "s") +
           ", rounding can move " + step_words_of(marker, ill.id) + " anywhere in $" +
           range_latex(ill.accepted, range_decimals(ill.accepted, base)) + "$, more than a tenth of its value " + "$" +
           key.display(key.value(*step)) + "$, so this step does not tell a right answer from a wrong one. " +
           (ill.decimals ? "Ask for " + std::to_string(*ill.decimals) + " decimal places to pin it.\n\n"
                         : "No number of decimal places up to 10 pins it.\n\n");
  }
  // A vector or a colour takes a line of its own below the table: three of them (the
  // student's, the key's and the accepted range) side by side are wider than a page.
  out += "| Step | Given | Key | Accepted | Verdict | Marks |\n|---|---|---|---|---|---|\n";
  std::string below;
  int wide = 0;
  for (const auto& v : report.verdicts) {
    std::string given = "—", expected = "—", accepted = "—";
    if (v.given)
      given = "$" + given_latex(*v.given, v.typed) + "$";
    else if (!v.given_raw.is_null())  // an unknown step's, or a cell that holds no number
      given = markdown_escape(describe_json(v.given_raw));
    if (v.expected) expected = "$" + key.display(*v.expected) + "$";
    if (v.accepted) accepted = "$" + range_latex(*v.accepted, range_decimals(*v.accepted, base)) + "$";
    std::string verdict = status_name(v.status);
    if (v.mistake) verdict += " (" + mistake_code(*v.mistake) + (v.also ? ", " + mistake_code(*v.also) : "") + ")";
    const bool vectors = (v.given && !v.given->is_number()) || (v.expected && !v.expected->is_number()) ||
                         (v.accepted && !v.accepted->is_number());
    if (vectors) {
      const std::string mark = "(" + std::to_string(++wide) + ")";
      below += "- **" + mark + "** " + words(marker, v) + ": given " + given + "; key " + expected + "; accepted " +
               accepted + ".\n";
      given = expected = accepted = mark;
    }
    out += "| " + words(marker, v) + " | " + given + " | " + expected + " | " + accepted + " | " + verdict + " | " +
           marks_text(v) + " |\n";
  }
  if (!below.empty()) out += "\nVectors and colours, each numbered as in the table:\n\n" + below;
  for (const auto& v : report.verdicts) {
    if (v.status == Status::Correct) continue;
    out += "\n## " + words(marker, v) + ": " + status_name(v.status) + "\n\n" + md(v.message) + "\n";
    const Step* step = key.find_step(v.id);
    if (!step || report.hints) continue;  // the solution's numbers are the key's
    out += "\nThe step as the solution works it:\n\n> " + md(step->title) + "\n>\n> $$" + equation_latex(key, *step) +
           "$$\n";
    for (const auto& r : step->remarks) out += ">\n> " + md(r) + "\n";
  }
  out += "\n**Score: " + score_text(report.score) + " out of " + score_text(report.max) + "**\n";
  return out;
}

nlohmann::json check_json(const Marker& marker, const Report& report) {
  nlohmann::json verdicts = nlohmann::json::array();
  for (const auto& v : report.verdicts) {
    nlohmann::json j{{"id", v.id}, {"status", status_name(v.status)}, {"message", rich_to_plain(v.message)}};
    j["given"] = v.given ? value_json(*v.given) : v.given_raw;
    j["expected"] = v.expected ? value_json(*v.expected) : nlohmann::json();
    if (v.accepted) {
      const IntervalValue& r = *v.accepted;
      if (r.is_number()) {
        j["accepted"] = {r[0].lo, r[0].hi};
      } else {
        j["accepted"] = {{r[0].lo, r[1].lo, r[2].lo}, {r[0].hi, r[1].hi, r[2].hi}};
      }
    } else {
      j["accepted"] = nullptr;
    }
    if (v.mistake) {
      j["mistake"] = mistake_code(*v.mistake);
      nlohmann::json codes = nlohmann::json::array();
      for (Mistake m : v.mistakes()) codes.push_back(mistake_code(m));
      j["mistakes"] = codes;
    }
    if (!v.repeats.empty()) j["repeats"] = v.repeats;
    if (!v.used.empty()) j["used"] = v.used;
    j["required"] = v.required;
    if (v.required) j["marks"] = v.marks, j["credit"] = v.credit;
    verdicts.push_back(j);
  }
  nlohmann::json ill_conditioned = nlohmann::json::array();
  for (const auto& ill : report.hints ? std::vector<IllConditioned>() : marker.ill_conditioned()) {
    ill_conditioned.push_back({{"id", ill.id},
                               {"accepted", {ill.accepted[0].lo, ill.accepted[0].hi}},
                               {"decimals", ill.decimals ? nlohmann::json(*ill.decimals) : nlohmann::json()}});
  }
  // The steps at which the tolerance cannot tell a named mistake from the right answer.
  nlohmann::json indistinct = nlohmann::json::array();
  for (const auto& in : marker.indistinct()) {
    nlohmann::json codes = nlohmann::json::array();
    for (Mistake m : in.mistakes) codes.push_back(mistake_code(m));
    indistinct.push_back({{"id", in.id},
                          {"mistakes", codes},
                          {"decimals", in.decimals ? nlohmann::json(*in.decimals) : nlohmann::json()}});
  }
  nlohmann::json out{{"format", "shadestep-check/1"},
                     {"student", report.student.empty() ? nlohmann::json() : nlohmann::json(report.student)},
                     {"file", report.file},
                     {"tolerance", marker.rules().tolerance.spec()},
                     {"repeated_mistake", marker.rules().repeated_once ? "once" : "every"},
                     {"ill_conditioned", ill_conditioned},
                     {"indistinct", indistinct},
                     {"score", report.score},
                     {"max", report.max},
                     {"verdicts", verdicts}};
  if (report.hints) out["hints"] = true;  // Detail::Hints: no expected values, no ranges
  return out;
}

namespace {

std::vector<GradebookColumn> columns_of(const Marker& marker) {
  std::vector<GradebookColumn> out;
  for (const auto& id : marker.rules().required) {
    out.push_back({id, rich_to_plain(step_words(marker.key().quantity(*marker.key().find(id)).id))});
  }
  return out;
}

}  // namespace

Gradebook::Gradebook(const Marker& columns, std::optional<MoodleGrades> moodle)
    : Gradebook(columns_of(columns), columns.rules().repeated_once, std::move(moodle)) {}

Gradebook::Gradebook(std::vector<GradebookColumn> columns, bool repeated_once, std::optional<MoodleGrades> moodle,
                     size_t questions)
    : repeated_(repeated_once ? "once" : "every"), moodle_(std::move(moodle)), questions_(questions) {
  for (auto& c : columns) required_.push_back(std::move(c.id)), words_.push_back(std::move(c.words));
  if (moodle_) {
    csv_ = csv_field(moodle_->identity) + ",Score,Out of";
    if (moodle_->quiz_grade > 0) csv_ += "," + csv_field("Grade/" + fmt::format("{:.2f}", moodle_->quiz_grade));
    csv_ += ",Feedback\n";
    return;
  }
  csv_ = "student,file,score,max,repeated_mistake";
  for (size_t q = 1; q <= questions_; ++q) csv_ += ",question " + std::to_string(q);
  for (const auto& id : required_) csv_ += "," + text_cell(id);
  csv_ += ",error\n";
}

namespace {

// The verdict of required step id in r, or null when it has none.
const Verdict* verdict_of(const Report& r, const std::string& id) {
  const Verdict* found = nullptr;
  for (const auto& v : r.verdicts) {
    if (v.id == id && v.status != Status::UnknownStep) found = &v;
  }
  return found;
}

}  // namespace

std::string bad_cells_text(const Report& r) {
  std::string out;
  for (const BadCell& b : r.bad) out += (out.empty() ? "" : "; ") + b.where + ": " + b.why;
  return out;
}

namespace {

// A verdict in the words a student reads in Moodle's feedback: "correct", "follows from your
// earlier answers", "incorrect: you left out the ambient term", "not handed in".
std::string verdict_words(const Verdict* v, const Report& r, const std::string& id) {
  if (!v || v->status == Status::Missing) return "not handed in";
  if (v->status == Status::Correct) return "correct";
  if (v->status == Status::FollowThrough) return "follows from your earlier answers";
  std::string out = "incorrect";
  const auto bad = std::find_if(r.bad.begin(), r.bad.end(), [&](const BadCell& b) { return b.id == id; });
  if (bad != r.bad.end()) return out + ": " + bad->why;
  if (v->mistake) out += ": you " + mistake_summary(*v->mistake);
  if (v->also) out += ", and you " + mistake_summary(*v->also);
  return out;
}

}  // namespace

void Gradebook::add(const Report& r, const std::string& identity, const std::vector<double>& question_scores) {
  if (moodle_) {
    std::string feedback = score_text(r.score) + " of " + score_text(r.max) + ".";
    for (size_t i = 0; i < required_.size(); ++i) {
      feedback += " " + words_[i] + ": " + verdict_words(verdict_of(r, required_[i]), r, required_[i]) + ".";
    }
    // The identity as it is: Moodle matches it to a user letter for letter.
    csv_ += csv_field(identity.empty() ? r.name() : identity) + "," + score_text(r.score) + "," + score_text(r.max);
    if (moodle_->quiz_grade > 0) {
      csv_ += "," + fmt::format("{:.2f}", r.max > 0 ? r.score / r.max * moodle_->quiz_grade : 0.0);
    }
    csv_ += "," + text_cell(feedback) + "\n";
    return;
  }
  csv_ += text_cell(r.name()) + "," + text_cell(r.file) + "," + score_text(r.score) + "," + score_text(r.max) + "," +
          repeated_;
  for (size_t q = 0; q < questions_; ++q)
    csv_ += "," + (q < question_scores.size() ? score_text(question_scores[q]) : "");
  for (const auto& id : required_) {
    const Verdict* v = verdict_of(r, id);
    csv_ += ',';
    if (v) csv_ += status_name(v->status);
  }
  csv_ += "," + text_cell(bad_cells_text(r)) + "\n";
}

void Gradebook::add_error(const std::string& file, const std::string& error, const std::string& student) {
  if (moodle_) return;  // no row: an empty grade would clear the student's grade in Moodle
  csv_ += text_cell(student.empty() ? file : student) + "," + text_cell(file) + ",,," + repeated_;
  for (size_t i = 0; i < questions_ + required_.size(); ++i) csv_ += ",";
  csv_ += "," + text_cell(error) + "\n";
}

std::string gradebook_csv(const Marker& marker, const std::vector<GradebookRow>& rows) {
  Gradebook book(marker);
  for (const auto& row : rows) {
    if (row.report)
      book.add(*row.report);
    else
      book.add_error(row.file, row.error);
  }
  return book.csv();
}

}  // namespace shadestep
