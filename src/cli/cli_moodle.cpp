// `check --moodle-responses`: a Moodle quiz's attempts marked as `check` marks them.
#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <ostream>

#include "check/checker.h"
#include "check/moodle_responses.h"
#include "check/render_check.h"
#include "cli/cli_check.h"
#include "cli/cli_vary.h"
#include "problem/error.h"
#include "text/quote.h"
#include "text/rich_text.h"

namespace shadestep {

namespace fs = std::filesystem;

namespace {

// Who made each attempt, and the variant it is marked against.
class Attempts {
 public:
  Attempts(const CheckArgs& a, const MoodleResponses& responses) : a_(a), responses_(responses) {}

  // The student of row r: with --variants, the variant its question text names, or else
  // the first of its identity columns that a variant's student is; without, its identity.
  // InputError "FILE: row N: …" for an attempt that no variant is for.
  std::string student(size_t r, const VariantMarkers* variants) const {
    const size_t row = responses_.row(r);
    if (!variants) {
      for (const auto& [header, k] : responses_.identities()) {
        if (std::string v = responses_.cell(r, k); !v.empty()) return v;
      }
      const std::string name = responses_.name(r);
      return name.empty() ? fmt::format("row {}", row) : name;
    }
    if (const auto named = responses_.named_variant(r)) {
      if (!variants->file_of(named->first)) {
        throw InputError(responses_.file(), "",
                         fmt::format("row {}: the question names the variant of {}, which is not in {}", row,
                                     quote(named->first), a_.variants));
      }
      return named->first;
    }
    std::vector<std::string> tried;
    for (const auto& [header, k] : responses_.identities()) {
      const std::string v = responses_.cell(r, k);
      if (v.empty()) continue;
      if (variants->file_of(v)) return v;
      tried.push_back(header + " " + quote(v));
    }
    throw InputError(responses_.file(), "",
                     fmt::format("row {}: no variant in {} is this attempt's: {}", row, a_.variants,
                                 tried.empty() ? std::string("it has no ID number, email address or username, and its "
                                                             "question text names no variant")
                                               : "no variant's student is its " + and_list(tried)));
  }

  // The variant the question text names must be of the template it names.
  void check_template(size_t r, const Marker& marker) const {
    const auto named = responses_.named_variant(r);
    const auto& variant = marker.problem().variant;
    if (!named || !variant) return;
    const std::string stem = fs::path(variant->template_name).stem().string();
    if (!named->second.empty() && named->second != stem) {
      throw InputError(
          responses_.file(), "",
          fmt::format("row {}: the question names template {}, but the variant of {} in {} is of {}", responses_.row(r),
                      quote(named->second), quote(named->first), a_.variants, quote(stem)));
    }
  }

 private:
  const CheckArgs& a_;
  const MoodleResponses& responses_;
};

}  // namespace

int run_check_moodle(const CheckArgs& a, std::ostream& out, std::ostream& err) {
  if (a.gradebook.empty()) {
    throw UsageError("--moodle-responses marks a quiz's attempts: give --gradebook FILE to write the marks to");
  }
  if (!a.output.empty()) throw UsageError("-o writes one report; with --gradebook the marks go to the CSV");
  if (!a.submissions.empty() || a.variants.empty() == a.problem.empty()) {
    throw UsageError("--moodle-responses FILE takes either PROBLEM or --variants DIR, and no answer files");
  }
  const MoodleResponses responses(a.moodle_responses);
  const std::pair<std::string, size_t>* key = responses.grade_key();
  if (a.moodle_gradebook && !key) {
    throw InputError(responses.file(), "",
                     "no \"ID number\", \"Email address\" or \"Username\" column to key Moodle's "
                     "grade import by: download the report with the students' identity shown");
  }
  const std::optional<std::string> tolerance = a.tolerance.empty() ? std::nullopt : std::optional(a.tolerance);
  std::optional<VariantMarkers> variants;
  std::optional<Marker> plain;
  std::vector<std::string> inputs{a.moodle_responses};
  if (!a.variants.empty()) {
    variants.emplace(a.variants, tolerance, &err);
    for (const auto& [student, file] : variants->by_student()) inputs.push_back(file);
  } else {
    plain.emplace(load_problem(a.problem), tolerance);
    warn_indistinct(*plain, a.problem, err);
    inputs.push_back(a.problem);
  }
  const Attempts attempts(a, responses);
  const VariantMarkers* v = variants ? &*variants : nullptr;
  auto where = [&](size_t r) { return fmt::format("{}:{}", responses.file(), responses.row(r)); };
  std::vector<std::pair<std::string, std::string>> names;
  for (size_t r = 0; !a.out_dir.empty() && r < responses.rows(); ++r) {
    try {
      names.emplace_back(attempts.student(r, v), where(r));
    } catch (const InputError&) {  // an error row, with no report
    }
  }
  ReportFiles reports(a, names, inputs);
  Gradebook book(variants ? variants->marker(variants->by_student().begin()->second) : *plain,
                 moodle_grades(a, key ? key->first : "ID number", responses.quiz_grade()));
  const std::vector<std::string> columns = book.columns();
  bool all_passed = true;
  const Detail detail = detail_for(a);
  for (size_t r = 0; r < responses.rows(); ++r) {
    gradebook_row(
        book, responses.file(),
        [&] {
          const std::string student = attempts.student(r, v);
          const Marker& marker = variants ? variants->marker_of(student, responses.file(), "",
                                                                fmt::format("row {}: ", responses.row(r)), &columns)
                                          : *plain;
          attempts.check_template(r, marker);
          return Marked{marker.mark(responses.submission(r, marker, student), detail), &marker,
                        key ? responses.cell(r, key->second) : ""};
        },
        reports, out, all_passed);
  }
  write_file_atomically(a.gradebook, book.csv(), inputs);
  reports.commit();
  return all_passed ? kExitOk : kExitWrongAnswers;
}

}  // namespace shadestep
