// solve --format page: a self-check page per problem file (render/page.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "render/page.h"

namespace shadestep {

// Writes the page of files[i] to outputs[i] ("" or "-": standard output). With --out-dir
// (batch) a bad file is reported and skipped, as solve does; else the first stops the run.
// answers: when a box's right value is shown (--answers: never, on-request, after:N).
// Throws UsageError when this build has no checker compiled to WebAssembly.
int run_page(const std::vector<std::string>& files, const std::vector<std::string>& outputs, Reveal reveal,
             const std::string& answers, bool batch, std::ostream& out, std::ostream& err);

}  // namespace shadestep
