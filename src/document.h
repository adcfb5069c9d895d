// The content of a worked solution, ready for a template: every renderer that writes a
// document (Markdown, LaTeX) fills its template from this, with its own escaping.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "derivation.h"
#include "spec.h"

namespace shadestep {

// How one output format writes text, math and a step's display equation.
struct TextFormat {
  std::function<std::string(const std::string&)> text;         // escapes text from anywhere
  std::function<std::string(const std::string&)> inline_math;  // "$x$"
  std::function<std::string(const Step&)> equation;            // the body of a display equation
};

// The template data of one solved problem:
//   title, statement (when the spec has one), given[], precision, given_steps[],
//   sections[]{technique, heading, intro, steps[]{id, number, title, equation, remarks[]},
//              result, drawback}, results[]{technique, value}, result_symbol.
nlohmann::json document_data(const Problem& p, const Derivation& d, const TextFormat& f);

}  // namespace shadestep
