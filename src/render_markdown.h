// The worked solution as Markdown with KaTeX-compatible math.
#pragma once

#include <optional>
#include <string>

#include "derivation.h"
#include "spec.h"

namespace shadestep {

// Fills templates/markdown/solution.md.mustache (or template_path) with the solution.
std::string render_markdown(const Problem& p, const Derivation& d,
                            const std::optional<std::string>& template_path = std::nullopt);

}  // namespace shadestep
