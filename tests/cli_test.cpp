#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

using namespace shadestep;
using namespace shadestep::testing;
namespace fs = std::filesystem;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("solve prints the Markdown solution and exits 0", "[cli]") {
  const CliResult r = run({"solve", kRogers});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind("# Rogers' four-plane surface\n", 0) == 0);
  CHECK(r.out.find("| Gouraud shading | 4.47 |") != std::string::npos);
}

TEST_CASE("solve --format json writes the derivation contract", "[cli]") {
  const CliResult r = run({"solve", kRogers, "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "shadestep-derivation/1");
  CHECK(j["steps"][0]["id"] == "given.Lhat");
  CHECK(j["results"]["phong"].get<double>() == Approx(4.4885).margin(1e-4));
}

TEST_CASE("flags override the problem's conventions", "[cli]") {
  const auto j = nlohmann::json::parse(
      run({"solve", kRogers, "--format", "json", "--weights", "linear", "--decimals", "4", "--carry", "displayed"})
          .out);
  CHECK(j["decimals"] == 4);
  CHECK(j["carry"] == "displayed");
  for (const auto& step : j["steps"]) {
    if (step["id"] == "gouraud.I_Q")
      CHECK(step["latex"].get<std::string>().find("(1 - u) I_{A} + u I_{B}") != std::string::npos);
  }
}

TEST_CASE("solve reads the problem from standard input when FILE is -", "[cli]") {
  // Through the real binary, since run_cli reads std::cin.
  const std::string command = std::string(SHADESTEP_BINARY) + " solve - --format json < " + kRogers;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  CHECK(pclose(pipe) == 0);
  CHECK(nlohmann::json::parse(out)["title"] == "Rogers' four-plane surface");
}

TEST_CASE("solve -o writes the whole output to the file and nothing to stdout", "[cli]") {
  TempDir dir;
  const CliResult r = run({"solve", kRogers, "-o", dir.file("rogers.md")});
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(read(dir.file("rogers.md")) == run({"solve", kRogers}).out);
  CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}) == 1);  // no temporary left
}

TEST_CASE("solve -o never overwrites the input", "[cli]") {
  TempDir dir;
  const std::string problem = dir.file("p.json");
  fs::copy_file(kRogers, problem);
  const CliResult r = run({"solve", problem, "-o", problem});
  CHECK(r.status == 2);
  CHECK(r.err == problem + ": refusing to write the output over the input file " + problem + "\n");
  CHECK(read(problem) == read(kRogers));
}

TEST_CASE("solve never overwrites an input by another path to it, nor in a batch", "[cli]") {
  TempDir dir;
  const std::string problem = dir.file("p.json"), linked = dir.file("linked.json");
  fs::copy_file(kRogers, problem);
  fs::create_hard_link(problem, linked);
  CliResult r = run({"solve", problem, "-o", linked});
  CHECK(r.status == 2);
  CHECK(r.err == linked + ": refusing to write the output over the input file " + problem + "\n");
  // --out-dir into the problems' own folder as JSON: p.json would go over itself; the
  // other problem's output is new, and written.
  const std::string other = dir.file("q.txt");
  fs::copy_file(kRogers, other);
  r = run({"solve", other, problem, "--out-dir", dir.path.string(), "--format", "json"});
  CHECK(r.status == 2);
  CHECK(r.err == problem + ": refusing to write the output over the input file " + problem + "\n");
  CHECK(read(problem) == read(kRogers));
  CHECK(fs::exists(dir.file("q.json")));
}

TEST_CASE("bad input leaves no output file behind, old or half-written", "[cli]") {
  TempDir dir;
  const std::string bad = dir.file("bad.json"), out = dir.file("out.md");
  write(bad, "{\"title\": 3}");
  write(out, "previous");
  const CliResult r = run({"solve", bad, "-o", out});
  CHECK(r.status == 2);
  CHECK(r.err == bad + ": /title: expected a string, got 3\n");
  CHECK(read(out) == "previous");
}

TEST_CASE("an output into a missing folder is a clear error", "[cli]") {
  const CliResult r = run({"solve", kRogers, "-o", "/nonexistent-folder/x.md"});
  CHECK(r.status == 2);
  CHECK(r.err == "/nonexistent-folder/x.md: cannot create the output: No such file or directory\n");
}

TEST_CASE("usage errors exit 2 with one line and a pointer to --help", "[cli]") {
  CHECK(run({}).status == 2);
  const CliResult typo = run({"sovle", kRogers});
  CHECK(typo.status == 2);
  CHECK(typo.err ==
        "shadestep: unknown command \"sovle\" (did you mean \"solve\"?)\nRun 'shadestep --help' for usage.\n");
  const CliResult escape = run({"\x1b[2Jsolve", kRogers});  // would clear the screen
  CHECK(escape.status == 2);
  CHECK(escape.err == "shadestep: unknown command \"\\x1B[2Jsolve\"\nRun 'shadestep --help' for usage.\n");
  const CliResult value = run({"solve", kRogers, "--decimals", "1\n2"});  // CLI11's own message, kept on one line
  CHECK(value.status == 2);
  CHECK(value.err.find('\n') == value.err.size() - std::string("Run 'shadestep --help' for usage.\n").size() - 1);
  CHECK(value.err.find("1\\n2") != std::string::npos);
  const CliResult decimals = run({"solve", kRogers, "--decimals", "11"});
  CHECK(decimals.status == 2);
  CHECK(decimals.err.rfind("shadestep: --decimals: ", 0) == 0);
  CHECK(run({"solve", kRogers, "--format", "docx"}).status == 2);
  CHECK(run({"solve"}).status == 2);
}

TEST_CASE("a mistyped option gets a did-you-mean, as a mistyped command does", "[cli]") {
  const std::string help = "\nRun 'shadestep --help' for usage.\n";
  const CliResult format = run({"solve", kRogers, "--fromat", "json"});
  CHECK(format.status == 2);
  CHECK(format.err == "shadestep: unknown option \"--fromat\" (did you mean \"--format\"?)" + help);
  CHECK(format.out.empty());
  CHECK(run({"solve", kRogers, "--decimal=3"}).err ==
        "shadestep: unknown option \"--decimal\" (did you mean \"--decimals\"?)" + help);
  CHECK(run({"check", kRogers, source_path("tests/answers/notes-rogers.json"), "--tolerence", "abs:0.1"}).err ==
        "shadestep: unknown option \"--tolerence\" (did you mean \"--tolerance\"?)" + help);
  CHECK(run({"vary", kRogers, "--out-dir", "/nonexistent/v", "--cuont", "3"}).err ==
        "shadestep: unknown option \"--cuont\" (did you mean \"--count\"?)" + help);
  CHECK(run({"solve", kRogers, "--zzzzzz"}).err == "shadestep: unknown option \"--zzzzzz\"" + help);
  CHECK(run({"solve", kRogers, "--\x1b[2J"}).err == "shadestep: unknown option \"--\\x1B[2J\"" + help);
}

TEST_CASE("check with the answers before the problem says so in one line", "[cli]") {
  const std::string answers = source_path("tests/answers/notes-rogers.json");
  const CliResult r = run({"check", answers, kRogers});
  CHECK(r.status == 2);
  CHECK(r.err == "shadestep: check takes PROBLEM then ANSWERS, and \"" + answers +
                     "\" is an answer file: give the problem first\n");
  CHECK(run({"check", kRogers, answers}).status != 2);  // the right order is marked
}

TEST_CASE("a missing problem file is named", "[cli]") {
  const CliResult r = run({"solve", "no-such-problem.json"});
  CHECK(r.status == 2);
  CHECK(r.err == "no-such-problem.json: cannot open the file\n");
}

TEST_CASE("the options --help and --version exit 0", "[cli]") {
  const CliResult help = run({"--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("solve") != std::string::npos);
  const CliResult solve_help = run({"solve", "--help"});
  CHECK(solve_help.status == 0);
  CHECK(solve_help.out.find("--weights") != std::string::npos);
  const CliResult version = run({"--version"});
  CHECK(version.status == 0);
  CHECK(version.out == std::string("shadestep ") + SHADESTEP_VERSION + "\n");
}

TEST_CASE("solve --template replaces the Markdown frame", "[cli]") {
  TempDir dir;
  const std::string tmpl = dir.file("frame.mustache");
  write(tmpl, "Course CG101: {{{title}}}\n{{#results}}{{{technique}}}={{{value}}};{{/results}}\n");
  const CliResult r = run({"solve", kRogers, "--template", tmpl});
  CHECK(r.status == 0);
  CHECK(r.out ==
        "Course CG101: Rogers' four-plane surface\nFlat shading=3.86;Gouraud shading=4.47;Phong shading=4.49;\n");
  write(tmpl, "{{#results}}unclosed");
  const CliResult bad = run({"solve", kRogers, "--template", tmpl});
  CHECK(bad.status == 2);
  CHECK(bad.err.rfind(tmpl + ": invalid template: ", 0) == 0);
}

TEST_CASE("a template's {{name}} inserts the value as it is, already escaped for its format", "[cli]") {
  TempDir dir;
  const std::string tmpl = dir.file("frame.mustache");
  write(tmpl, "{{title}}|<<title>>\n");  // no delimiter change: <<title>> is plain text
  const CliResult r = run({"solve", kRogers, "--template", tmpl});
  CHECK(r.status == 0);
  CHECK(r.out == "Rogers' four-plane surface|<<title>>\n");
}

TEST_CASE("a template with a partial is refused, whatever its delimiters", "[cli]") {
  TempDir dir;
  const std::string tmpl = dir.file("frame.mustache");
  write(tmpl, "{{title}}{{> header}}\n");
  const CliResult plain = run({"solve", kRogers, "--template", tmpl});
  CHECK(plain.status == 2);
  CHECK(plain.err == tmpl + ": invalid template: partials such as {{> header}} are not supported\n");
  write(tmpl, "{{=<< >>=}}<<title>><<>sections>>\n");
  const CliResult latex = run({"solve", kRogers, "--format", "tex", "--template", tmpl});
  CHECK(latex.status == 2);
  CHECK(latex.err == tmpl + ": invalid template: partials such as <<>sections>> are not supported\n");
}

TEST_CASE("solve --figures writes the figures only when the document is written", "[cli]") {
  TempDir dir;
  const std::string figures = dir.file("figs");
  const CliResult failed = run({"solve", kRogers, "--figures", figures, "-o", "/nonexistent-folder/x.md"});
  CHECK(failed.status == 2);
  CHECK_FALSE(fs::exists(figures));
  const CliResult ok = run({"solve", kRogers, "--figures", figures, "-o", dir.file("x.md")});
  CHECK(ok.status == 0);
  CHECK(fs::exists(figures + "/rogers-surface.svg"));
  CHECK(read(dir.file("x.md")).find("](figs/rogers-surface.svg)") != std::string::npos);
}

TEST_CASE("solve --figures with LaTeX writes each figure's SVG and draws it in TikZ", "[cli]") {
  TempDir dir;
  const std::string tex = dir.file("x.tex");
  const CliResult r = run({"solve", kRogers, "--figures", dir.file("figs"), "-o", tex});
  CHECK(r.status == 0);
  CHECK(r.err == "");
  // The SVG is the one Markdown links; the document is the one without --figures, its TikZ figure inside.
  CHECK(read(dir.file("figs/rogers-surface.svg")).find("<svg ") != std::string::npos);
  CHECK(read(dir.file("figs/rogers-surface.svg")) == [&] {
    run({"solve", kRogers, "--figures", dir.file("md-figs"), "-o", dir.file("x.md")});
    return read(dir.file("md-figs/rogers-surface.svg"));
  }());
  CHECK(read(tex) == run({"solve", kRogers, "--format", "tex"}).out);
  CHECK(read(tex).find("\\begin{tikzpicture}") != std::string::npos);
  // --out-dir likewise.
  CHECK(run({"solve", kRogers, "--format", "tex", "--figures", dir.file("f2"), "--out-dir", dir.file("keys")}).status ==
        0);
  CHECK(fs::exists(dir.file("f2/rogers-surface.svg")));
  CHECK(read(dir.file("keys/rogers-surface.tex")) == read(tex));
}

TEST_CASE("solve --figures of barycentric points: the triangle and G, no scan line in the figure or its words",
          "[cli]") {
  // G the centroid, then P = 0.2 A + 0.3 B + 0.5 C: each found in one step, with no Q, R or scan line.
  TempDir dir;
  const std::string problem = source_path("problems/rogers-centroid-and-a-point.json");
  REQUIRE(run({"solve", problem, "--figures", dir.file("figs"), "-o", dir.file("x.md")}).status == 0);
  const std::string md = read(dir.file("x.md"));
  CHECK(md.find("![Polygon 3 with its vertices and G marked](figs/rogers-centroid-and-a-point.svg)") !=
        std::string::npos);
  CHECK(md.find("The figure shows G, the first of the points; Given places the others.") != std::string::npos);
  const std::string svg = read(dir.file("figs/rogers-centroid-and-a-point.svg"));
  CHECK(svg.find("stroke-dasharray") == std::string::npos);
  for (const char* name : {">A</text>", ">B</text>", ">C</text>", ">G</text>"})
    CHECK(svg.find(name) != std::string::npos);
  CHECK(svg.find(">Q1</text>") == std::string::npos);
  // LaTeX draws the same in TikZ, and Moodle's figure says the same in its alternative text.
  const std::string tex = run({"solve", problem, "--format", "tex"}).out;
  CHECK(tex.find("\\begin{tikzpicture}") != std::string::npos);
  CHECK(tex.find("\\draw[dashed]") == std::string::npos);
  CHECK(run({"solve", problem, "--format", "moodle"}).out.find("alt=\"Polygon 3 with its vertices and G marked\"") !=
        std::string::npos);
  // A first point on its scan line is still said to be on it.
  CHECK(run({"solve", kRogers, "--format", "moodle"})
            .out.find("alt=\"Polygon 3 with the scan line through Q, P and R\"") != std::string::npos);
}

TEST_CASE("solve -o FILE.pdf --figures typesets the PDF and writes the SVG beside", "[cli][pdf]") {
  TempDir dir;
  const CliResult r = run({"solve", kRogers, "--figures", dir.file("figs"), "-o", dir.file("x.pdf")});
  CHECK(r.status == 0);
  CHECK(read(dir.file("x.pdf")).rfind("%PDF-", 0) == 0);
  CHECK(read(dir.file("figs/rogers-surface.svg")).find("<svg ") != std::string::npos);
}

TEST_CASE("a student's name or a stray id cannot break the lines of the Markdown report", "[cli][check]") {
  TempDir dir;
  const std::string answers = dir.file("a.json");
  write(answers, R"({"student": "s1\n# Heading | cell", "answers": {"flat": 3.86, "x\n| injected |": 1}})");
  const CliResult r = run({"check", kRogers, answers});
  CHECK(r.status == 1);  // gouraud and phong are missing
  CHECK(r.out.find("\n# Heading") == std::string::npos);
  CHECK(r.out.find("\n| injected") == std::string::npos);
  CHECK(r.out.find("**s1 \\# Heading \\| cell**") != std::string::npos);
}

TEST_CASE("pdflatex does not load packages from the folder shadestep is run in", "[cli][pdf]") {
  TempDir dir;
  write(dir.file("amsmath.sty"), "\\errmessage{a stray amsmath.sty was loaded}\n");
  const fs::path before = fs::current_path();
  fs::current_path(dir.path);
  const CliResult r = run({"solve", kRogers, "-o", "rogers.pdf"});
  fs::current_path(before);
  CHECK(r.err == "");
  CHECK(r.status == 0);
  CHECK(fs::file_size(dir.file("rogers.pdf")) > 1000);
}

TEST_CASE("A negative zero is written 0 in the JSON, Markdown and LaTeX", "[cli]") {
  // The face normal and the viewer (-0.0, 0, 1): V̂ and the normals hold −0, which JSON wrote -0.0.
  nlohmann::json j = simple_problem();
  j["faces"][0]["normal"] = {-0.0, 0, 1};
  j["viewer"] = {-0.0, 0, 1};
  const Derivation d = solve(parse(j));
  // The data hold −0 as given; the key's vectors write a component that is 0 as 0 (#18: no noise).
  const auto q = d.find("given.Vhat");
  REQUIRE(q);
  CHECK(d.quantity(*q).value[0] == 0);
  TempDir dir;
  const std::string file = dir.write("zero.json", j.dump());
  REQUIRE(j.dump().find("-0.0") != std::string::npos);
  for (const char* format : {"json", "md", "tex"}) {
    INFO(format);
    const auto r = run({"solve", file, "--format", format});
    REQUIRE(r.status == 0);
    std::string text = r.out;  // the figure's coordinates aside (the labels sit below the x axis)
    const size_t figure = text.find("\\begin{tikzpicture}");
    if (figure != std::string::npos) text.erase(figure, text.find("\\end{tikzpicture}") - figure);
    CHECK(text.find("-0") == std::string::npos);
    CHECK(text.find("\u22120") == std::string::npos);  // −0
    CHECK(text.find("textminus{}0") == std::string::npos);
  }
  const auto json = nlohmann::json::parse(run({"solve", file, "--format", "json"}).out);
  for (const auto& s : json["steps"]) {
    if (s["id"] == "given.Vhat" || s["id"] == "flat.N_P") CHECK(s["value"] == nlohmann::json::array({0, 0, 1}));
  }
}

TEST_CASE("solve -o FILE picks the format from its extension when --format is not given", "[cli]") {
  TempDir dir;
  struct Case {
    const char* name;
    const char* begins;  // what the file begins with
  };
  for (const Case c : {Case{"key.md", "# "}, Case{"key.json", "{\n  \"carry\": "},
                       Case{"key.tex", "% Written by shadestep.\n\\documentclass"}, Case{"bank.xml", "<?xml"},
                       Case{"notes.txt", "# "}}) {
    INFO(c.name);
    const std::string out = dir.file(c.name);
    const CliResult r = run({"solve", kRogers, "-o", out});
    CHECK(r.status == 0);
    CHECK(read(out).rfind(c.begins, 0) == 0);
  }
  // Given the format of the extension, the same bytes.
  CHECK(run({"solve", kRogers, "--format", "json", "-o", dir.file("same.json")}).status == 0);
  CHECK(read(dir.file("same.json")) == read(dir.file("key.json")));
  // A PDF is typeset from --format tex, so the two agree.
  CHECK(run({"solve", kRogers, "--format", "tex", "-o", dir.file("x.pdf"), "--fragment"}).err ==
        "shadestep: a fragment is not a whole document and cannot be typeset alone\n");
}

TEST_CASE("solve --format and an -o of another format's extension are a usage error, and nothing is written", "[cli]") {
  TempDir dir;
  const std::string md = dir.file("x.md");
  CliResult r = run({"solve", kRogers, "--format", "json", "-o", md});
  CHECK(r.status == 2);
  CHECK(r.err ==
        "shadestep: --format json and -o \"" + md + "\" disagree: a .md file is --format md; give one of them\n");
  CHECK_FALSE(fs::exists(md));
  CHECK(run({"solve", kRogers, "--format", "tex", "-o", dir.file("x.xml")}).err ==
        "shadestep: --format tex and -o \"" + dir.file("x.xml") +
            "\" disagree: a .xml file is --format moodle; give one of them\n");
  CHECK(run({"solve", kRogers, "--format", "pdf", "-o", dir.file("x.tex")}).err ==
        "shadestep: --format pdf and -o \"" + dir.file("x.tex") +
            "\" disagree: a .tex file is --format tex; give one of them\n");
  CHECK(run({"solve", kRogers, "--format", "md", "-o", dir.file("x.html")}).status == 2);
  CHECK_FALSE(fs::exists(dir.file("x.html")));
}

TEST_CASE("check and blank take their format from -o FILE's extension too", "[cli]") {
  TempDir dir;
  const std::string answers = source_path("tests/answers/notes-rogers.json");
  const std::string report = dir.file("report.json");
  const CliResult r = run({"check", kRogers, answers, "-o", report});
  CHECK(r.status != 2);
  CHECK(nlohmann::json::parse(read(report)).is_object());
  CHECK(run({"check", kRogers, answers, "--format", "json", "-o", dir.file("r.md")}).err ==
        "shadestep: --format json and -o \"" + dir.file("r.md") +
            "\" disagree: a .md file is --format md; give one of "
            "them\n");
  CHECK_FALSE(fs::exists(dir.file("r.md")));

  // Two problems make one spreadsheet when -o names a .csv, without --format csv.
  const std::string sheet = dir.file("blanks.csv");
  CHECK(run({"blank", kRogers, kRogers, "-o", sheet}).status == 0);
  CHECK(read(sheet).rfind("student,", 0) == 0);
  CHECK(run({"blank", kRogers, "--format", "csv", "-o", dir.file("b.json")}).err ==
        "shadestep: --format csv and -o \"" + dir.file("b.json") +
            "\" disagree: a .json file is --format json; give one "
            "of them\n");
  CHECK_FALSE(fs::exists(dir.file("b.json")));
}
