#include "render_markdown.h"

#include "document.h"
#include "latex.h"
#include "templates.h"

namespace shadestep {

std::string render_markdown(const Problem& p, const Derivation& d, const std::optional<std::string>& template_path) {
  const TextFormat markdown{markdown_escape, [](const std::string& m) { return "$" + m + "$"; },
                            [](const Step& s) { return equation_latex(s); }};
  std::string out =
      render_template("templates/markdown/solution.md.mustache", template_path, document_data(p, d, markdown));
  // Sections that come out empty leave runs of blank lines behind; one blank line is enough.
  std::string tidy;
  for (char c : out) {
    if (c == '\n' && tidy.size() >= 2 && tidy[tidy.size() - 1] == '\n' && tidy[tidy.size() - 2] == '\n') continue;
    tidy += c;
  }
  return tidy;
}

}  // namespace shadestep
