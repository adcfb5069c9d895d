// Typesetting a LaTeX document into a PDF with pdflatex.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace shadestep {

// Runs pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error on `latex` in a
// private temporary folder, which it removes afterwards, and returns the PDF's bytes.
// When pdflatex is missing or fails, throws an InputError naming `output` with the first
// LaTeX error line of the log. `files` (name, bytes) are written beside the document first,
// for it to include by name (the pictures).
std::string typeset_pdf(const std::string& latex, const std::string& output,
                        const std::vector<std::pair<std::string, std::string>>& files = {});

// The first error line of a pdflatex log ("! Undefined control sequence."), or "".
std::string first_latex_error(const std::string& log);

}  // namespace shadestep
