// libFuzzer target: a student's answer file, as `shadestep check` reads it, marked against
// each of a few fixed problems from problems/ (one in colour, one at a single point, one
// with a point light, Blinn and attenuation, and Rogers' with a "checking" object). Every
// report is rendered: Markdown, JSON, and a gradebook CSV row (an error row when the file
// is refused). See output_checks.h for what is a finding.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "check/checker.h"
#include "check/render_check.h"
#include "output_checks.h"
#include "problem/json_reader.h"

using namespace shadestep;

namespace {

const std::string kFile = "answers.json";

nlohmann::json read_problem(const std::string& name) {
  const std::string path = std::string(SHADESTEP_SOURCE_DIR) + "/problems/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) fuzz::finding("cannot read the fixed problem", path);
  return nlohmann::json::parse(in);
}

std::vector<std::unique_ptr<Marker>> make_markers() {
  std::vector<std::unique_ptr<Marker>> markers;
  for (const char* name : {"rogers-surface.json", "cyan-lacquer-colour.json", "cyan-lacquer-at-a-point.json",
                           "sphere-probe-blinn-falloff.json"}) {
    markers.push_back(std::make_unique<Marker>(parse_problem(read_problem(name), name)));
  }
  nlohmann::json rogers = read_problem("rogers-surface.json");
  rogers["checking"] = {{"tolerance", "abs:0.05"},
                        {"required", {"flat", "gouraud.I_A", "gouraud.I_Q", "gouraud", "phong.N_P", "phong"}},
                        {"weights", {{"gouraud", 2}, {"phong", 3}}},
                        {"follow_through_credit", 0.5}};
  markers.push_back(std::make_unique<Marker>(parse_problem(rogers, "rogers-checking.json")));
  return markers;
}

const std::vector<std::unique_ptr<Marker>>& markers() {
  static const std::vector<std::unique_ptr<Marker>> all = make_markers();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Checks checks(text, kFile);
  nlohmann::json document;
  try {
    document = parse_json_text(text, kFile);
    checks.saw(document);
  } catch (const InputError& e) {
    checks.error(e);
    return 0;
  } catch (const std::exception& e) {
    fuzz::unexpected_exception(e);
  }
  for (const auto& marker : markers()) {
    try {
      const Report report =
          marker->mark(parse_submission(document, kFile, marker->key(), marker->problem().point.name));
      checks.output("check_markdown", check_markdown(*marker, report));
      checks.json_output("check_json", check_json(*marker, report));
      checks.output("gradebook_csv", gradebook_csv(*marker, {{kFile, report, ""}}));
    } catch (const InputError& e) {
      checks.error(e);
      checks.output("gradebook_csv", gradebook_csv(*marker, {{kFile, std::nullopt, e.what()}}));
    } catch (const std::exception& e) {
      fuzz::unexpected_exception(e);
    }
  }
  return 0;
}
