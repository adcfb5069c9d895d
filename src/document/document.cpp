#include "document/document.h"

#include <map>

#include "derive/scanlines.h"
#include "derive/solver.h"
#include "derive/vertex_normals.h"
#include "document/commentary.h"
#include "document/given.h"
#include "problem/technique_info.h"
#include "text/latex.h"
#include "text/numbers.h"
#include "text/rich_text.h"

namespace shadestep {

namespace {

TemplateData text(std::string s) { return TemplateData{std::move(s)}; }

TemplateData step_data(const Derivation& d, const Step& s, int number, const TextFormat& f) {
  auto rich = [&](const std::string& r) { return f.rich(r); };
  TemplateData step = TemplateData::object();
  TemplateData& remarks = put(step, "remarks", TemplateData::list());
  for (const auto& r : s.remarks) append(remarks, text(rich(r)));
  // The incremental table goes after the last of its first steps, an element of the document
  // that each renderer writes (render/scan_table.h).
  if (const ScanPlan* plan = d.scan_plan(); plan && f.scan_tables) {
    for (Technique t : {Technique::Gouraud, Technique::Phong}) {
      if (d.name(s) == (t == Technique::Gouraud ? plan->gouraud_after : plan->phong_after)) {
        append(remarks, TemplateData::element({&d, t}));
      }
    }
  }
  put(step, "id", text(d.name(s)));
  put(step, "number", text(std::to_string(number)));
  put(step, "title", text(rich(s.title)));
  put(step, "equation", text(f.equation(d, s)));
  return step;
}

// With several points: "By Gouraud shading, I_G = 4.41 and I_P = 4.44.", and the table of
// results with a row per point and a column per technique:
//   point_results{techniques[], rows[]{point, values[]}}.
std::string several_points_result(const Derivation& d, Technique t) {
  std::vector<std::string> values;
  for (const auto& [technique, q] : d.results()) {
    if (technique == t) values.push_back(math(d.quantity(q).symbol + " = " + d.display(d.quantity(q).value)));
  }
  return std::string("By ") + technique_info(t).phrase + ", " + and_list(values) + ".";
}

TemplateData point_results(const Problem& p, const Derivation& d, const TextFormat& f) {
  TemplateData table = TemplateData::object();
  TemplateData& techniques = put(table, "techniques", TemplateData::list());
  for (Technique t : p.techniques) append(techniques, text(f.text(technique_info(t).heading)));
  std::map<std::string, std::vector<std::string>> values;  // by point
  for (const auto& [t, q] : d.results()) values[d.quantity(q).id.at].push_back(d.display(d.quantity(q).value));
  TemplateData& rows = put(table, "rows", TemplateData::list());
  for (const auto& s : p.points) {
    TemplateData& row = append(rows, TemplateData::object());
    put(row, "point", text(f.text(s.name)));
    TemplateData& shown = put(row, "values", TemplateData::list());
    for (const auto& v : values[s.name]) append(shown, text(v));
  }
  return table;
}

// The figure draws one point: with several, the first (on its scan line, unless barycentric
// weights place it, which need none), and it says so.
std::string figure_note(const Problem& p) {
  if (p.points.size() < 2) return "";
  const char* where = p.point.placement == Placement::Barycentric ? "" : ", on its scan line";
  return "The figure shows " + p.point.name + ", the first of the points" + where + "; Given places the others.";
}

}  // namespace

TemplateData document_data(const Problem& p, const Derivation& d, const TextFormat& f) {
  auto rich = [&](const std::string& r) { return f.rich(r); };
  TemplateData doc = TemplateData::object();
  put(doc, "title", text(f.text(p.title)));
  // The Given sentences, made once: a composed statement begins with them too.
  const std::vector<std::string> sentences = describe_given(p);
  put(doc, "statement", text(p.statement ? f.statement(*p.statement) : rich(compose_statement(p, sentences))));
  put(doc, "statement_composed", TemplateData{!p.statement.has_value()});
  TemplateData& given = put(doc, "given", TemplateData::list());
  for (const auto& item : sentences) append(given, text(rich(item)));
  put(doc, "precision", text(f.text(describe_precision(p))));

  TemplateData& given_steps = put(doc, "given_steps", TemplateData::list());
  int number = 0;
  for (const auto& s : d.steps()) {
    if (before_techniques(d.quantity(s).id.technique)) append(given_steps, step_data(d, s, ++number, f));
  }

  const std::string I_P = named_symbol("I", p.point.name);
  // Both lists are filled together, then stored (a put into doc may move what it holds).
  TemplateData sections = TemplateData::list(), results = TemplateData::list();
  sections.list_value().reserve(p.techniques.size());
  results.list_value().reserve(p.techniques.size());
  for (Technique t : p.techniques) {
    const std::string name = technique_name(t);
    const bool point = t == Technique::Lighting;  // a single point: no technique of shading
    const TechniqueInfo& info = technique_info(t);
    const std::string heading = point ? lighting_heading(p) : info.heading;
    TemplateData& section = append(sections, TemplateData::object());
    put(section, "technique", text(name));
    put(section, "heading", text(f.text(heading)));
    put(section, "intro", text(f.text(point ? lighting_intro(p) : shading_intro(p, t))));
    if (!point) put(section, "drawback", text(f.text(shading_drawback(p, t))));  // a template skips it when absent
    TemplateData& steps = put(section, "steps", TemplateData::list());
    number = 0;
    for (const auto& s : d.steps()) {
      if (d.quantity(s).id.technique == t) append(steps, step_data(d, s, ++number, f));
    }
    // The result is the value of the technique's last step, printed as that step prints it.
    const std::string value = d.display(d.quantity(*d.result(t)).value);
    put(section, "result",
        text(rich(d.several_points() ? several_points_result(d, t)
                                     : "By " + std::string(info.phrase) + ", " + math(I_P + " = " + value) + ".")));
    TemplateData& result = append(results, TemplateData::object());
    put(result, "technique", text(f.text(heading)));
    put(result, "value", text(value));
  }
  put(doc, "sections", std::move(sections));
  put(doc, "results", std::move(results));
  put(doc, "result_symbol", text(f.inline_math(I_P)));
  if (d.several_points()) put(doc, "point_results", point_results(p, d, f));
  return doc;
}

TemplateData document_frame_data(const DocumentOptions& o, size_t count, const std::string& first_title,
                                 const TextFormat& f) {
  const bool set = count > 1;
  std::string title;
  if (o.title)
    title = *o.title;
  else if (!set && count == 1)
    title = first_title;
  else
    title = o.part == Part::Statement  ? "Problems"
            : o.part == Part::Solution ? "Solutions"
            : o.part == Part::Results  ? "Results"
                                       : "Problems and solutions";
  TemplateData doc = TemplateData::object();
  put(doc, "title", text(f.text(title)));
  put(doc, "set", TemplateData{set});
  put(doc, "statement_part", TemplateData{o.part == Part::Statement || o.part == Part::Both});
  put(doc, "solution_part", TemplateData{o.part == Part::Solution || o.part == Part::Both});
  put(doc, "results_part", TemplateData{o.part != Part::Statement});
  if (o.course) put(doc, "course", text(f.text(*o.course)));
  if (o.date) put(doc, "date", text(f.text(*o.date)));
  return doc;
}

TemplateData document_problem_data(const DocumentProblem& p, size_t index, bool set, const TextFormat& f) {
  TemplateData data = document_data(*p.problem, *p.derivation, f);
  put(data, "number", text(std::to_string(index + 1)));
  if (set)
    put(data, "heading", text("Problem " + std::to_string(index + 1) + ": " + data.get("title")->string_value()));
  if (!p.figure.empty()) {
    const std::string note = figure_note(*p.problem);
    put(data, "figure", text(p.figure + (note.empty() ? "" : "\n\n" + f.text(note))));
  }
  if (!p.pictures.empty()) put(data, "pictures", text(p.pictures));
  if (const auto& v = p.problem->variant) {
    put(data, "student", text(f.text(v->name.empty() ? v->student : v->name + " (" + v->student + ")")));
  }
  return data;
}

TemplateData hand_in_data(const Problem& p, const Derivation& d, const TextFormat& f) {
  TemplateData hand_in = TemplateData::object();
  TemplateData& items = put(hand_in, "items", TemplateData::list());
  for (const auto& id : validate_checking(p, d)) {
    const Quantity& q = d.quantity(*d.find_step(id));
    append(items, text(f.rich(step_words(q.id) + ", " + math(q.symbol) + " (" + id + ")")));
  }
  const int places = d.decimals();
  put(hand_in, "places",
      text(f.text(places == 0 ? std::string("Give each number as a whole number.")
                              : "Give each number to " + std::to_string(places) +
                                    (places == 1 ? " decimal place." : " decimal places."))));
  return hand_in;
}

}  // namespace shadestep
