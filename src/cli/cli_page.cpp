#include "cli/cli_page.h"

#include <filesystem>
#include <sstream>

#include "cli/output_file.h"
#include "derive/solver.h"
#include "document/document.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/spec.h"
#include "render/figure.h"
#include "render/render_markdown.h"
#include "render/scan_table.h"

namespace shadestep {

namespace {

namespace fs = std::filesystem;

std::string markdown_part(const Problem& p, const Derivation& d, Part part) {
  DocumentOptions document;
  document.part = part;
  std::ostringstream out;  // with its scan-line tables written in
  write_with_tables(out, render_markdown({{&p, &d, "", ""}}, document));
  return out.str();
}

std::string page_of(const std::string& file, const PageRules& rules) {
  PageContent c;
  c.reveal = rules.reveal;
  c.answers = rules.answers;
  c.decimal_comma = rules.decimal_comma;
  c.problem_text = read_input_file(file);
  const Problem p = parse_problem(parse_json_text(c.problem_text, file), file);
  const Derivation d = solve(p);
  validate_checking(p, d);  // a typo in "checking" fails here, not in the student's browser
  c.title = p.title;
  c.file = file == "-" ? "<stdin>" : fs::path(file).filename().string();
  c.stem = file == "-" ? "problem" : fs::path(file).stem().string();
  if (p.variant) c.student = p.variant->student;
  c.statement = markdown_part(p, d, Part::Statement);
  c.solution = markdown_part(p, d, Part::Solution);
  if (has_figure(p)) c.figure_svg = figure_svg(figure_layout(p)), c.figure_alt = figure_description(p);
  return render_page(c);
}

}  // namespace

int run_page(const std::vector<std::string>& files, const std::vector<std::string>& outputs, const PageRules& rules,
             bool batch, std::ostream& out, std::ostream& err) {
  if (!page_available()) {
    throw UsageError(
        "--format page needs the checker compiled to WebAssembly, which this build has not: install Emscripten "
        "(apt-get install emscripten) and build again (scripts/setup)");
  }
  const InputFiles inputs(files);
  int status = kExitOk;
  for (size_t i = 0; i < files.size(); ++i) {
    try {
      const std::string page = page_of(files[i], rules);
      check_output_size(outputs[i], page);
      if (outputs[i].empty() || outputs[i] == "-")
        out << page;
      else
        write_file_atomically(outputs[i], page, inputs);
    } catch (const InputError& e) {
      if (!batch) throw;
      err << e.what() << "\n";
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace shadestep
