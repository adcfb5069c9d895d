#include "render/page.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "render/templates.h"
#include "text/xml.h"

namespace shadestep {

namespace {

std::string_view asset(std::string_view name) {
  const auto a = page_asset(name);
  if (!a) throw std::logic_error("the page's asset " + std::string(name) + " was not built in");
  return *a;
}

void append_base64(std::string& out, std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[n >> 18], out += kDigits[n >> 12 & 63], out += kDigits[n >> 6 & 63], out += kDigits[n & 63];
  }
  if (i < bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0u);
    out += kDigits[n >> 18], out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += '=';
  }
}

// KaTeX's style with each font as a data: URI (woff2, which every browser that runs
// WebAssembly reads), so that the page loads nothing.
std::string katex_css() {
  const std::string_view css = asset("katex.css");
  std::string out;
  out.reserve(css.size() + 400000);
  size_t at = 0;
  for (;;) {
    const size_t src = css.find("src:url(fonts/", at);
    if (src == std::string_view::npos) break;
    const size_t name = src + 14, close = css.find(')', name);
    const size_t end = css.find_first_of(";}", close);
    out.append(css.substr(at, src - at));
    const std::string font = "fonts/" + std::string(css.substr(name, close - name));
    if (const auto bytes = page_asset(font)) {
      out += "src:url(data:font/woff2;base64,";
      append_base64(out, *bytes);
      out += ") format('woff2')";
    } else {
      out += "src:local('Times New Roman')";  // not installed: KaTeX falls back on a system font
    }
    at = end;
  }
  out.append(css.substr(at));
  return out;
}

// Text for inside a <script> or <style> element: "</" never closes it early.
std::string in_element(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += "\\";
  }
  return out;
}

}  // namespace

std::string render_page(const PageContent& c) {
  const nlohmann::json data{{"file", c.file},
                            {"stem", c.stem},
                            {"problem", c.problem_text},
                            {"student", c.student},
                            {"statement", c.statement},
                            {"solution", c.reveal == Reveal::Never ? std::string() : c.solution},
                            {"figure", c.figure_svg},
                            {"figure_alt", c.figure_alt},
                            {"answers", c.answers},
                            {"decimal_comma", c.decimal_comma},
                            {"reveal", c.reveal == Reveal::Always       ? "always"
                                       : c.reveal == Reveal::AfterCheck ? "after-check"
                                                                        : "never"}};
  // JSON's strings may hold "<\/": the data cannot close its element.
  const std::string data_text = in_element(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  TemplateData d;
  put(d, "version", SHADESTEP_VERSION);
  put(d, "title", html_escape(c.title));
  put(d, "katex_css", katex_css());
  put(d, "data", data_text);
  put(d, "katex_js", std::string(asset("katex.js")));
  put(d, "checker_js", std::string(asset("checker.js")));
  put(d, "page_js", std::string(asset("page.js")));
  return Template::load("templates/page/page.html.mustache", std::nullopt)->render({&d});
}

}  // namespace shadestep
