#include "cli.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "cli_check.h"
#include "error.h"
#include "output_file.h"
#include "render_json.h"
#include "render_markdown.h"
#include "solver.h"

namespace shadestep {

namespace {

struct SolveArgs {
  std::string file;
  std::string format = "md";
  std::string output;
  std::optional<int> decimals;
  std::string carry, weights, template_path;
};

void add_solve(CLI::App& app, SolveArgs& a) {
  CLI::App* solve = app.add_subcommand("solve", "Write the worked solution of a problem");
  solve->add_option("FILE", a.file, "Problem file (JSON); - reads standard input")->required();
  solve->add_option("--format", a.format, "Output format")->check(CLI::IsMember({"md", "json"}))->default_str("md");
  solve->add_option("-o,--output", a.output, "Write to this file instead of standard output");
  solve->add_option("--decimals", a.decimals, "Decimal places shown (overrides the problem)")->check(CLI::Range(0, 10));
  solve->add_option("--carry", a.carry, "Later steps use exact or displayed values")
      ->check(CLI::IsMember({"exact", "displayed"}));
  solve->add_option("--weights", a.weights, "Interpolation weights: linear, or as in the notes")
      ->check(CLI::IsMember({"linear", "notes"}));
  solve->add_option("--template", a.template_path, "Mustache template to use instead of the built-in frame");
}

void emit(const std::string& content, const std::string& output, const std::vector<std::string>& inputs,
          std::ostream& out) {
  if (output.empty() || output == "-") out << content;
  else write_file_atomically(output, content, inputs);
}

int run_solve(const SolveArgs& a, std::ostream& out) {
  SolveOptions options;
  options.decimals = a.decimals;
  if (!a.carry.empty()) options.carry = a.carry == "exact" ? Carry::Exact : Carry::Displayed;
  if (!a.weights.empty()) options.weights = a.weights == "linear" ? Weights::Linear : Weights::Notes;
  const Problem problem = apply_options(load_problem(a.file), options);
  const Derivation derivation = solve(problem);
  std::string content;
  if (a.format == "json") content = derivation_json(derivation).dump(2) + "\n";
  else content = render_markdown(problem, derivation, a.template_path.empty() ? std::nullopt : std::optional(a.template_path));
  emit(content, a.output, {a.file, a.template_path}, out);
  return kExitOk;
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"shadestep: worked solutions to flat, Gouraud and Phong shading problems", "shadestep"};
  app.set_version_flag("--version", std::string("shadestep ") + SHADESTEP_VERSION);
  app.require_subcommand(1);
  SolveArgs solve_args;
  add_solve(app, solve_args);
  CheckArgs check_args;
  add_check(app, check_args);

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
    err << "shadestep: " << e.what() << "\n" << "Run 'shadestep --help' for usage.\n";
    return kExitBadInput;
  }

  try {
    if (app.got_subcommand("solve")) return run_solve(solve_args, out);
    if (app.got_subcommand("check")) return run_check(check_args, out);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "shadestep: internal error: " << e.what() << "\n";
    return 3;
  }
  return kExitBadInput;
}

}  // namespace shadestep
