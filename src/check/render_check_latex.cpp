#include <fmt/format.h>

#include "check/render_check.h"
#include "problem/json_reader.h"
#include "render/render_json.h"
#include "render/render_latex.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

using namespace report_parts;

namespace {

std::string tex(const std::string& rich) {
  std::string out;
  append_rich(out, rich, append_latex_escaped, append_dollar_math);
  return out;
}

std::string tex_words(const Marker& marker, const std::string& id) {
  const Derivation& key = marker.key();
  const Step* step = key.find_step(id);
  if (!step) return "\\texttt{" + latex_escape_text(id) + "}";  // an unknown id, as written
  return latex_escape_text(step_words(key.quantity(*step).id)) + ", $" + key.quantity(*step).symbol + "$";
}

std::string rule_sentence(const Marker& marker) {
  return marker.rules().repeated_once
             ? "A mistake repeated at a later step costs marks once (repeated\\_mistake: once)."
             : "A mistake costs marks at every step it is made (repeated\\_mistake: every).";
}

}  // namespace

std::string check_latex(const Marker& marker, const Report& report) {
  const Derivation& key = marker.key();
  const int base = key.decimals();
  std::string out =
      "% Written by shadestep check.\n\\documentclass[11pt,a4paper]{article}\n\\usepackage[T1]{fontenc}\n"
      "\\usepackage{lmodern}\n\\usepackage{amsmath}\n\\usepackage{array}\n\\usepackage{longtable}\n"
      "\\usepackage[margin=2cm]{geometry}\n\\setlength{\\parindent}{0pt}\n\\setlength{\\parskip}{0.6em}\n\\sloppy\n\n"
      "\\begin{document}\n\n\\section*{Marking: " +
      latex_escape_text(key.title()) + "}\n\n";
  out += "Answers of \\textbf{" + latex_escape_text(student_words(report)) + "}" +
         (report.student.empty() ? "" : " (" + latex_escape_text(report.file) + ")") + ": \\textbf{" +
         score_text(report.score) + " out of " + score_text(report.max) + "}. Tolerance \\texttt{" +
         latex_escape_text(marker.rules().tolerance.spec()) +
         "}: " + latex_escape_text(marker.rules().tolerance.describe()) + ". " + rule_sentence(marker) + "\n\n";
  for (const auto& ill : report.hints ? std::vector<IllConditioned>() : marker.ill_conditioned()) {
    const Step* step = key.find_step(ill.id);
    const int places = marker.rules().tolerance.digits;
    out += "\\textbf{Note:} at " + std::to_string(places) + " decimal place" + (places == 1 ? "" : "s") +
           ", rounding can move " + tex_words(marker, ill.id) + " anywhere in $" +
           range_latex(ill.accepted, range_decimals(ill.accepted, base)) + "$, more than a tenth of its value $" +
           key.display(key.value(*step)) + "$, so this step does not tell a right answer from a wrong one. " +
           (ill.decimals ? "Ask for " + std::to_string(*ill.decimals) + " decimal places to pin it.\n\n"
                         : "No number of decimal places up to 10 pins it.\n\n");
  }
  out +=
      "\\begin{longtable}{@{}>{\\raggedright}p{2.9cm}>{\\raggedright}p{2.2cm}>{\\raggedright}p{2.2cm}"
      ">{\\raggedright}p{4cm}>{\\raggedright}p{2.2cm}>{\\raggedright\\arraybackslash}p{1.4cm}@{}}\n"
      "\\hline\nStep & Given & Key & Accepted & Verdict & Marks \\\\\n\\hline\n\\endhead\n";
  for (const auto& v : report.verdicts) {
    std::string given = "---", expected = "---", accepted = "---";
    if (v.given)
      given = "$" + given_latex(*v.given, v.typed) + "$";
    else if (!v.given_raw.is_null())  // an unknown step's, or a cell that holds no number
      given = "\\texttt{" + latex_escape_text(describe_json(v.given_raw)) + "}";
    if (v.expected) expected = "$" + key.display(*v.expected) + "$";
    if (v.accepted) accepted = "$" + range_latex(*v.accepted, range_decimals(*v.accepted, base)) + "$";
    std::string verdict = status_name(v.status);
    if (v.mistake) verdict += " (" + mistake_code(*v.mistake) + (v.also ? ", " + mistake_code(*v.also) : "") + ")";
    out += tex_words(marker, v.id) + " & " + given + " & " + expected + " & " + accepted + " & " +
           latex_escape_text(verdict) + " & " + latex_escape_text(marks_text(v)) + " \\\\\n";
  }
  out += "\\hline\n\\end{longtable}\n";
  for (const auto& v : report.verdicts) {
    if (v.status == Status::Correct) continue;
    out += "\n\\subsection*{" + tex_words(marker, v.id) + ": " + latex_escape_text(status_name(v.status)) + "}\n\n" +
           tex(v.message) + "\n";
    const Step* step = key.find_step(v.id);
    if (!step || report.hints) continue;  // the solution's numbers are the key's
    out += "\nThe step as the solution works it:\n\\begin{quote}\n" + tex(step->title) + "\n" +
           latex_equation(key, *step) + "\n";
    for (const auto& r : step->remarks) out += "\n" + tex(r) + "\n";
    out += "\\end{quote}\n";
  }
  out +=
      "\n\\textbf{Score: " + score_text(report.score) + " out of " + score_text(report.max) + "}\n\n\\end{document}\n";
  return out;
}

}  // namespace shadestep
