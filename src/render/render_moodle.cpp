#include "render/render_moodle.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "derive/step_id.h"
#include "document/document.h"
#include "render/figure.h"
#include "render/templates.h"
#include "text/numbers.h"
#include "text/rich_text.h"
#include "text/xml.h"

namespace shadestep {

namespace {

// Math for Moodle's MathJax filter: inline \( … \), display \[ … \] (the template's), the LaTeX HTML-escaped.
void append_inline_math(std::string& out, std::string_view latex) {
  out += "\\(";
  append_html_escaped(out, latex);
  out += "\\)";
}

TextFormat html_format() {
  return TextFormat{append_html_escaped, append_inline_math,
                    [](const Derivation& d, const Step& s) { return html_escape(equation_latex(d, s)); },
                    false};  // the feedback holds the first steps of a scan-line table, not the table
}

std::string rich_html(const std::string& rich) {
  std::string out;
  append_rich(out, rich, append_html_escaped, append_inline_math);
  return out;
}

// Moodle XML's own escaping (the <text> of every field).
std::string xml_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A category name in Moodle's category path, where / separates the levels and // is a /;
// control characters, which XML cannot hold, dropped.
std::string category_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c == '/')
      out += "//";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out;
}

// {MARKS:NUMERICAL:=value:tolerance#feedback~%0%value:tolerance#feedback…}
std::string sub_question(const MoodleBox& box) {
  std::string out = "{" + std::to_string(box.marks) + ":NUMERICAL:";
  bool first = true;
  for (const auto& a : box.answers) {
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.lo > a.hi) continue;
    if (!first) out += "~";
    first = false;
    out += a.percent == 100 ? std::string("=") : "%" + std::to_string(a.percent) + "%";
    const ClozeRange r = cloze_range(a.lo, a.hi);
    out += r.value + ":" + r.tolerance;
    if (!a.feedback.empty()) out += "#" + cloze_feedback(rich_html(a.feedback));
  }
  return out + "}";
}

// The question text. Each sub-question stands between balanced HTML: Moodle formats the
// text between them piece by piece, so no element may stay open across one.
std::string question_text(const MoodleQuestion& q, const TemplateData& doc, bool figure) {
  const Derivation& d = *q.derivation;
  std::string out;
  // Whose variant it is, first, so that a quiz's responses report (which shows the question
  // text) traces each attempt back to its variant.
  if (q.problem->variant) {
    const std::string stem = std::filesystem::path(q.problem->variant->template_name).stem().string();
    out += "<p>" + cloze_text(html_escape("Variant: " + q.problem->variant->student + " \xc2\xb7 template: " + stem)) +
           "</p>\n";
  }
  out += "<p>" + cloze_text(doc.get("statement")->string_value()) + "</p>\n";
  if (figure) {
    const std::string alt = figure_description(*q.problem);
    out += "<p><img src=\"@@PLUGINFILE@@/figure.svg\" alt=\"" + cloze_text(html_escape(alt)) + "\" /></p>\n";
  }
  if (!q.instructions.empty()) out += "<p>" + cloze_text(rich_html(q.instructions)) + "</p>\n";
  int number = 0;
  for (const auto& s : q.steps) {
    // The step's own words and technique, as the hand-in list has them, not the solution's sentence.
    const Quantity& quantity = d.quantity(*s.step);
    out += "<b>" + std::to_string(++number) + ".</b> " + cloze_text(rich_html(step_words(quantity.id))) + ", ";
    std::string symbol;
    append_inline_math(symbol, quantity.symbol + " =");
    out += cloze_text(symbol) + " ";
    if (s.boxes.size() == 1) {
      out += sub_question(s.boxes[0]);
    } else {
      out += "(";
      for (size_t k = 0; k < s.boxes.size(); ++k) out += (k ? ", " : "") + sub_question(s.boxes[k]);
      out += ")";
    }
    out += "<br />\n";
  }
  return out;
}

}  // namespace

std::string cloze_text(const std::string& html) {
  std::string out;
  for (char c : html) {
    if (c == '{')
      out += "&#123;";
    else if (c == '}')
      out += "&#125;";
    else
      out += c;
  }
  return out;
}

std::string cloze_feedback(const std::string& html) {
  std::string out;
  for (size_t i = 0; i < html.size(); ++i) {
    const char c = html[i];
    const bool after_backslash = i > 0 && html[i - 1] == '\\';
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '{':
        out += "&#123;";
        break;
      case '}':
        out += after_backslash ? "&amp;#125;" : "&#125;";
        break;
      case '#':
        out += after_backslash ? "&amp;#35;" : "#";
        break;
      case '~':
        out += "&#126;";
        break;
      case '\\':
        out += "&#92;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string cloze_number(double x) {
  if (!std::isfinite(x)) return "0";
  if (x == 0) return "0";  // and never "-0"
  return fmt::format("{}", x);
}

namespace {

// n · 10^−places as a decimal: "-0.0075", "2000", "0" (never "-0").
std::string scaled_decimal(long long n, int places) {
  if (n == 0) return "0";
  std::string digits = std::to_string(n < 0 ? -n : n);
  if (places <= 0) {
    digits.append(static_cast<size_t>(-places), '0');
  } else {
    if (digits.size() <= static_cast<size_t>(places)) digits.insert(0, places + 1 - digits.size(), '0');
    digits.insert(digits.size() - places, ".");
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return n < 0 ? "-" + digits : digits;
}

double read_double(const std::string& s) {
  double x = 0;
  read_decimal(s, x);  // the C locale's point, whatever the process's locale
  return x;
}

// The n for which n · 10^−places is the most (up: the least) at most (at least) x, as doubles compare.
long long rounded_out(double x, int places, bool up) {
  auto n = static_cast<long long>(up ? std::ceil(x * std::pow(10.0, places)) : std::floor(x * std::pow(10.0, places)));
  while (!up && read_double(scaled_decimal(n, places)) > x) --n;
  while (up && read_double(scaled_decimal(n, places)) < x) ++n;
  while (!up && read_double(scaled_decimal(n + 1, places)) <= x) ++n;
  while (up && read_double(scaled_decimal(n - 1, places)) >= x) --n;
  return n;
}

// (a + b) / 2 · 10^−places, exactly.
std::string half_sum(long long a, long long b, int places) {
  const long long s = a + b;
  return s % 2 == 0 ? scaled_decimal(s / 2, places) : scaled_decimal(s * 5, places + 1);
}

// x as PHP prints a float at precision 14 and reads it back.
double php_stored(double x) { return read_double(fmt::format("{:.13e}", x)); }

}  // namespace

Interval moodle_accepts(const ClozeRange& r) {
  const double a = php_stored(read_double(r.value));
  const double t = std::fabs(php_stored(read_double(r.tolerance))) + std::pow(10.0, -14) * std::max(1.0, std::fabs(a));
  return {a - t, a + t};
}

ClozeRange cloze_range(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return {"0", "0"};
  const double size = std::max({1.0, std::fabs(lo), std::fabs(hi)});
  const double slack = 1e-12 * size;
  for (int places = -9; size * std::pow(10.0, places) < 1e15; ++places) {
    const long long l = rounded_out(lo, places, false), h = rounded_out(hi, places, true);
    if (lo - read_double(scaled_decimal(l, places)) > slack || read_double(scaled_decimal(h, places)) - hi > slack) {
      continue;
    }
    ClozeRange r{half_sum(l, h, places), half_sum(-l, h, places)};
    const Interval moodle = moodle_accepts(r);
    if (moodle.lo <= lo && hi <= moodle.hi) return r;
  }
  // Not reached for numbers of at most 1e9 in size: the shortest decimals, widened by the slack.
  return {cloze_number(lo + 0.5 * (hi - lo)), cloze_number(0.5 * (hi - lo) + slack)};
}

std::string base64(const std::string& bytes) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string moodle_xml(const std::vector<MoodleQuestion>& questions) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n";
  const std::string* category = nullptr;
  for (const auto& q : questions) {
    if (!category || *category != q.category) {
      out += "  <question type=\"category\">\n    <category><text>" +
             xml_text("$course$/top/" + category_name(q.category)) + "</text></category>\n  </question>\n";
      category = &q.category;
    }
    const TemplateData doc = document_data(*q.problem, *q.derivation, html_format());
    const bool figure = has_figure(*q.problem);
    out += "  <question type=\"cloze\">\n";
    const std::string name =
        q.problem->variant ? q.problem->title + " (" + q.problem->variant->student + ")" : q.problem->title;
    out += "    <name><text>" + xml_text(html_escape(name)) + "</text></name>\n";
    out += "    <questiontext format=\"html\">\n      <text>" + xml_text(question_text(q, doc, figure)) + "</text>\n";
    if (figure) {
      out += "      <file name=\"figure.svg\" path=\"/\" encoding=\"base64\">" +
             base64(figure_svg(figure_layout(*q.problem))) + "</file>\n";
    }
    out += "    </questiontext>\n";
    out += "    <generalfeedback format=\"html\">\n      <text>" +
           xml_text(Template::load("templates/moodle/solution.html.mustache", std::nullopt)->render({&doc})) +
           "</text>\n    </generalfeedback>\n";
    out += "    <penalty>0</penalty>\n    <hidden>0</hidden>\n  </question>\n";
  }
  return out + "</quiz>\n";
}

}  // namespace shadestep
