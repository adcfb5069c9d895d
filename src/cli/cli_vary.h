// The `vary` subcommand, which writes a variant of a template for each student, and the
// marking of submissions against them (`check --variants DIR`).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "check/checker.h"

namespace CLI {
class App;
}

namespace shadestep {

struct CheckArgs;

struct VaryArgs {
  std::string template_path;
  int count = 0;          // --count N: variants 001 … N
  std::string roster;     // --roster roster.csv: one for each student
  std::string id_column;  // --id-column NAME: the roster's column of ids (default: vary/roster.h's kIdColumns)
  uint64_t seed = 1;
  std::string out_dir;
};

// Adds `vary TEMPLATE (--count N | --roster CSV [--id-column NAME]) [--seed S] --out-dir DIR`.
void add_vary(CLI::App& app, VaryArgs& args);

// Writes DIR/STEM-ID.json for each student, the id made safe for a file name (or
// STEM-001.json, … with --count), all or none.
// Each variant's lines of warn_indistinct go to err, a line the same but for its file once.
int run_vary(const VaryArgs& args, std::ostream& out, std::ostream& err);

// The variants in a folder `vary` wrote, by student (every *.json there must be one, and no
// student have two), and the markers of the variants last marked against: a student's
// several files are marked with one, but a class's markers are not all kept (each holds its
// key and every mistaken derivation).
class VariantMarkers {
 public:
  // With warn, the lines of warn_indistinct for each variant when its marker is first made,
  // a line the same but for the variant's file once.
  VariantMarkers(const std::string& dir, const std::optional<std::string>& tolerance, std::ostream* warn = nullptr);
  // Each student's variant file, of students with variants of one template only.
  const std::map<std::string, std::string>& by_student() const { return by_student_; }
  // Every variant file in the folder.
  const std::vector<std::string>& files() const { return files_; }
  // The variant file of the student (a student with variants of several templates has none
  // by student alone), or nullptr.
  const std::string* file_of(const std::string& student) const;
  // The student's variant of the template whose file's stem is `stem` ("rogers-surface"), or nullptr.
  const std::string* file_of(const std::string& student, const std::string& stem) const;
  // The marker of a variant file, made when not among the last kMarkersKept.
  const Marker& marker(const std::string& file);
  // The marker of the student's variant; with columns, its required steps must be those.
  // InputError(file, pointer, where + "student … has no variant in DIR") for a student with none.
  const Marker& marker_of(const std::string& student, const std::string& file, const std::string& pointer,
                          const std::string& where, const std::vector<std::string>* columns);
  static constexpr size_t kMarkersKept = 8;

 private:
  std::string dir_;
  std::optional<std::string> tolerance_;
  std::vector<std::string> files_;
  std::map<std::string, std::string> by_student_;
  std::map<std::pair<std::string, std::string>, std::string> by_variant_;  // by (student, template's stem)
  std::set<std::string> several_;  // students with variants of several templates
  std::vector<std::pair<std::string, std::unique_ptr<const Marker>>> markers_;  // the latest first
  std::ostream* warn_;
  std::set<std::string> warned_;  // the lines said, without their file
};

// `check --variants DIR SUBMISSIONS… --gradebook CSV`: each submission marked against the
// variant in DIR whose "variant" names its "student"; one with no variant is an error row.
// Without --gradebook, one submission, whose report is written to -o (or standard output).
int run_check_variants(const CheckArgs& args, const std::vector<std::string>& submissions, std::ostream& out,
                       std::ostream& err);

}  // namespace shadestep
