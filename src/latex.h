// Text from the problem file made safe for LaTeX and for Markdown.
#pragma once

#include <string>

namespace shadestep {

// Text-mode LaTeX: every special character prints as itself, and no command can run.
std::string latex_escape_text(const std::string& text);

// A name as it appears in math, e.g. as a subscript: "A" stays "A", "top" becomes
// "\\mathrm{top}", anything with special characters "\\text{…}" with them escaped.
std::string latex_name(const std::string& name);

// Markdown text: characters that would start emphasis, code, links or math are escaped.
std::string markdown_escape(const std::string& text);

}  // namespace shadestep
