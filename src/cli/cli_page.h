// solve --format page: a self-check page per problem file (render/page.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "render/page.h"

namespace shadestep {

// What the lecturer chose for a page: when the worked solution is shown (--reveal), when a
// box's right value is (--answers: never, on-request, after:N), and whether a comma in a box is
// its decimal point (--decimal-comma).
struct PageRules {
  Reveal reveal = Reveal::Never;
  std::string answers = "after:3";
  bool decimal_comma = false;
};

// Writes the page of files[i] to outputs[i] ("" or "-": standard output). With --out-dir
// (batch) a bad file is reported and skipped, as solve does; else the first stops the run.
// Throws UsageError when this build has no checker compiled to WebAssembly.
int run_page(const std::vector<std::string>& files, const std::vector<std::string>& outputs, const PageRules& rules,
             bool batch, std::ostream& out, std::ostream& err);

}  // namespace shadestep
