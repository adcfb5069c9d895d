#include "cli/cli_vary.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>

#include "check/answers.h"
#include "check/answers_csv.h"
#include "check/checker.h"
#include "check/render_check.h"
#include "cli/cli_check.h"
#include "cli/output_file.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "text/quote.h"
#include "vary/roster.h"
#include "vary/vary.h"

namespace shadestep {

namespace fs = std::filesystem;

void add_vary(CLI::App& app, VaryArgs& a) {
  CLI::App* vary = app.add_subcommand("vary", "Write a variant of a template for each student, or N numbered ones");
  vary->add_option("TEMPLATE", a.template_path, "Template: a problem file with a \"vary\" object")->required();
  CLI::Option* count =
      vary->add_option("--count", a.count, "Write N variants, STEM-001.json, …")->check(CLI::Range(1, 100000));
  CLI::Option* roster = vary->add_option("--roster", a.roster,
                                         "A class list (CSV), as a course exports it: one variant each, STEM-ID.json");
  count->excludes(roster);
  vary->add_option("--id-column", a.id_column,
                   "The roster's column of ids (default: the first of student, username, idnumber, email)")
      ->needs(roster);
  vary->add_option("--seed", a.seed, "The seed (default 1): the same seed and roster give the same files");
  vary->add_option("--out-dir", a.out_dir, "The folder to write the variants into")->required();
}

int run_vary(const VaryArgs& a, std::ostream& out, std::ostream& err) {
  if (a.count == 0 && a.roster.empty()) throw UsageError("vary needs --count N or --roster roster.csv");
  const VaryTemplate t = load_template(a.template_path);
  std::vector<Student> students;
  if (!a.roster.empty()) {
    students = read_roster(a.roster, a.id_column);
  } else {
    const int width = std::max<int>(3, static_cast<int>(std::to_string(a.count).size()));
    for (int i = 1; i <= a.count; ++i) {
      std::string number = fmt::format("{:0{}}", i, width);
      students.push_back({number, "", number});
    }
  }
  const std::vector<Variant> variants = make_variants(t, students, a.seed);

  // Each variant as check will mark it: the steps its tolerance cannot tell from a mistake.
  std::set<std::string> warned;
  for (const auto& v : variants) {
    warn_indistinct(Marker(parse_problem(nlohmann::json::parse(v.text), a.template_path)), a.template_path, err,
                    &warned);
  }
  const std::string stem = fs::path(t.name).stem().string();
  std::error_code ec;
  fs::create_directories(a.out_dir, ec);
  if (ec) throw InputError(a.out_dir, "", "cannot create the folder for the variants: " + ec.message());
  std::vector<std::string> written;
  try {
    for (const auto& v : variants) {
      const std::string path = (fs::path(a.out_dir) / (stem + "-" + v.file_id + ".json")).string();
      check_output_size(path, v.text);
      write_file_atomically(path, v.text, {a.template_path, a.roster});
      written.push_back(path);
    }
  } catch (const InputError&) {
    for (const auto& w : written) fs::remove(w, ec);
    throw;
  }
  out << fmt::format("{} variants of {} in {}\n", variants.size(), escape_controls(t.name), escape_controls(a.out_dir));
  return kExitOk;
}

VariantMarkers::VariantMarkers(const std::string& dir, const std::optional<std::string>& tolerance, std::ostream* warn)
    : dir_(dir), tolerance_(tolerance), warn_(warn) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "", "--variants needs the folder `shadestep vary` wrote");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".json" && !fs::is_directory(entry.path(), ec))
      files.push_back(entry.path().string());
  }
  if (ec) throw InputError(dir, "", "cannot read the folder: " + ec.message());
  if (files.empty()) throw InputError(dir, "", "the folder holds no *.json variants");
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const nlohmann::json document = parse_json_text(read_input_file(file), file);
    const JsonReader root(document, file);
    if (!document.is_object() || !root.has("variant")) root.fail("not a variant: it has no \"variant\" object");
    const JsonReader student = root.at("variant").at("student");
    const std::string stem = fs::path(root.at("variant").at("template").string()).stem().string();
    const auto [it, added] = by_variant_.emplace(std::pair(student.string(), stem), file);
    if (!added) {
      student.fail(
          fmt::format("student {} has a variant of {} in {} too", quote(student.string()), quote(stem), it->second));
    }
    files_.push_back(file);
    if (!by_student_.emplace(student.string(), file).second) several_.insert(student.string());
  }
  for (const std::string& student : several_) by_student_.erase(student);
}

const std::string* VariantMarkers::file_of(const std::string& student) const {
  const auto it = by_student_.find(student);
  return it == by_student_.end() ? nullptr : &it->second;
}

const std::string* VariantMarkers::file_of(const std::string& student, const std::string& stem) const {
  const auto it = by_variant_.find(std::pair(student, stem));
  return it == by_variant_.end() ? nullptr : &it->second;
}

const Marker& VariantMarkers::marker(const std::string& file) {
  auto it = std::find_if(markers_.begin(), markers_.end(), [&](const auto& m) { return m.first == file; });
  if (it == markers_.end()) {
    auto made = std::make_unique<const Marker>(load_problem(file), tolerance_);
    if (warn_) warn_indistinct(*made, file, *warn_, &warned_);
    if (markers_.size() == kMarkersKept) markers_.pop_back();
    it = markers_.emplace(markers_.end(), file, std::move(made));
  }
  std::rotate(markers_.begin(), it, it + 1);
  return *markers_.front().second;
}

const Marker& VariantMarkers::marker_of(const std::string& student, const std::string& file, const std::string& pointer,
                                        const std::string& where, const std::vector<std::string>* columns) {
  const std::string* variant = file_of(student);
  if (!variant && several_.count(student)) {
    throw InputError(file, pointer,
                     where + fmt::format("student {} has variants of several templates in {}: mark each template's "
                                         "answers against a folder of its variants alone",
                                         quote(student), dir_));
  }
  if (!variant)
    throw InputError(file, pointer, where + fmt::format("student {} has no variant in {}", quote(student), dir_));
  const Marker& m = marker(*variant);
  if (columns && m.rules().required != *columns) {
    throw InputError(*variant, "",
                     "its required steps differ from the other variants', so it has no column in the gradebook");
  }
  return m;
}

namespace {

// A JSON submission marked against its student's variant.
Marked mark_json(VariantMarkers& variants, const std::string& file, Detail detail,
                 const std::vector<std::string>* columns) {
  const nlohmann::json document = parse_json_text(read_input_file(file), file);
  const JsonReader root(document, file);
  if (!document.is_object() || !root.has("student"))
    root.fail("names no \"student\", so it has no variant to be marked against");
  const std::string student = root.at("student").string();
  const Marker& marker = variants.marker_of(student, file, root.at("student").pointer(), "", columns);
  return {marker.mark(parse_submission(document, file, marker.key(), marker.problem().point.name), detail), &marker};
}

// Row r of a spreadsheet marked against its student's variant.
Marked mark_row(VariantMarkers& variants, const AnswersTable& table, size_t r, Detail detail,
                const std::vector<std::string>* columns) {
  const std::string student = table.student(r);
  const Marker& marker = variants.marker_of(student, table.file(), "", fmt::format("row {}: ", table.row(r)), columns);
  return {marker.mark(table.submission(r, marker), detail), &marker};
}

// `check --variants DIR SUB -o REPORT`: one submission marked against its variant, and its report.
int check_one_variant(const CheckArgs& a, VariantMarkers& variants, const std::string& file, std::ostream& out) {
  Marked m;
  if (is_answers_csv(file)) {
    const AnswersTable table(file);
    if (table.rows() != 1) {
      throw UsageError(fmt::format("{} holds {} rows of answers: give --gradebook FILE to write their marks to",
                                   table.file(), table.rows()));
    }
    m = mark_row(variants, table, 0, a.hide_expected ? Detail::Hints : Detail::Report, nullptr);
  } else {
    m = mark_json(variants, file, a.hide_expected ? Detail::Hints : Detail::Report, nullptr);
  }
  write_report(a, *m.marker, m.report, {file, *variants.file_of(m.report.student)}, out);
  return m.report.passed() ? kExitOk : kExitWrongAnswers;
}

// An email address, roughly: the gradebook for Moodle is then keyed by "Email address".
bool all_emails(const std::map<std::string, std::string>& by_student) {
  return !by_student.empty() && std::all_of(by_student.begin(), by_student.end(),
                                            [](const auto& s) { return s.first.find('@') != std::string::npos; });
}

}  // namespace

int run_check_variants(const CheckArgs& a, const std::vector<std::string>& submissions, std::ostream& out,
                       std::ostream& err) {
  const std::optional<std::string> tolerance = a.tolerance.empty() ? std::nullopt : std::optional(a.tolerance);
  if (a.gradebook.empty() && submissions.size() != 1) {
    throw UsageError("--variants marks a class: give --gradebook FILE to write the marks to");
  }
  VariantMarkers variants(a.variants, tolerance, &err);
  if (a.gradebook.empty()) return check_one_variant(a, variants, submissions[0], out);
  if (!a.output.empty()) throw UsageError("-o writes one report; with --gradebook the marks go to the CSV");
  std::vector<std::string> inputs = submissions;
  for (const auto& file : variants.files()) inputs.push_back(file);
  ReportFiles reports(
      a, a.out_dir.empty() ? std::vector<std::pair<std::string, std::string>>() : submission_names(submissions),
      inputs);
  // The gradebook's columns: the required steps of the first variant, which every variant of
  // one template shares.
  Gradebook book(variants.marker(variants.files().front()),
                 moodle_grades(a, all_emails(variants.by_student()) ? "Email address" : "ID number"));
  const std::vector<std::string> columns = book.columns();
  bool all_passed = true;
  const Detail detail = detail_for(a);
  for (const auto& file : submissions) {
    if (is_answers_csv(file)) {  // a row each, marked against the variant of its student
      const AnswersTable table(file);
      const Marker& first = variants.marker(variants.files().front());
      table.check_columns(first);
      for (size_t r = 0; r < table.rows(); ++r) {
        gradebook_row(
            book, table.file(), [&] { return mark_row(variants, table, r, detail, &columns); }, reports, out,
            all_passed);
      }
      continue;
    }
    gradebook_row(
        book, file, [&] { return mark_json(variants, file, detail, &columns); }, reports, out, all_passed);
  }
  write_file_atomically(a.gradebook, book.csv(), inputs);
  reports.commit();
  return all_passed ? kExitOk : kExitWrongAnswers;
}

}  // namespace shadestep
