// The worked solutions as LaTeX (article, amsmath, TikZ), a whole document or a fragment
// for \input into a lecturer's own notes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "derive/derivation.h"
#include "document/document.h"
#include "render/picture.h"
#include "render/scan_table.h"

namespace shadestep {

// The packages a fragment needs, in the order a preamble loads them; the fragment lists
// them in a comment at its top.
extern const std::vector<std::string> kLatexPackages;

// A step's display equation. On one line when it fits; otherwise one `=` per line, aligned,
// and a form still too wide broken before the signs of its top-level terms.
std::string latex_equation(const Derivation& d, const Step& s);
std::string latex_equation(const EquationForms& forms);

// How an equation is set: the width its lines may take (in latex_math_width's points), what
// goes around it on one line, and around its aligned lines when it is broken.
struct EquationLayout {
  double width;
  const char* line_open;
  const char* line_close;
  const char* aligned_open;
  const char* aligned_close;
};
// The equation on one line when it fits `layout.width`, else broken as latex_equation breaks it.
std::string broken_equation(const EquationForms& forms, const EquationLayout& layout);
std::string broken_equation(const Derivation& d, const Step& s, const EquationLayout& layout);

// Rough width in points of math set in display style at 11 pt, enough to decide where to
// break (commands such as \hat count nothing, \frac the wider of its two parts).
double latex_math_width(std::string_view math);

// How LaTeX writes text, inline math and equations: for document_data.
TextFormat latex_format();

// The problems as a document, filling templates/latex/problems.tex.mustache and then
// templates/latex/document.tex.mustache (or template_path) around it. With fragment, the
// problems alone, template_path replacing problems.tex.mustache. The scan-line tables are
// placed in the text (render/scan_table.h).
DocumentText render_latex(const std::vector<DocumentProblem>& problems, const DocumentOptions& o, bool fragment,
                          const std::optional<std::string>& template_path = std::nullopt);

// The LaTeX that includes the pictures written to `paths` (\includegraphics, graphicx; as
// the folder pdflatex runs in sees them), side by side over their labels, and the caption.
// A path LaTeX cannot take as it is (a space, %, #, {, }, ~, \ or anything outside ASCII)
// is an InputError naming it.
std::string latex_pictures(const Pictures& pictures, const std::vector<std::string>& paths, int decimals);
// In their place when there are none, no_pictures_note(why) in italics.
std::string latex_no_pictures(const std::string& why);

}  // namespace shadestep
