// The content of a worked solution, ready for a template: every renderer that writes a
// document (Markdown, LaTeX) fills its template from this, with its own escaping.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "derive/derivation.h"
#include "problem/spec.h"

namespace shadestep {

// How one output format writes text, math and a step's display equation.
struct TextFormat {
  std::function<std::string(const std::string&)> text;         // escapes text from anywhere
  std::function<std::string(const std::string&)> inline_math;  // "$x$"
  std::function<std::string(const Derivation&, const Step&)> equation;  // a step's display equation
};

// Which part of each problem a document holds: the question a student sees, the worked
// answer, or both.
enum class Part { Statement, Solution, Both };

// The frame around the problems: the title block, and which part is shown.
struct DocumentOptions {
  Part part = Part::Both;
  std::optional<std::string> title;  // default: the problem's title, or a set's generic one
  std::optional<std::string> course, date;
};

// One solved problem as it goes into a document, with its figure already written in the
// output format ("" for none).
struct DocumentProblem {
  const Problem* problem;
  const Derivation* derivation;
  std::string figure;
  std::string pictures = {};  // the pictures of the shading (--pictures), with the solution; "" for none
};

// The template data of one solved problem:
//   title, statement (the spec's, else composed from the data), statement_composed,
//   given[], precision, given_steps[],
//   sections[]{technique, heading, intro, steps[]{id, number, title, equation, remarks[]},
//              result, drawback (absent for a single point)}, results[]{technique, value}, result_symbol.
nlohmann::json document_data(const Problem& p, const Derivation& d, const TextFormat& f);

// The template data of a whole document: title, course, date, set (several problems),
// statement_part, solution_part, and problems[], each document_data with number,
// heading ("Problem 2: title", in a set only), figure and pictures. A single problem's keys are also
// copied to the top, for templates written for one problem.
nlohmann::json document_set_data(const std::vector<DocumentProblem>& problems, const DocumentOptions& o,
                                 const TextFormat& f);

}  // namespace shadestep
