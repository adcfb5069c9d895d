#include "cli/cli_check.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>

#include "check/answers_csv.h"
#include "check/checker.h"
#include "check/render_check.h"
#include "check/tolerance.h"
#include "cli/choices.h"
#include "cli/cli_vary.h"
#include "cli/output_file.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "render/pdf.h"
#include "text/latex.h"
#include "text/quote.h"
#include "vary/roster.h"

namespace shadestep {

namespace fs = std::filesystem;

namespace {
// The report's formats; -o FILE.md or FILE.json names one by its word.
const Choices<CheckArgs::Format> kCheckFormats{{"md", CheckArgs::Format::Markdown},
                                               {"json", CheckArgs::Format::Json},
                                               {"tex", CheckArgs::Format::Latex},
                                               {"pdf", CheckArgs::Format::Pdf}};
}  // namespace

void add_check(CLI::App& app, CheckArgs& a) {
  CLI::App* check = app.add_subcommand("check", "Mark a student's answers, or a class's with --gradebook");
  check->add_option("PROBLEM", a.problem, "Problem file (JSON); with --variants, the first answer file");
  check->add_option(
      "ANSWERS", a.submissions,
      "Answer files (JSON), folders of them, or spreadsheets (.csv) of a row per student, with --gradebook");
  a.format_option = add_choice<CheckArgs::Format>(
                        check, "--format", a.format,
                        "Report format (default: -o FILE's .md, .json, .tex or .pdf, else md)", kCheckFormats)
                        ->default_str("md");
  check->add_option("-o,--output", a.output, "Write the report to this file instead of standard output");
  check->add_option("--tolerance", a.tolerance,
                    "abs:A, rel:R, sigfigs:S, decimals:K or rounding:K (overrides the problem)");
  check->add_option("--gradebook", a.gradebook, "Mark every submission and write one CSV row for each to this file");
  check->add_option("--variants", a.variants,
                    "Mark each submission against its student's variant in this folder (shadestep vary)");
  check->add_option("--out-dir", a.out_dir, "With --gradebook, write each submission's report to DIR/STUDENT.EXT too");
  check->add_option("--moodle-responses", a.moodle_responses,
                    "Mark the attempts of a Moodle quiz's Responses report (its CSV download)");
  add_choice<bool>(check, "--gradebook-format", a.moodle_gradebook, "The gradebook's form",
                   {{"shadestep", false}, {"moodle", true}})
      ->default_str("shadestep");
  add_choice<CheckArgs::Attempts>(
      check, "--attempts", a.attempts,
      "With --moodle-responses, which of a user's finished attempts counts, as the quiz's grading method",
      {{"highest", CheckArgs::Attempts::Highest},
       {"first", CheckArgs::Attempts::First},
       {"last", CheckArgs::Attempts::Last}})
      ->default_str("highest");
  check->add_flag("--hide-expected", a.hide_expected,
                  "Reports for students before the answers are out: a wrong value is told what kind of thing is "
                  "wrong (the mistake, or what the step is worked from), never the key's value or range");
  check->add_flag("--decimal-comma", a.decimal_comma,
                  "With --moodle-responses, read one comma in a number as a decimal point (1,20 is 1.2), as "
                  "Moodle does for attempts in a language that writes it so");
  add_max_output(check, a.max_output);
}

namespace {

// The answer files named: files as they are, folders as their *.json files in name order.
std::vector<std::string> expand(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const auto& path : paths) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.path().extension() == ".json" && !fs::is_directory(entry.path(), ec))
        found.push_back(entry.path().string());
    }
    if (ec) throw InputError(path, "", "cannot read the folder: " + ec.message());
    if (found.empty()) throw InputError(path, "", "the folder holds no *.json answer files");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

}  // namespace

std::string report_content(const CheckArgs& a, const Marker& marker, const Report& report, const std::string& output) {
  switch (a.format) {
    case CheckArgs::Format::Json:
      return check_json(marker, report).dump(2) + "\n";
    case CheckArgs::Format::Latex:
      return check_latex(marker, report);
    case CheckArgs::Format::Pdf: {
      const std::string latex = check_latex(marker, report);
      check_output_size(output, latex);
      std::vector<char32_t> missing;  // a character no font has is shown by its code point
      return typeset_pdf(pdflatex_safe(latex, missing), output);
    }
    case CheckArgs::Format::Markdown:
      break;
  }
  return check_markdown(marker, report);
}

std::string report_stem(const std::string& student, const std::string& file) {
  return file_safe_id(student.empty() ? fs::path(file).stem().string() : student);
}

namespace {

const char* report_extension(CheckArgs::Format f) {
  switch (f) {
    case CheckArgs::Format::Json:
      return ".json";
    case CheckArgs::Format::Latex:
      return ".tex";
    case CheckArgs::Format::Pdf:
      return ".pdf";
    case CheckArgs::Format::Markdown:
      break;
  }
  return ".md";
}

}  // namespace

ReportFiles::ReportFiles(const CheckArgs& a, const std::vector<std::pair<std::string, std::string>>& names,
                         const std::vector<std::string>& inputs)
    : args_(a), dir_(a.out_dir), extension_(report_extension(a.format)), inputs_(inputs) {
  if (dir_.empty()) return;
  std::map<std::string, const std::pair<std::string, std::string>*> taken;  // by the stem in lower case
  for (const auto& name : names) {
    const std::string stem = report_stem(name.first, name.second);
    const std::string who =
        name.first.empty() ? quote(name.second) : "student " + quote(name.first) + " (" + name.second + ")";
    if (stem.empty())
      throw UsageError(fmt::format("--out-dir: {} has no file name: its id is over 64 characters", who));
    const auto [it, added] = taken.emplace(ascii_lower(stem), &name);
    if (!added) {
      const auto& other = *it->second;
      throw UsageError(fmt::format(
          "--out-dir: {} and {} would both be reported in {}",
          other.first.empty() ? quote(other.second) : "student " + quote(other.first) + " (" + other.second + ")", who,
          quote((fs::path(dir_) / (stem + extension_)).string())));
    }
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "", "cannot create the folder for the reports: " + ec.message());
}

ReportFiles::~ReportFiles() {
  std::error_code ec;
  for (const auto& w : written_) fs::remove(w, ec);
}

void ReportFiles::write(const Marker& marker, const Report& report) {
  const std::string path = (fs::path(dir_) / (report_stem(report.student, report.file) + extension_)).string();
  const std::string content = report_content(args_, marker, report, path);
  write_file_atomically(path, content, inputs_);
  written_.push_back(path);
}

std::vector<std::pair<std::string, std::string>> submission_names(const std::vector<std::string>& files) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& file : files) {
    if (is_answers_csv(file)) {
      const AnswersTable table(file);
      for (size_t r = 0; r < table.rows(); ++r) {
        try {
          names.emplace_back(table.student(r), fmt::format("{}:{}", table.file(), table.row(r)));
        } catch (const InputError&) {  // no student: an error row, with no report
        }
      }
      continue;
    }
    try {
      const nlohmann::json j = parse_json_text(read_input_file(file), file);
      const auto it = j.is_object() ? j.find("student") : j.end();
      names.emplace_back(it != j.end() && it->is_string() ? it->get<std::string>() : "", file);
    } catch (const InputError&) {  // unreadable: an error row, with no report
    }
  }
  return names;
}

void gradebook_row(Gradebook& book, const std::string& file, const std::function<Marked()>& mark, ReportFiles& reports,
                   std::ostream& out, bool& all_passed) {
  std::optional<Marked> marked;
  try {
    marked.emplace(mark());
  } catch (const InputError& e) {
    all_passed = false;
    out << fmt::format("{}: not marked: {}\n", escape_controls(file), escape_controls(e.message()));
    book.add_error(file, e.what());
    return;
  }
  const Report& report = marked->report;
  all_passed = all_passed && report.passed();
  const std::string bad = bad_cells_text(report);
  out << fmt::format("{}: {} of {}{}\n", escape_controls(report.name()), report.score, report.max,
                     bad.empty() ? "" : " (" + escape_controls(bad) + ")");
  book.add(report);
  if (reports.on()) reports.write(*marked->marker, report);  // a report that cannot be written ends the run
}

std::optional<MoodleGrades> moodle_grades(const CheckArgs& a, const std::string& identity, double quiz_grade) {
  if (!a.moodle_gradebook) return std::nullopt;
  return MoodleGrades{identity, quiz_grade};
}

namespace {

// Whether the file is an answer file: a JSON object with "answers" (read again only when it
// failed as a problem, so a good problem costs nothing).
bool is_answer_file(const std::string& path) {
  try {
    const nlohmann::json j = parse_json_text(read_input_file(path), path);
    return j.is_object() && j.contains("answers");
  } catch (const InputError&) {
    return false;
  }
}

// The problem of `check PROBLEM ANSWERS`; the two given the other way round are said to be.
Problem load_problem_first(const CheckArgs& a) {
  try {
    return load_problem(a.problem);
  } catch (const InputError&) {
    if (a.problem != "-" && is_answer_file(a.problem)) {
      throw UsageError(fmt::format("check takes PROBLEM then ANSWERS, and {} is an answer file: give the problem first",
                                   quote(a.problem)));
    }
    throw;
  }
}

}  // namespace

namespace {

// The options that do not go together, whatever the files.
void check_options(const CheckArgs& a) {
  if (!a.tolerance.empty()) {
    // A bad --tolerance is the command line's fault, whatever the problem: say so first.
    // (The digits of plain "rounding" come from the problem; any will do to validate it.)
    try {
      parse_tolerance(a.tolerance, 0, "--tolerance", "");
    } catch (const InputError& e) {
      throw UsageError("--tolerance: " + e.message());
    }
  }
  if (!a.out_dir.empty() && a.gradebook.empty()) {
    throw UsageError("--out-dir writes a report per submission beside the gradebook: give --gradebook FILE too");
  }
  if (!a.out_dir.empty() && !a.output.empty())
    throw UsageError("-o writes one report; --out-dir a report per submission");
  if (a.moodle_gradebook && a.gradebook.empty()) throw UsageError("--gradebook-format moodle needs --gradebook FILE");
  if (a.format == CheckArgs::Format::Pdf && a.out_dir.empty() && (a.output.empty() || a.output == "-")) {
    throw UsageError("--format pdf writes files: give -o FILE.pdf or --out-dir DIR");
  }
}

// The gradebook of `check PROBLEM SUBMISSIONS… --gradebook CSV`: one unreadable submission
// becomes a row that says why; the others are still marked. Each is marked, its row (and
// report) written and its report let go before the next is read.
int run_gradebook(const CheckArgs& a, const Marker& marker, std::ostream& out) {
  const std::vector<std::string> files = expand(a.submissions);
  std::vector<std::string> inputs = files;
  inputs.push_back(a.problem);
  ReportFiles reports(
      a, a.out_dir.empty() ? std::vector<std::pair<std::string, std::string>>() : submission_names(files), inputs);
  Gradebook book(marker, moodle_grades(a, "ID number"));
  bool all_passed = true;
  const Detail detail = detail_for(a);
  for (const auto& file : files) {
    if (is_answers_csv(file)) {  // a row each; a row with a bad cell says so, and the others are marked
      const AnswersTable table(file);
      table.check_columns(marker);
      for (size_t r = 0; r < table.rows(); ++r) {
        gradebook_row(
            book, table.file(),
            [&] {
              return Marked{marker.mark(table.submission(r, marker), detail), &marker};
            },
            reports, out, all_passed);
      }
      continue;
    }
    gradebook_row(
        book, file,
        [&] {
          return Marked{marker.mark(marker.load(file), detail), &marker};
        },
        reports, out, all_passed);
  }
  write_file_atomically(a.gradebook, book.csv(), inputs);
  reports.commit();
  return all_passed ? kExitOk : kExitWrongAnswers;
}

}  // namespace

void write_report(const CheckArgs& a, const Marker& marker, const Report& report,
                  const std::vector<std::string>& inputs, std::ostream& out) {
  const std::string content = report_content(a, marker, report, a.output);
  check_output_size(a.output, content);
  if (a.output.empty() || a.output == "-")
    out << content;
  else
    write_file_atomically(a.output, content, inputs);
}

int run_check(CheckArgs a, std::ostream& out, std::ostream& err) {
  format_from_output(
      a.format, a.format_option->count() > 0, a.output, kCheckFormats,
      [](const std::string& word, CheckArgs::Format) { return "." + word; },
      [](CheckArgs::Format, CheckArgs::Format) { return false; });
  check_options(a);
  if (a.moodle_responses.empty() && (a.decimal_comma || a.attempts != CheckArgs::Attempts::Highest)) {
    throw UsageError("--attempts and --decimal-comma are for a Moodle quiz's attempts: give --moodle-responses FILE");
  }
  if (!a.moodle_responses.empty()) return run_check_moodle(a, out, err);
  if (!a.variants.empty() && !a.problem.empty()) {  // no PROBLEM: every file named is a submission
    std::vector<std::string> submissions{a.problem};
    submissions.insert(submissions.end(), a.submissions.begin(), a.submissions.end());
    return run_check_variants(a, expand(submissions), out, err);
  }
  if (a.problem.empty() || a.submissions.empty()) {
    throw UsageError(a.variants.empty() ? "check needs PROBLEM and ANSWERS…"
                                        : "--variants DIR needs answer files to mark");
  }
  if (a.gradebook.empty() && a.submissions.size() != 1) {
    throw UsageError("several answer files need --gradebook FILE to write the marks to");
  }
  if (!a.gradebook.empty() && !a.output.empty()) {
    throw UsageError("-o writes one report; with --gradebook the marks go to the CSV");
  }
  const Marker marker(load_problem_first(a), a.tolerance.empty() ? std::nullopt : std::optional(a.tolerance));
  warn_indistinct(marker, marker.problem().file, err);
  if (!a.gradebook.empty()) return run_gradebook(a, marker, out);

  const std::string& file = a.submissions[0];
  const Report report = marker.mark(
      [&] {
        if (!is_answers_csv(file)) return marker.load(file);
        const AnswersTable table(file);
        if (table.rows() != 1) {
          throw UsageError(fmt::format("{} holds {} rows of answers: give --gradebook FILE to write their marks to",
                                       table.file(), table.rows()));
        }
        return table.submission(0, marker);
      }(),
      a.hide_expected ? Detail::Hints : Detail::Report);
  write_report(a, marker, report, {a.problem, file}, out);
  return report.passed() ? kExitOk : kExitWrongAnswers;
}

}  // namespace shadestep
