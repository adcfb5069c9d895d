#include "cli/cli_blank.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "check/answers_csv.h"
#include "cli/choices.h"
#include "cli/output_file.h"
#include "derive/solver.h"
#include "problem/csv.h"
#include "problem/error.h"
#include "problem/spec.h"
#include "text/quote.h"

namespace shadestep {

namespace fs = std::filesystem;

namespace {
// The blanks' formats; -o FILE.json or FILE.csv names one by its word.
const Choices<BlankArgs::Format> kBlankFormats{{"json", BlankArgs::Format::Json}, {"csv", BlankArgs::Format::Csv}};
}  // namespace

void add_blank(CLI::App& app, BlankArgs& a) {
  CLI::App* blank = app.add_subcommand(
      "blank", "Write the blank answer file of a problem or variant: every required step to fill in");
  blank->add_option("FILE", a.files, "Problem files or variants (JSON)")->required();
  a.format_option = add_choice<BlankArgs::Format>(blank, "--format", a.format,
                                                  "A JSON answer file each, or one spreadsheet (CSV) of a row each "
                                                  "(default: -o FILE's .json or .csv, else json)",
                                                  kBlankFormats)
                        ->default_str("json");
  blank->add_option("-o,--output", a.output, "Write to this file instead of standard output");
  blank->add_option("--out-dir", a.out_dir, "Write a JSON blank per file into this folder, STEM.json");
}

namespace {

// A required step of a blank: its id and what sort of value it is.
struct BlankStep {
  std::string id;
  ValueKind kind;
  bool operator==(const BlankStep& o) const { return id == o.id && kind == o.kind; }
};

struct Blank {
  std::string file;
  std::string student;  // "" for a problem that is no variant
  std::vector<BlankStep> steps;
};

Blank read_blank(const std::string& path) {
  const Problem p = load_problem(path);
  const Derivation d = solve(p);
  Blank b{p.file, p.variant ? p.variant->student : "", {}};
  for (auto& id : validate_checking(p, d)) {
    const ValueKind kind = d.value(*d.find_step(id)).kind;
    b.steps.push_back({std::move(id), kind});
  }
  return b;
}

std::string json_blank(const Blank& b) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (!b.student.empty()) j["student"] = b.student;
  nlohmann::ordered_json& answers = j["answers"] = nlohmann::ordered_json::object();
  for (const auto& s : b.steps) answers[s.id] = nullptr;
  return j.dump(2) + "\n";
}

std::string csv_blank(const std::vector<Blank>& blanks) {
  std::string out = "student";
  size_t columns = 0;
  for (const auto& s : blanks[0].steps) {
    for (const auto& column : answer_columns(s.id, s.kind)) out += "," + csv_field(column), ++columns;
  }
  out += "\n";
  for (const auto& b : blanks) {
    if (b.steps != blanks[0].steps) {
      throw InputError(b.file, "",
                       fmt::format("its required steps differ from those of {}, so it has no row in one "
                                   "spreadsheet with it",
                                   blanks[0].file));
    }
    out += csv_field(b.student) + std::string(columns, ',') + "\n";
  }
  return out;
}

}  // namespace

int run_blank(BlankArgs a, std::ostream& out) {
  format_from_output(
      a.format, a.format_option->count() > 0, a.output, kBlankFormats,
      [](const std::string& word, BlankArgs::Format) { return "." + word; },
      [](BlankArgs::Format, BlankArgs::Format) { return false; });
  if (!a.output.empty() && !a.out_dir.empty())
    throw UsageError("-o writes one file, --out-dir one per problem: give one of them");
  if (a.format == BlankArgs::Format::Csv && !a.out_dir.empty()) {
    throw UsageError("--format csv writes one spreadsheet of a row per file: give -o FILE, not --out-dir");
  }
  if (a.format == BlankArgs::Format::Json && a.files.size() > 1 && a.out_dir.empty()) {
    throw UsageError("several JSON blanks need --out-dir DIR, one file each (or --format csv, one spreadsheet)");
  }
  std::vector<Blank> blanks;
  for (const auto& file : a.files) blanks.push_back(read_blank(file));
  const InputFiles inputs(a.files);
  if (a.out_dir.empty()) {
    const std::string content = a.format == BlankArgs::Format::Csv ? csv_blank(blanks) : json_blank(blanks[0]);
    check_output_size(a.output, content);
    if (a.output.empty() || a.output == "-")
      write_stdout(out, content);
    else
      write_file_atomically(a.output, content, inputs);
    return kExitOk;
  }
  std::error_code ec;
  fs::create_directories(a.out_dir, ec);
  if (ec) throw InputError(a.out_dir, "", "cannot create the folder for the blanks: " + ec.message());
  const std::vector<std::string> paths = paths_by_stem(a.files, a.out_dir, ".json");
  std::vector<std::string> written;
  try {
    for (size_t i = 0; i < blanks.size(); ++i) {
      const std::string content = json_blank(blanks[i]);
      check_output_size(paths[i], content);
      write_file_atomically(paths[i], content, inputs);
      written.push_back(paths[i]);
    }
  } catch (const InputError&) {
    for (const auto& w : written) fs::remove(w, ec);
    throw;
  }
  out << fmt::format("{} blank{} in {}\n", written.size(), written.size() == 1 ? "" : "s", escape_controls(a.out_dir));
  return kExitOk;
}

}  // namespace shadestep
