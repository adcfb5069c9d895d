// Text from the problem file made safe for LaTeX, for Markdown and for XML.
#pragma once

#include <string>
#include <string_view>

namespace shadestep {

// Text-mode LaTeX: every special character prints as itself, and no command can run.
std::string latex_escape_text(const std::string& text);
void append_latex_escaped(std::string& out, std::string_view text);

// A name as it appears in math, e.g. as a subscript: "A" stays "A", "top" becomes
// "\\mathrm{top}", anything with special characters "\\text{…}" with them escaped.
std::string latex_name(const std::string& name);

// Markdown text: characters that would start emphasis, code, links or math are escaped.
std::string markdown_escape(const std::string& text);
void append_markdown_escaped(std::string& out, std::string_view text);

// The same for text that must stay on one line (a heading, a table cell): line breaks
// become spaces, and text beyond max_length characters is cut, on a character, with an ellipsis.
std::string markdown_escape_line(const std::string& text, size_t max_length = 200);

// XML (and HTML) text or attribute values: & < > " ' as entities, appended to out.
void append_xml_escaped(std::string& out, std::string_view text);

}  // namespace shadestep
