// Helpers shared by the unit tests: a small valid problem to vary, and running the CLI.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.h"
#include "derive/derivation.h"
#include "derive/solver.h"
#include "problem/error.h"
#include "problem/spec.h"

namespace shadestep::testing {

// One flat polygon facing +z lit from +z and seen from +z, with a triangle A, B, C on it:
// every dot product is 1, so I = I_a k_a + I_l (k_d + k_s) = 0.1 + 10 (0.5 + 0.4) = 9.1.
inline nlohmann::json simple_problem() {
  return nlohmann::json::parse(R"({
    "title": "One polygon",
    "faces": [{"name": "1", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "faces": ["1"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}],
    "ambient": 1,
    "viewer": [0, 0, 1],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.4, "n": 3},
    "point": {"name": "P", "face": "1",
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
              "span_ratio": 0.5}
  })");
}

// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shadestep-test-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
  // Writes content to the file `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(path / name, std::ios::binary) << content;
    return file(name);
  }
};

inline Problem parse(const nlohmann::json& j) { return parse_problem(j, "t.json"); }

// The message of the InputError that parsing j raises, or "" if it parses.
inline std::string parse_error(const nlohmann::json& j) {
  try {
    solve(parse(j));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline std::string source_path(const std::string& relative) {
  return std::string(SHADESTEP_SOURCE_DIR) + "/" + relative;
}

// The notes' example, the problem most tests start from.
inline const std::string kRogers = source_path("problems/rogers-surface.json");

// A file's bytes.
inline std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline Problem load(const std::string& problem) { return load_problem(source_path("problems/" + problem)); }

// Every problem in problems/ (not problems/drafts/), by path, sorted.
inline std::vector<std::string> problem_paths() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(source_path("problems"))) {
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct CliResult {
  int status;
  std::string out, err;
};

// err without the lecturer's notes on marking (warn_indistinct's lines): what is left is what
// a test of an error or of a quiet run looks at.
inline std::string without_notes(const std::string& err) {
  std::string out;
  size_t at = 0;
  while (at < err.size()) {
    size_t end = err.find('\n', at);
    end = end == std::string::npos ? err.size() : end + 1;
    const std::string line = err.substr(at, end - at);
    if (line.find(" cannot tell the right answer from ") == std::string::npos) out += line;
    at = end;
  }
  return out;
}

inline CliResult run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int status = run_cli(args, out, err);
  return {status, out.str(), err.str()};
}

// A quantity's carried value by its printed id; a missing id fails the test.
inline const Value& carried(const Derivation& d, const std::string& id) {
  const auto q = d.find(id);
  if (!q) throw std::logic_error("no quantity " + id);
  return d.carried(*q);
}
inline double value_of(const Derivation& d, const std::string& id) { return carried(d, id).num(); }
inline Vec3 vector_of(const Derivation& d, const std::string& id) { return carried(d, id).vec(); }
// The final intensity of a technique, as carried.
inline double result_of(const Derivation& d, Technique t) { return d.carried(*d.result(t)).num(); }
// The printed forms of step id, rendered from its tree.
inline EquationForms forms(const Derivation& d, const std::string& id) { return equation_forms(d, *d.find_step(id)); }
inline const std::string& symbol_of(const Derivation& d, const std::string& id) {
  return d.quantity(*d.find(id)).symbol;
}

}  // namespace shadestep::testing
