#include "cli/cli.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "check/moodle_bank.h"
#include "cli/choices.h"
#include "cli/cli_blank.h"
#include "cli/cli_check.h"
#include "cli/cli_page.h"
#include "cli/cli_vary.h"
#include "cli/output_file.h"
#include "derive/solver.h"
#include "problem/error.h"
#include "problem/limits.h"
#include "problem/suggest.h"
#include "render/document_writer.h"
#include "render/figure.h"
#include "render/pdf.h"
#include "render/picture.h"
#include "render/render_json.h"
#include "render/render_latex.h"
#include "render/render_markdown.h"
#include "render/scan_table.h"
#include "text/latex.h"
#include "text/quote.h"

namespace shadestep {

namespace {

namespace fs = std::filesystem;

enum class Format { Markdown, Json, Tex, Moodle, Pdf, Page };  // Pdf: typeset from Tex; Page: a self-check page

// An output format of `solve`, one row each: the --format choices, the --out-dir extensions,
// the help and what --part, --figures and --pictures mean for it come from these rows. A
// new format is a row here, its renderer in render/, and its case in render() below.
struct FormatInfo {
  Format format;
  const char* name;       // --format NAME
  const char* extension;  // --out-dir's DIR/STEM.EXT
  TableFormat tables;     // how its scan-line tables are written
  // Why an option is refused for it (nullptr where it is taken). --part cuts a document into
  // the question and the answer; --figures writes a figure's SVG (Markdown links it, LaTeX
  // draws the same figure in TikZ); --pictures PNGs it shows.
  const char* part_refused;
  const char* figures_refused;
  const char* pictures_refused;
  const char* document_options_refused;  // --part, --figures, --pictures, --template, --title, --course, --date
};

const FormatInfo kFormats[] = {
    {Format::Markdown, "md", ".md", TableFormat::Markdown, nullptr, nullptr, nullptr, nullptr},
    {Format::Json, "json", ".json", TableFormat::Json,
     "--part is for Markdown and LaTeX; the JSON derivation is always whole",
     nullptr,  // a derivation has no figure: --figures writes the SVGs alone
     "--pictures is for Markdown and LaTeX, which show the pictures; the JSON derivation has none", nullptr},
    // LaTeX draws each figure in TikZ inside the document; --figures writes the same figure's SVG beside it.
    {Format::Tex, "tex", ".tex", TableFormat::Latex, nullptr, nullptr, nullptr, nullptr},
    {Format::Moodle, "moodle", ".xml", TableFormat::Markdown, nullptr, nullptr, nullptr,
     "--format moodle writes a question bank: --part, --figures, --pictures, --template, --title, --course and "
     "--date are not for it"},
    // Typeset from the LaTeX (run_solve turns it into Tex with a.pdf), so as LaTeX for the rest.
    {Format::Pdf, "pdf", ".pdf", TableFormat::Latex, nullptr, nullptr, nullptr, nullptr},
    // A self-check page (solve_pages): the problem file as it is, so document options are not for it.
    {Format::Page, "page", ".html", TableFormat::Markdown, nullptr, nullptr, nullptr, nullptr},
};

const FormatInfo& format_info(Format f) {
  for (const FormatInfo& row : kFormats) {
    if (row.format == f) return row;
  }
  throw std::logic_error("a format with no row");
}

Choices<Format> format_words() {
  Choices<Format> words;
  for (const FormatInfo& row : kFormats) words.emplace_back(row.name, row.format);
  return words;
}

// "STEM.md, .json, .tex or .xml".
std::string extensions_listed() {
  std::string out = "STEM";
  const size_t n = std::size(kFormats);
  for (size_t i = 0; i < n; ++i) out += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kFormats[i].extension;
  return out;
}

struct SolveArgs {
  std::vector<std::string> files;
  Format format = Format::Markdown;
  std::string output;
  std::string out_dir;
  std::optional<int> decimals;
  std::optional<Carry> carry;
  std::optional<Weights> weights;
  std::string template_path;
  bool fragment = false;
  bool pdf = false;  // typeset the LaTeX: --format pdf, or -o FILE.pdf
  Part part = Part::Both;
  std::string figures;
  std::string pictures;
  std::optional<std::string> title, course, date;
  size_t max_output = kMaxOutputBytes;
  size_t max_pixels = kMaxScanPixels;
  CLI::Option* format_option = nullptr;
  Reveal reveal = Reveal::Never;
  CLI::Option* reveal_option = nullptr;
  std::string answers = "after:3";  // --answers (page)
  CLI::Option* answers_option = nullptr;
  bool decimal_comma = false;  // --decimal-comma (page): its students write 1,20
  CLI::Option* decimal_comma_option = nullptr;
};

void add_solve(CLI::App& app, SolveArgs& a) {
  CLI::App* solve = app.add_subcommand("solve", "Write the worked solution of a problem, or a problem set of several");
  solve->add_option("FILE", a.files, "Problem files (JSON); - reads standard input")->required();
  a.format_option = add_choice<Format>(solve, "--format", a.format,
                                       "Output format (default: -o FILE's extension's, else md)", format_words())
                        ->default_str(format_info(Format::Markdown).name);
  solve->add_option("-o,--output", a.output,
                    "Write to this file instead of standard output, in the format of its extension (.md, .json, "
                    ".tex, .pdf, .xml, .html) unless --format says; a .pdf is typeset by pdflatex");
  solve->add_option("--out-dir", a.out_dir,
                    "Write one output per problem file into this folder (" + extensions_listed() +
                        "); a bad file is reported and skipped");
  solve->add_option("--decimals", a.decimals, "Decimal places shown (overrides the problem)")->check(CLI::Range(0, 10));
  add_choice<Carry>(solve, "--carry", a.carry, "Later steps use exact or displayed values", kCarryWords);
  add_choice<Weights>(solve, "--weights", a.weights, "Interpolation weights: linear, or as in the notes",
                      kWeightsWords);
  solve->add_option("--template", a.template_path, "Mustache template to use instead of the built-in frame");
  solve->add_flag("--fragment", a.fragment, "LaTeX: the body alone, for \\input into your own document");
  add_choice<Part>(
      solve, "--part", a.part,
      "The question a student sees, the worked answer, both, or the results alone (a key for markers)",
      {{"statement", Part::Statement}, {"solution", Part::Solution}, {"both", Part::Both}, {"results", Part::Results}})
      ->default_str("both");
  solve->add_option("--figures", a.figures,
                    "Write one SVG figure per problem into this folder: Markdown links it, LaTeX draws it in TikZ");
  solve->add_option("--pictures", a.pictures,
                    "Write PNG pictures of P's polygon shaded by each technique into this folder (STEM-flat.png, "
                    "…), linked or included with the solution");
  solve->add_option("--title", a.title, "Title of the document (default: the problem's, or a set's)");
  solve->add_option("--course", a.course, "Course line under the title");
  solve->add_option("--date", a.date, "Date line under the title");
  a.reveal_option =
      add_choice<Reveal>(solve, "--reveal", a.reveal,
                         "Page: when the worked solution is shown (never: it is not in the page)",
                         {{"never", Reveal::Never}, {"after-check", Reveal::AfterCheck}, {"always", Reveal::Always}})
          ->default_str("never");
  a.decimal_comma_option =
      solve->add_flag("--decimal-comma", a.decimal_comma,
                      "Page: a comma in a box is its decimal point (1,20 is 1.2), for students who write numbers so");
  a.answers_option = solve->add_option(
      "--answers", a.answers,
      "Page: when a box's right value is shown: never, on-request (a button), or after:N checks of that box "
      "(default after:3); until then a wrong value is told what kind of thing is wrong");
  add_max_output(solve, a.max_output);
  solve->add_option("--max-pixels", a.max_pixels,
                    "Refuse an incremental scan-line table of more pixels than this (default 10000000)");
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes the document, its scan-line tables written in their places as it goes out (scan_table.h).
void emit(const DocumentText& content, const std::string& output, const InputFiles& inputs, std::ostream& out) {
  const bool to_stdout = output.empty() || output == "-";
  if (content.tables.empty()) {
    check_output_size(output, content.text);
    if (to_stdout)
      write_stdout(out, content.text);
    else
      write_file_atomically(output, content.text, inputs);
    return;
  }
  // A table far over the limit is refused from its scan lines, before a pixel of it is worked out.
  check_output_least_size(output,
                          content.text.size() + scan_tables_least_size(table_derivations(content), content.format));
  check_output_size(output, size_with_tables(content));
  auto produce = [&](std::ostream& o) { write_with_tables(o, content); };
  if (to_stdout)
    write_stdout(out, produce);
  else
    write_file_streamed(output, produce, inputs);
}

void create_folder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the folder for the " + what + ": " + ec.message());
}

// path as a link from the folder of the Markdown output (the working folder for stdout).
std::string relative_link(const std::string& path, const std::string& output) {
  const fs::path base = output.empty() || output == "-" ? fs::current_path() : fs::absolute(output).parent_path();
  return fs::absolute(path).lexically_normal().lexically_relative(base.lexically_normal()).generic_string();
}

// A problem's pictures (--pictures): drawn, as PNGs, and where they go; or why there are none.
struct DrawnPictures {
  Pictures pictures;
  std::vector<std::string> paths, pngs;
  std::string why;  // when none are drawn: "a single point lies on no polygon"
};

// The pictures of each problem (from files[i]), to be written to stems[i] + "-flat.png", ….
// A problem that cannot be drawn (no positions, a single point) has none: a note on err and
// in the document says why.
std::vector<std::optional<DrawnPictures>> draw_all(const std::vector<std::string>& files,
                                                   const std::vector<std::string>& stems,
                                                   const std::vector<Problem>& problems,
                                                   const std::vector<Derivation>& derivations, std::ostream& err) {
  std::vector<std::optional<DrawnPictures>> out(problems.size());
  if (stems.empty()) return out;
  for (size_t i = 0; i < problems.size(); ++i) {
    std::string why;
    const std::optional<PicturePolygon> polygon = picture_polygon(problems[i], &why);
    if (!polygon) {
      err << (files[i] == "-" ? "<stdin>" : files[i]) << ": no pictures: " << why << "\n";
      out[i] = DrawnPictures{{}, {}, {}, why};
      continue;
    }
    DrawnPictures drawn{draw_pictures(problems[i], derivations[i], *polygon), {}, {}, ""};
    for (size_t k = 0; k < drawn.pictures.pictures.size(); ++k) {
      drawn.paths.push_back(stems[i] + "-" + technique_name(drawn.pictures.pictures[k].technique) + ".png");
      drawn.pngs.push_back(picture_png(drawn.pictures, k));
    }
    out[i] = std::move(drawn);
  }
  return out;
}

// Writes every picture; if one cannot be written, removes those written and rethrows.
void write_pictures(const SolveArgs& a, const std::vector<std::optional<DrawnPictures>>& drawn,
                    const InputFiles& inputs) {
  if (std::none_of(drawn.begin(), drawn.end(), [](const auto& d) { return d && !d->paths.empty(); })) return;
  std::vector<std::string> written;
  try {
    create_folder(a.pictures, "pictures");
    for (const auto& d : drawn) {
      if (!d) continue;
      for (size_t k = 0; k < d->paths.size(); ++k) {
        write_file_atomically(d->paths[k], d->pngs[k], inputs);
        written.push_back(d->paths[k]);
      }
    }
  } catch (const InputError&) {
    std::error_code ec;
    for (const auto& w : written) fs::remove(w, ec);
    throw;
  }
}

// A problem's figure in a's format: TikZ in LaTeX, a link to its SVG (when there is one) in Markdown.
std::string document_figure(const SolveArgs& a, const Problem& p, const std::string& svg, const std::string& output) {
  if (!has_figure(p)) return "";  // a single point: nothing to draw, and no SVG to link
  if (a.format == Format::Tex) return figure_tikz(figure_layout(p));
  if (!svg.empty()) return markdown_figure(p, relative_link(svg, output));
  return "";
}

// The document of the solved problems in a's format, each figure and picture linked as seen
// from `output` (for a PDF, pictures by their name in the folder pdflatex runs in).
// A set of derivations as JSON: one alone, or a set's array ("[\n", its elements with ",\n"
// between them, "\n]\n").
DocumentText json_document(const std::vector<Derivation>& derivations) {
  if (derivations.size() == 1) {
    DocumentText one = derivation_json_text(derivations[0]);
    one.text += "\n";
    return one;
  }
  DocumentText all;
  all.format = TableFormat::Json;
  all.text = "[";
  for (size_t i = 0; i < derivations.size(); ++i) {
    all.text += i ? ",\n" : "\n";
    DocumentText one = derivation_json_text(derivations[i], 2);
    for (DocumentText::Table t : one.tables) {
      t.at += all.text.size();
      all.tables.push_back(t);
    }
    all.text += one.text;
  }
  all.text += derivations.empty() ? "]\n" : "\n]\n";
  return all;
}

DocumentText render(const SolveArgs& a, const std::vector<Problem>& problems,
                    const std::vector<Derivation>& derivations, const std::vector<std::string>& svgs,
                    const std::string& output, const std::vector<std::optional<DrawnPictures>>& pictures = {},
                    std::ostream* warn = nullptr) {
  if (a.format == Format::Moodle) return {moodle_bank(problems, warn), {}, TableFormat::Markdown};
  if (a.format == Format::Json) return json_document(derivations);
  std::vector<DocumentProblem> entries;
  for (size_t i = 0; i < problems.size(); ++i) {
    const std::string figure = document_figure(a, problems[i], svgs.empty() ? "" : svgs[i], output);
    std::string drawn;
    if (i < pictures.size() && pictures[i] && !pictures[i]->why.empty()) {
      drawn = a.format == Format::Tex ? latex_no_pictures(pictures[i]->why) : markdown_no_pictures(pictures[i]->why);
    } else if (i < pictures.size() && pictures[i]) {
      std::vector<std::string> links;
      for (const auto& path : pictures[i]->paths) {
        links.push_back(ends_with(output, ".pdf") ? fs::path(path).filename().string() : relative_link(path, output));
      }
      drawn = a.format == Format::Tex ? latex_pictures(pictures[i]->pictures, links, derivations[i].decimals())
                                      : markdown_pictures(pictures[i]->pictures, links, derivations[i].decimals());
    }
    entries.push_back({&problems[i], &derivations[i], figure, drawn});
  }
  DocumentOptions document;
  document.part = a.part;
  document.title = a.title;
  document.course = a.course;
  document.date = a.date;
  const std::optional<std::string> tmpl = a.template_path.empty() ? std::nullopt : std::optional(a.template_path);
  return a.format == Format::Tex ? render_latex(entries, document, a.fragment, tmpl)
                                 : render_markdown(entries, document, tmpl);
}

// The LaTeX document typeset into the PDF `output`: its scan-line tables written in (within
// the limit, as pdflatex is not given more either), the pictures it includes beside it. A
// character pdflatex has no font for is shown by its code point, and said once on err (the
// .tex keeps them all, for a lecturer's own LuaLaTeX or XeLaTeX).
DocumentText typeset(DocumentText content, const std::string& output,
                     const std::vector<std::optional<DrawnPictures>>& pictures, std::ostream& err) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& d : pictures) {
    for (size_t k = 0; d && k < d->paths.size(); ++k)
      files.emplace_back(fs::path(d->paths[k]).filename().string(), d->pngs[k]);
  }
  if (!content.tables.empty()) {
    check_output_least_size(output,
                            content.text.size() + scan_tables_least_size(table_derivations(content), content.format));
    check_output_size(output, size_with_tables(content));
    std::ostringstream tex;
    write_with_tables(tex, content);
    content = {tex.str(), {}, TableFormat::Latex};
  }
  check_output_size(output, content.text);
  std::vector<char32_t> missing;
  content = {typeset_pdf(pdflatex_safe(content.text, missing), output, files), {}, TableFormat::Latex};
  if (!missing.empty()) {
    std::string codes;
    for (const char32_t c : missing)
      codes += fmt::format("{}U+{:04X}", codes.empty() ? "" : ", ", static_cast<uint32_t>(c));
    err << output << ": no font of pdflatex has " << codes << "; the PDF shows each as [U+…]\n";
  }
  return content;
}

// With `warn`, a problem to be marked (it has a "checking" object, or the key is a Moodle
// bank) gets a line there for each step at which its tolerance cannot tell a named mistake
// from the right answer.
Problem load_and_solve(const std::string& file, const SolveOptions& options, std::vector<Derivation>& derivations,
                       std::ostream* warn) {
  Problem p = apply_options(load_problem(file), options);
  SolveOptions limits;  // the options are applied already; what is left is the table's limit
  limits.max_pixels = options.max_pixels;
  derivations.push_back(solve(p, limits));
  validate_checking(p, derivations.back());  // a typo in "checking" fails here, not in check
  if (warn && p.checking.given) warn_indistinct(Marker(p), file, *warn);
  return p;
}

// Where solve warns about marking: a key (not the statement alone) of a problem that will be
// marked, as one with a "checking" object will (load_and_solve asks it). A Moodle bank's
// boxes are marked as check marks, and its lines come from moodle_bank.
std::ostream* warn_of(const SolveArgs& a, std::ostream& notes) {
  return a.part == Part::Statement || a.format == Format::Moodle ? nullptr : &notes;
}
std::ostream* notes_of(const SolveArgs& a, std::ostream& notes) {
  return a.format == Format::Moodle ? &notes : nullptr;
}

// -o FILE without figures, pictures or a template of one's own: each problem is read, solved, rendered and written
// in turn into a temporary file, renamed to FILE at the end; a bad problem takes it away.
void stream_solve(const SolveArgs& a, const SolveOptions& options, const InputFiles& inputs, std::ostream* warn) {
  write_file_streamed(
      a.output,
      [&](std::ostream& out) {
        // A problem's scan-line tables are written in their places as its text goes out.
        const TableFormat tables = format_info(a.format).tables;
        const Sink sink([&](std::string_view s) { out.write(s.data(), static_cast<std::streamsize>(s.size())); },
                        [&](const DocumentElement& e) { write_table(out, e, tables); });
        DocumentOptions document;
        document.part = a.part;
        document.title = a.title;
        document.course = a.course;
        document.date = a.date;
        std::unique_ptr<DocumentWriter> writer;
        if (a.format == Format::Markdown) writer = markdown_writer(document, a.files.size(), std::nullopt, sink);
        if (a.format == Format::Tex)
          writer = latex_writer(document, a.files.size(), a.fragment, false, std::nullopt, sink);
        const bool set = a.files.size() > 1;
        if (a.format == Format::Json && set) sink("[");
        for (size_t i = 0; i < a.files.size(); ++i) {
          std::vector<Derivation> derivations;
          const Problem p = load_and_solve(a.files[i], options, derivations, warn);
          check_output_least_size(a.output, scan_tables_least_size({&derivations[0]}, tables));
          if (writer) {
            writer->add({&p, &derivations[0], document_figure(a, p, "", a.output)});
          } else {
            sink(set ? (i ? ",\n" : "\n") : "");
            write_with_tables(out, derivation_json_text(derivations[0], set ? 2 : 0));
          }
        }
        if (writer)
          writer->finish();
        else
          sink(set ? "\n]\n" : "\n");
      },
      inputs);
}

// --out-dir: one output per problem file. A bad file is reported by name and skipped; the
// others are still written, and the exit status says that one failed.
int run_batch(const SolveArgs& a, const SolveOptions& options, std::ostream& err, std::ostream& notes) {
  create_folder(a.out_dir, "outputs");
  if (!a.figures.empty()) create_folder(a.figures, "figures");
  const std::vector<std::string> outputs =
      paths_by_stem(a.files, a.out_dir, format_info(a.pdf ? Format::Pdf : a.format).extension);
  const std::vector<std::string> svgs =
      a.figures.empty() ? std::vector<std::string>{} : paths_by_stem(a.files, a.figures, ".svg");
  std::vector<std::string> read = a.files;
  read.push_back(a.template_path);
  const InputFiles inputs(read);
  int status = kExitOk;
  // The pictures' stems are made unique over the whole batch, as the outputs' are.
  const std::vector<std::string> stems =
      a.pictures.empty() ? std::vector<std::string>{} : paths_by_stem(a.files, a.pictures, "");
  for (size_t i = 0; i < a.files.size(); ++i) {
    try {
      std::vector<Derivation> derivations;
      const std::vector<Problem> problems{load_and_solve(a.files[i], options, derivations, warn_of(a, notes))};
      const std::vector<std::string> svg = svgs.empty() ? svgs : std::vector<std::string>{svgs[i]};
      if (!svg.empty() && has_figure(problems[0])) {
        write_file_atomically(svg[0], figure_svg(figure_layout(problems[0])), inputs);
      }
      const auto pictures = stems.empty() ? std::vector<std::optional<DrawnPictures>>(1)
                                          : draw_all({a.files[i]}, {stems[i]}, problems, derivations, err);
      DocumentText content = render(a, problems, derivations, svg, outputs[i], pictures, notes_of(a, notes));
      if (a.pdf) content = typeset(std::move(content), outputs[i], pictures, err);
      write_pictures(a, pictures, inputs);
      emit(content, outputs[i], inputs, err);
    } catch (const InputError& e) {
      err << e.what() << "\n";
      status = kExitBadInput;
    }
  }
  return status;
}

// --format page: a self-check page per problem, written with the problem's own settings, as
// the page's checker solves the problem file as it is.
int solve_pages(const SolveArgs& a, std::ostream& out, std::ostream& err) {
  if (a.decimals || a.carry || a.weights || a.fragment || a.part != Part::Both || !a.figures.empty() ||
      !a.pictures.empty() || !a.template_path.empty() || a.title || a.course || a.date) {
    throw UsageError(
        "--format page marks the problem file as it is: --decimals, --carry, --weights, --fragment, "
        "--part, --figures, --pictures, --template, --title, --course and --date are not for it");
  }
  if (!a.out_dir.empty() && !a.output.empty()) {
    throw UsageError("--out-dir writes one file per problem; -o writes them all into one: give one of them");
  }
  if (a.out_dir.empty() && a.files.size() > 1)
    throw UsageError("a page is one problem's: give --out-dir DIR for several");
  const std::string& answers = a.answers;
  const auto after = answers.rfind("after:", 0) == 0 ? answers.substr(6) : std::string();
  const bool counted = !after.empty() && after.size() <= 3 &&
                       std::all_of(after.begin(), after.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
                       std::stoi(after) >= 1 && std::stoi(after) <= 100;
  if (answers != "never" && answers != "on-request" && !counted) {
    throw UsageError("--answers: expected never, on-request or after:N (N checks of a box, 1 to 100), got " +
                     quote(answers));
  }
  const PageRules rules{a.reveal, answers, a.decimal_comma};
  if (a.out_dir.empty()) return run_page(a.files, {a.output}, rules, false, out, err);
  if (!page_available()) return run_page(a.files, {}, rules, true, out, err);  // says how to get it
  create_folder(a.out_dir, "outputs");
  return run_page(a.files, paths_by_stem(a.files, a.out_dir, ".html"), rules, true, out, err);
}

int run_solve(SolveArgs a, std::ostream& out, std::ostream& err, std::ostream& notes) {
  const bool format_given = a.format_option->count() > 0;
  // -o FILE.EXT is the format of the row with that extension; a PDF is typeset from --format tex.
  format_from_output(
      a.format, format_given, a.output, format_words(),
      [](const std::string&, Format f) { return std::string(format_info(f).extension); },
      [](Format given, Format named) { return given == Format::Tex && named == Format::Pdf; });
  if (a.format == Format::Pdf) {
    if (a.output.empty() && a.out_dir.empty())
      throw UsageError("--format pdf writes files: give -o FILE.pdf or --out-dir DIR");
    if (!a.output.empty() && !ends_with(a.output, ".pdf"))
      throw UsageError("--format pdf writes a PDF: -o names a .pdf file");
    a.format = Format::Tex;
    a.pdf = true;
  }
  a.pdf = a.pdf || ends_with(a.output, ".pdf");
  const bool pdf = a.pdf;
  if (a.format == Format::Page) return solve_pages(a, out, err);
  if (a.reveal_option->count() > 0) throw UsageError("--reveal is for --format page");
  if (a.answers_option->count() > 0) throw UsageError("--answers is for --format page");
  if (a.decimal_comma_option->count() > 0) throw UsageError("--decimal-comma is for --format page");
  if (a.fragment && !format_given) a.format = Format::Tex;
  if (pdf && a.fragment) throw UsageError("a fragment is not a whole document and cannot be typeset alone");
  if (a.fragment && a.format != Format::Tex) throw UsageError("--fragment is for --format tex");
  const FormatInfo& format = format_info(a.format);
  if (a.part != Part::Both && format.part_refused) throw UsageError(format.part_refused);
  if (format.document_options_refused && (a.part != Part::Both || !a.figures.empty() || !a.pictures.empty() ||
                                          !a.template_path.empty() || a.title || a.course || a.date)) {
    throw UsageError(format.document_options_refused);
  }
  if (!a.figures.empty() && format.figures_refused) throw UsageError(format.figures_refused);
  if (!a.pictures.empty() && format.pictures_refused) throw UsageError(format.pictures_refused);
  if (!a.pictures.empty() && a.part == Part::Statement) {
    throw UsageError("--pictures shows the answer, which --part statement leaves out");
  }
  if (!a.out_dir.empty() && !a.output.empty()) {
    throw UsageError("--out-dir writes one file per problem; -o writes them all into one: give one of them");
  }

  SolveOptions options;
  options.decimals = a.decimals;
  options.carry = a.carry;
  options.weights = a.weights;
  options.max_pixels = a.max_pixels;
  if (!a.out_dir.empty()) return run_batch(a, options, err, notes);
  std::vector<std::string> read = a.files;
  read.push_back(a.template_path);
  const InputFiles inputs(read);
  const bool to_file = !a.output.empty() && a.output != "-";
  if (to_file && !pdf && a.figures.empty() && a.pictures.empty() && a.template_path.empty() &&
      a.format != Format::Moodle) {
    stream_solve(a, options, inputs, warn_of(a, notes));
    return kExitOk;
  }
  // Standard output, a PDF, or a document with files beside it: solved whole first, so that
  // a bad problem anywhere leaves nothing written.
  std::vector<Problem> problems;
  std::vector<Derivation> derivations;
  for (const auto& file : a.files) problems.push_back(load_and_solve(file, options, derivations, warn_of(a, notes)));

  const std::vector<std::string> svgs =
      a.figures.empty() ? std::vector<std::string>{} : paths_by_stem(a.files, a.figures, ".svg");
  const auto pictures =
      draw_all(a.files, a.pictures.empty() ? std::vector<std::string>{} : paths_by_stem(a.files, a.pictures, ""),
               problems, derivations, err);
  DocumentText content = render(a, problems, derivations, svgs, a.output, pictures, notes_of(a, notes));
  if (a.format == Format::Json) {
    emit(content, a.output, inputs, out);
    return kExitOk;
  }
  if (pdf) content = typeset(std::move(content), a.output, pictures, err);
  // The document first, then its figures: a failure before (bad input, a LaTeX error, an
  // output that cannot be written) leaves no figure behind, and a figure that cannot be
  // written takes the document that links it away again.
  const bool beside = !a.figures.empty() || !a.pictures.empty();  // files the document links
  if (to_file || !beside) emit(content, a.output, inputs, out);
  if (beside) {
    try {
      if (!a.figures.empty()) create_folder(a.figures, "figures");
      for (size_t i = 0; i < problems.size() && !a.figures.empty(); ++i) {
        if (has_figure(problems[i])) write_file_atomically(svgs[i], figure_svg(figure_layout(problems[i])), inputs);
      }
      write_pictures(a, pictures, inputs);
    } catch (const InputError&) {
      if (to_file) fs::remove(a.output);
      throw;
    }
    if (!to_file) emit(content, a.output, inputs, out);
  }
  return kExitOk;
}

// A mistyped option, which CLI11 reports only as an argument it did not expect: "unknown
// option "--fromat" (did you mean "--format"?)", or "" when every option is the command's.
std::string unknown_option(CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* command = &app;
  for (CLI::App* sub : app.get_subcommands({})) {
    if (!args.empty() && sub->get_name() == args[0]) command = sub;
  }
  std::vector<std::string> names;
  for (const CLI::Option* o : command->get_options()) {
    for (const auto& name : o->get_lnames()) names.push_back("--" + name);
  }
  for (const auto& arg : args) {
    if (arg == "--") break;  // what follows is files
    if (arg.rfind("--", 0) != 0) continue;
    const std::string flag = arg.substr(0, arg.find('='));
    if (std::find(names.begin(), names.end(), flag) == names.end()) {
      return "unknown option " + quote(flag) + did_you_mean(flag, names);
    }
  }
  return "";
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"shadestep: worked solutions to flat, Gouraud and Phong shading problems", "shadestep"};
  app.set_version_flag("--version", std::string("shadestep ") + SHADESTEP_VERSION);
  app.require_subcommand(1);
  // A command line that names its command builds only that command's options: CLI11 makes a
  // dozen allocations for each option, a third of a short run. The others are built for the
  // help that lists them all.
  const std::vector<std::string> commands{"solve", "check", "vary", "blank"};  // each added below
  const bool named = !args.empty() && !args[0].empty() && args[0][0] != '-';
  if (named && std::find(commands.begin(), commands.end(), args[0]) == commands.end()) {
    err << "shadestep: unknown command " << quote(args[0]) << did_you_mean(args[0], commands)
        << "\nRun 'shadestep --help' for usage.\n";
    return kExitBadInput;
  }
  auto wanted = [&](const char* command) { return !named || args[0] == command; };
  SolveArgs solve_args;
  if (wanted("solve")) add_solve(app, solve_args);
  CheckArgs check_args;
  if (wanted("check")) add_check(app, check_args);
  VaryArgs vary_args;
  if (wanted("vary")) add_vary(app, vary_args);
  BlankArgs blank_args;
  if (wanted("blank")) add_blank(app, blank_args);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    out << "shadestep " << SHADESTEP_VERSION << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // CLI11 quotes the command line's words as they are: keep the message on one line.
    const std::string unknown = dynamic_cast<const CLI::ExtrasError*>(&e) ? unknown_option(app, args) : "";
    err << "shadestep: " << escape_controls(unknown.empty() ? e.what() : unknown) << "\n"
        << "Run 'shadestep --help' for usage.\n";
    return kExitBadInput;
  }

  const std::string command = app.get_subcommands().front()->get_name();  // require_subcommand(1)
  set_max_output_bytes(command == "solve" ? solve_args.max_output : check_args.max_output);
  // The lecturer's notes on marking (warn_indistinct) are said once the command has done its
  // work: a bad input is one line, with nothing before it.
  std::ostringstream notes;
  const auto noted = [&](int status) {
    err << notes.str();
    return status;
  };
  try {
    if (command == "solve") return noted(run_solve(solve_args, out, err, notes));
    if (command == "check") return noted(run_check(check_args, out, notes));
    if (command == "vary") return noted(run_vary(vary_args, out, notes));
    if (command == "blank") return run_blank(blank_args, out);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    err << "shadestep: " << escape_controls(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "shadestep: internal error: " << escape_controls(e.what()) << "\n";
    return kExitInternal;
  }
  return kExitBadInput;
}

}  // namespace shadestep
