// The self-check page's checker: shadestep's own check/ compiled to WebAssembly (wasm/checker.cmake),
// called from the page's JavaScript with ccall. Each entry takes JSON text and returns JSON
// text, {"error": message} for bad input, so the page marks exactly as `shadestep check
// --format json` does: the same Marker, the same check_json.
#include <emscripten/emscripten.h>

#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "check/answers.h"
#include "check/checker.h"
#include "check/render_check.h"
#include "derive/step_id.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/spec.h"
#include "render/render_json.h"
#include "text/rich_text.h"

namespace {

using shadestep::Marker;

std::string result;              // the text the last call returned (valid until the next call)
std::unique_ptr<Marker> marker;  // the problem's, made once by shadestep_load
std::string problem_file;

const char* give(const nlohmann::json& j) {
  result = j.dump();
  return result.c_str();
}

const char* fail(const std::exception& e) { return give({{"error", e.what()}}); }

}  // namespace

extern "C" {

// Reads and solves the problem (its file's text, named `file` in messages): the derivation
// ("shadestep-derivation/1") and the required steps, or {"error"}.
EMSCRIPTEN_KEEPALIVE const char* shadestep_load(const char* problem_text, const char* file) {
  try {
    problem_file = file;
    marker.reset();
    marker = std::make_unique<Marker>(
        shadestep::parse_problem(shadestep::parse_json_text(problem_text, problem_file), problem_file));
    // Each step in words for the page's headings ("Gouraud: intensity at A"), $…$ for its math.
    nlohmann::json words = nlohmann::json::object();
    for (const auto& step : marker->key().steps()) {
      words[marker->key().name(step)] =
          shadestep::rich_to_plain(shadestep::step_words(marker->key().quantity(step).id));
    }
    return give({{"derivation", shadestep::derivation_json(marker->key())},
                 {"required", marker->rules().required},
                 {"words", words}});
  } catch (const std::exception& e) {
    return fail(e);
  }
}

// Marks an answers file's text (named `file`) against the loaded problem, as `check
// --hide-expected` does (Detail::Hints: the page shows the key's values by its own rule),
// each number standing for what rounds to it at the places typed: check_json's report
// ("shadestep-check/1"), or {"error"}.
EMSCRIPTEN_KEEPALIVE const char* shadestep_mark(const char* answers_text, const char* file) {
  try {
    if (!marker) return give({{"error", "no problem is loaded"}});
    shadestep::JsonNumberTexts texts;
    const nlohmann::json document = shadestep::parse_json_text(answers_text, file, &texts);
    const shadestep::Submission submission =
        shadestep::parse_submission(document, file, marker->key(), marker->problem().point.name, &texts);
    return give(shadestep::check_json(*marker, marker->mark(submission, shadestep::Detail::Hints)));
  } catch (const std::exception& e) {
    return fail(e);
  }
}
}
