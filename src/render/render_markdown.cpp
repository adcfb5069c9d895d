#include "render/render_markdown.h"

#include "text/latex.h"
#include "render/templates.h"

namespace shadestep {

namespace {

TextFormat markdown_format() {
  return TextFormat{markdown_escape, [](const std::string& m) { return "$" + m + "$"; },
                    [](const Derivation& d, const Step& s) { return equation_latex(d, s); }};
}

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
  const std::string polygon = p.point.face.empty() ? "The triangle" : "Polygon " + markdown_escape(p.point.face);
  return "![" + polygon + " with the scan line through " + markdown_escape(p.point.edges[0].name) +
         ", " + markdown_escape(p.point.name) + " and " + markdown_escape(p.point.edges[1].name) + "](" + link_target(path) + ")";
}

std::string markdown_pictures(const Pictures& pics, const std::vector<std::string>& paths, int decimals) {
  std::string head = "|", rule = "|", row = "|";
  for (size_t k = 0; k < pics.pictures.size(); ++k) {
    const std::string label = picture_label(pics.pictures[k].technique);
    head += " " + label + " |";
    rule += ":-:|";
    row += " ![" + label + " shading](" + link_target(paths.at(k)) + ") |";
  }
  return head + "\n" + rule + "\n" + row + "\n\n*" + markdown_escape(picture_caption(pics, decimals)) + "*";
}

std::string render_markdown(const std::vector<DocumentProblem>& problems, const DocumentOptions& o,
                            const std::optional<std::string>& template_path) {
  std::string out = render_template("templates/markdown/solution.md.mustache", template_path,
                                    document_set_data(problems, o, markdown_format()));
  // Sections that come out empty leave runs of blank lines behind; one blank line is enough.
  std::string tidy;
  for (char c : out) {
    if (c == '\n' && tidy.size() >= 2 && tidy[tidy.size() - 1] == '\n' && tidy[tidy.size() - 2] == '\n') continue;
    tidy += c;
  }
  while (tidy.size() >= 2 && tidy[tidy.size() - 1] == '\n' && tidy[tidy.size() - 2] == '\n') tidy.pop_back();
  return tidy;
}

}  // namespace shadestep
