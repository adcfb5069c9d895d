// The self-check page (solve --format page): one HTML file that loads nothing, holding the
// problem's statement and figure, KaTeX, and shadestep's checker compiled to WebAssembly
// (wasm/), which marks in the browser what a student types as `shadestep check` does.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadestep {

// What the page embeds, compiled in at build time (cmake/embed_page.cmake): "checker.js",
// "page.js", "katex.js", "katex.css", "fonts/NAME.woff2". Nothing for what was not built.
std::optional<std::string_view> page_asset(std::string_view name);

// Whether the checker was compiled to WebAssembly into this build (Emscripten was found).
inline bool page_available() { return page_asset("checker.js").has_value(); }

enum class Reveal { Never, AfterCheck, Always };

struct PageContent {
  std::string title;         // plain text
  std::string stem;          // the file's stem, for the downloaded answers' name
  std::string file;          // the problem's file name, for the checker's messages
  std::string problem_text;  // the problem file as it is: solved and marked in the page
  std::string student;       // a variant's student (empty for none)
  std::string statement;     // Markdown (solve --part statement)
  std::string solution;      // Markdown (solve --part solution); not embedded with Reveal::Never
  std::string figure_svg;    // empty for none
  std::string figure_alt;    // what the figure shows, in words (figure_description), for a screen reader
  Reveal reveal = Reveal::Never;
  std::string answers = "after:3";  // when a box's right value is shown: never, on-request or after:N checks
  bool decimal_comma = false;       // a comma in a box is its decimal point
};

// The page. Needs page_available().
std::string render_page(const PageContent& c);

}  // namespace shadestep
