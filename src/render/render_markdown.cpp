#include "render/render_markdown.h"

#include "problem/technique_info.h"
#include "render/document_writer.h"
#include "render/figure.h"
#include "render/render_latex.h"
#include "text/markdown.h"

namespace shadestep {

// A display line of Markdown may be about 80 glyphs wide, a page's width (LaTeX's 340 is
// about 57): wider, the equation goes into aligned lines, broken as LaTeX breaks it, inside
// the template's $$ … $$ (KaTeX, MathJax and the page know aligned).
constexpr double kMarkdownLineWidth = 420;

std::string markdown_equation(const Derivation& d, const Step& s) {
  return broken_equation(d, s, {kMarkdownLineWidth, "", "", "\\begin{aligned}\n", "\n\\end{aligned}"});
}

TextFormat markdown_format() { return TextFormat{append_markdown_escaped, append_dollar_math, markdown_equation}; }

namespace {

// A link target with the characters that would end it or break it percent-encoded.
std::string link_target(const std::string& path) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (c <= ' ' || c == '(' || c == ')' || c == '<' || c == '>' || c == '\\' || c == '%' || c >= 0x7f) {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace

std::string markdown_figure(const Problem& p, const std::string& path) {
  return "![" + markdown_escape(figure_description(p)) + "](" + link_target(path) + ")";
}

std::string markdown_pictures(const Pictures& pics, const std::vector<std::string>& paths, int decimals) {
  std::string head = "|", rule = "|", row = "|";
  for (size_t k = 0; k < pics.pictures.size(); ++k) {
    const std::string label = technique_info(pics.pictures[k].technique).words;
    head += " " + label + " |";
    rule += ":-:|";
    row += " ![" + label + " shading](" + link_target(paths.at(k)) + ") |";
  }
  return head + "\n" + rule + "\n" + row + "\n\n*" + markdown_escape(picture_caption(pics, decimals)) + "*";
}

std::string markdown_no_pictures(const std::string& why) { return "*" + markdown_escape(no_pictures_note(why)) + "*"; }

DocumentText render_markdown(const std::vector<DocumentProblem>& problems, const DocumentOptions& o,
                             const std::optional<std::string>& template_path) {
  DocumentText out;
  out.format = TableFormat::Markdown;
  auto writer = markdown_writer(o, problems.size(), template_path, out.sink());
  for (const auto& p : problems) writer->add(p);
  writer->finish();
  return out;
}

}  // namespace shadestep
