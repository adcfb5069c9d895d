// Every named mistake, on every problem in problems/: the solver's mistaken derivation is
// compared step by step with the independent Python reference made to make the same
// mistake (tests/reference/shading_reference.py --mistake), and a student whose final
// intensities are the reference's mistaken ones is told that mistake by name.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "check/answers.h"
#include "check/checker.h"
#include "derive/solver.h"
#include "test_support.h"
#include "text/rich_text.h"

using namespace shadestep;
using shadestep::testing::parse;

namespace {

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  return out;
}

// The reference's derivation of every problem under every mistake, from one Python process
// (tests/reference/mistakes_batch.py): {file: {mistake code: {"steps", "results"}}}.
// Starting an interpreter for each problem and mistake took most of the suite's time.
nlohmann::json references(const std::vector<std::string>& files) {
  std::string codes;
  for (Mistake m : all_mistakes()) codes += (codes.empty() ? "" : ",") + mistake_code(m);
  std::string command = "python3 " SHADESTEP_SOURCE_DIR "/tests/reference/mistakes_batch.py " + codes;
  for (const auto& file : files) command += " '" + file + "'";
  return nlohmann::json::parse(run(command));
}

std::vector<std::string> problems() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(SHADESTEP_SOURCE_DIR "/problems")) {
    if (e.path().extension() == ".json") out.push_back(e.path());  // not problems/drafts/
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("Every mistake changes a final intensity on at least two problems, and the checker names it", "[mistakes]") {
  std::map<Mistake, int> named_on;
  const nlohmann::json refs = references(problems());
  for (const auto& file : problems()) {
    const Problem problem = load_problem(file);
    const Marker marker(problem);  // the problem's own tolerance, rounding:K
    const Ranges& key_ranges = marker.key_ranges();
    for (Mistake m : all_mistakes()) {
      INFO(file << " with " << mistake_code(m));
      const nlohmann::json& ref = refs.at(file).at(mistake_code(m));
      SolveOptions options;
      options.mistake = m;
      const Derivation wrong = solve(problem, options);
      // The mistaken derivation agrees with the reference at every step the reference has.
      for (const auto& [id, value] : ref["steps"].items()) {
        INFO(id);
        // The incremental scan-line steps (gouraud.dI_BA, gouraud.I[9,14], scan.x_BA[7]): a mistake reaches them
        // through the vertex values only (README), where the reference also swaps its weights.
        const bool scan = id.find('[') != std::string::npos || id.rfind("scan.", 0) == 0 ||
                          id.find(".dI_") != std::string::npos || id.find(".dN_") != std::string::npos ||
                          id.find(".dpos_") != std::string::npos;
        if (scan) continue;
        const Step* s = wrong.find_step(id);
        REQUIRE(s);  // values compared as carried, rounded under carry: displayed as the reference does
        const Value& carried = wrong.carried(s->quantity);
        if (value.is_array()) {
          for (int i = 0; i < 3; ++i) CHECK(carried[i] == Approx(value[i].get<double>()).margin(1e-9));
        } else {
          CHECK(carried.num() == Approx(value.get<double>()).margin(1e-9));
        }
      }
      // A student who hands in the mistaken final intensities is told the mistake.
      Submission sub;
      std::vector<std::pair<std::string, nlohmann::json>> finals;  // id, mistaken intensity
      for (const auto& [technique, I] : ref["results"].items()) {
        if (!I.is_object())
          finals.emplace_back(technique + ".I_" + problem.point.name, I);
        else
          for (const auto& [point, at] : I.items())
            finals.emplace_back(technique + ".I_" + point, at);  // several points
      }
      for (const auto& [id, I] : finals) {
        const Value given = I.is_array() ? Value::colour({I[0].get<double>(), I[1].get<double>(), I[2].get<double>()})
                                         : Value::number(I.get<double>());
        // A difference rounding cannot explain, and a mistake that can be told from the key (its
        // range does not hold the key's value): else it is never named (issue 28).
        const auto listed = marker.mistaken_values(id);
        const bool told = std::any_of(listed.begin(), listed.end(), [&](const auto& mv) { return mv.mistake == m; });
        if (!within(given, key_ranges[*marker.key().find(id)]) && told) sub.answers.emplace_back(id, given);
      }
      if (sub.answers.empty()) continue;  // this mistake makes no difference here
      ++named_on[m];
      for (const auto& v : marker.mark(sub).verdicts) {
        if (v.status == Status::Missing) continue;
        INFO(v.id << ": " << v.message);
        // Several points: flat.I_P is flat.I_G of a point in the same polygon, so the student's
        // mistaken I_P follows from their own mistaken I_G, and the mistake is named there.
        if (v.status == Status::FollowThrough && v.id.rfind("flat.", 0) == 0) continue;
        // Under repeated_mistake "once", the same mistake at a later technique's I_P costs
        // nothing more: follow-through, with the mistake still named.
        CHECK((v.status == Status::Incorrect || (v.status == Status::FollowThrough && !v.repeats.empty())));
        REQUIRE(v.mistake);
        if (*v.mistake != m) {
          // Two mistakes can give the same number (on cube-corner, R·V = 1/9 with |V| = 3
          // makes (3 R·V)² equal R·V); then the other one must give it too.
          SolveOptions other;
          other.mistake = *v.mistake;
          const Derivation d = solve(problem, other);
          const Value& theirs = d.value(*d.find_step(v.id));
          for (int i = 0; i < theirs.size(); ++i) CHECK(theirs[i] == Approx((*v.given)[i]).margin(1e-4));
        }
      }
    }
  }
  for (Mistake m : all_mistakes()) {
    INFO(mistake_code(m));
    // phong-for-blinn acts only where Blinn's model is asked for: of the three such problems,
    // sphere-probe-blinn-falloff has L̂, V̂, N̂, Ĥ and R̂ all along k̂ (N̂·Ĥ = R̂·V̂ = 1), and on
    // transy-positional-light the two cosines, raised to n = 57, move I by 2e-4, which rounds
    // away at its 3 places. So one problem here (rogers-blinn); the single point of the
    // phong-for-blinn test below is another, worked by hand.
    CHECK(named_on[m] >= (m == Mistake::PhongForBlinn ? 1 : 2));
  }
}

namespace {

// An answer file's verdicts, and one of them by id (names of their own: the unity build
// compiles this file with others that have a mark() and a verdict()).
Report mark_answers_of(const Marker& m, const nlohmann::json& answers) {
  return m.mark(parse_submission(answers, "answers.json", m.key(), "P"));
}

const Verdict& verdict_at(const Report& r, const std::string& id) {
  for (const auto& v : r.verdicts) {
    if (v.id == id) return v;
  }
  FAIL("no verdict for " << id);
  throw std::logic_error("unreachable");
}

// The verdict of the one answer handed in, which must be incorrect and name mistake m.
Verdict named(const Report& r, const std::string& id, Mistake m) {
  const Verdict v = verdict_at(r, id);
  INFO(v.id << ": " << rich_to_plain(v.message));
  CHECK(v.status == Status::Incorrect);
  REQUIRE(v.mistake);
  CHECK(mistake_code(*v.mistake) == mistake_code(m));
  return v;
}

// One point under one light at infinity: N = k̂, L = (0, 3, 4) (|L| = 5), I_l = 10, I_a = 1,
// k_a = 0.2, k_d = 0.5, k_s = 0.4, n = 2; the viewer as given.
nlohmann::json lit_point(const nlohmann::json& viewer, const char* specular) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "title": "One point",
    "point": {"name": "P", "normal": [0, 0, 1]},
    "lights": [{"direction": [0, 3, 4], "intensity": 10}],
    "ambient": 1,
    "material": {"ka": 0.2, "kd": 0.5, "ks": 0.4, "n": 2}
  })");
  j["viewer"] = viewer;
  j["conventions"] = {{"specular", specular}};
  return j;
}

double final_of(const Derivation& d) { return d.carried(d.results().at(0).second).num(); }

}  // namespace

TEST_CASE("phong-for-blinn: R·V where the problem asks for Blinn's N·H", "[mistakes]") {
  // By hand: L̂ = (0, 0.6, 0.8), V̂ = k̂, N̂·L̂ = 0.8.
  // Blinn (the key): L̂ + V̂ = (0, 0.6, 1.8), |L̂ + V̂| = √3.6, N̂·Ĥ = 1.8/√3.6 = 3/√10, (N̂·Ĥ)² = 0.9,
  //   I = 0.2 + 10 (0.5 × 0.8 + 0.4 × 0.9) = 0.2 + 10 × 0.76 = 7.8.
  // Phong's instead: R̂ = 2 (0.8) k̂ − L̂ = (0, −0.6, 0.8), R̂·V̂ = 0.8, 0.8² = 0.64,
  //   I = 0.2 + 10 (0.4 + 0.4 × 0.64) = 0.2 + 10 × 0.656 = 6.76.
  const Problem p = parse(lit_point({0, 0, 1}, "blinn"));
  CHECK(final_of(solve(p)) == Approx(7.8));
  SolveOptions o;
  o.mistake = Mistake::PhongForBlinn;
  const Derivation wrong = solve(p, o);
  CHECK(final_of(wrong) == Approx(6.76));
  CHECK(wrong.carried(*wrong.find("lighting.NdotH_P")).num() == Approx(0.8));
  CHECK(wrong.carried(*wrong.find("lighting.R_P")).vec().y == Approx(-0.6));
  const Marker m(p);
  const Verdict v = named(mark_answers_of(m, {{"answers", {{"lighting", 6.76}}}}), "lighting.I_P", o.mistake);
  CHECK(rich_to_plain(v.message).rfind("You used Phong's $\\hat{R} \\cdot \\hat{V}$ with", 0) == 0);
  // The cosine itself: 0.80 for N̂·Ĥ, whose key is 0.95.
  named(mark_answers_of(m, {{"answers", {{"lighting.NdotH_P", 0.8}}}}), "lighting.NdotH_P", o.mistake);
  // Under Phong's own model nothing changes: there is no N·H to answer with R·V.
  const Problem phong = parse(lit_point({0, 0, 1}, "phong"));
  CHECK(final_of(solve(phong, o)) == Approx(6.76));
}

TEST_CASE("wrong-length: V divided by |L|", "[mistakes]") {
  // By hand, with V = (0, 0, 2) (|V| = 2) and L = (0, 3, 4) (|L| = 5):
  // the key: V̂ = k̂, R̂ = (0, −0.6, 0.8), R̂·V̂ = 0.8, I = 0.2 + 10 (0.4 + 0.4 × 0.64) = 6.76.
  // V/|L| = (0, 0, 0.4): R̂·V = 0.32, 0.32² = 0.1024, I = 0.2 + 10 (0.4 + 0.04096) = 4.6096 → 4.61.
  const Problem p = parse(lit_point({0, 0, 2}, "phong"));
  CHECK(final_of(solve(p)) == Approx(6.76));
  SolveOptions o;
  o.mistake = Mistake::WrongLength;
  const Derivation wrong = solve(p, o);
  CHECK(final_of(wrong) == Approx(4.6096));
  CHECK(wrong.carried(*wrong.find("given.Vhat")).vec().z == Approx(0.4));
  const Verdict v = named(mark_answers_of(Marker(p), {{"answers", {{"lighting", 4.61}}}}), "lighting.I_P", o.mistake);
  CHECK(rich_to_plain(v.message) ==
        "You divided $V$ by $\\left|L\\right| = 5.00$ in place of $\\left|V\\right| = 2.00$: a unit vector is a "
        "vector divided by its own length, never by another vector's. Worked that way, $I_{P} = 4.61$; the right "
        "value is 6.76.");
}

TEST_CASE("wrong-length: the distance to a point light from the first vertex used at the others", "[mistakes]") {
  // A triangle A = (0, 0, 0), B = (3, 0, 0), C = (0, 3, 0), every normal k̂, a light of 10 at
  // (0, 0, 4), I_a = 1, k_a = 0.1, k_d = 0.5, no specular term. By hand:
  //   A: L_A = (0, 0, 4), d_A = 4, N̂·L̂ = 1, I_A = 0.1 + 10 × 0.5 = 5.1;
  //   B: L_B = (−3, 0, 4), d_B = 5, L̂_B = (−0.6, 0, 0.8), I_B = 0.1 + 10 × 0.5 × 0.8 = 4.1.
  //   With d_A for B: L_B/4 = (−0.75, 0, 1), N̂·L = 1, I_B = 5.1.
  const Problem p = parse(nlohmann::json::parse(R"({
    "title": "Triangle under a lamp",
    "faces": [{"name": "T", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "normal": [0, 0, 1], "position": [0, 0, 0]},
                 {"name": "B", "normal": [0, 0, 1], "position": [3, 0, 0]},
                 {"name": "C", "normal": [0, 0, 1], "position": [0, 3, 0]}],
    "lights": [{"position": [0, 0, 4], "intensity": 10}],
    "ambient": 1,
    "material": {"ka": 0.1, "kd": 0.5},
    "conventions": {"specular": "none"},
    "techniques": ["gouraud"],
    "point": {"name": "P", "face": "T",
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
              "span_ratio": 0.5}
  })"));
  const Derivation key = solve(p);
  CHECK(key.carried(*key.find("gouraud.I_B")).num() == Approx(4.1));
  SolveOptions o;
  o.mistake = Mistake::WrongLength;
  const Derivation wrong = solve(p, o);
  CHECK(wrong.carried(*wrong.find("gouraud.I_A")).num() == Approx(5.1));  // the first vertex: its own distance
  CHECK(wrong.carried(*wrong.find("gouraud.I_B")).num() == Approx(5.1));
  CHECK(wrong.carried(*wrong.find("gouraud.Lhat_B")).vec().x == Approx(-0.75));
  const Verdict v = named(mark_answers_of(Marker(p), {{"answers", {{"gouraud.I_B", 5.1}}}}), "gouraud.I_B", o.mistake);
  CHECK(rich_to_plain(v.message).rfind("You divided $L_{B}$ by $d_{A} = 4.00$ in place of $d_{B} = 5.00$", 0) == 0);
}

TEST_CASE("face-normal-at-vertices: the polygon's own normal at a vertex two polygons share", "[mistakes]") {
  // Polygon 1 has the normal (0, 0, 2), polygon 2 (1, 0, 0); A is on both, B and C on 1 alone.
  // Light and eye along k̂, I_l = 10, I_a = 1, k_a = 0.1, k_d = 0.5, no specular term; P, in
  // polygon 1, halfway along AB, AC and QR. By hand:
  //   the key: N_A = (1, 0, 2), N̂_A = (1, 0, 2)/√5, N̂·L̂ = 2/√5 = 0.894427, I_A = 0.1 + 5 × 0.894427
  //     = 4.572136; I_B = I_C = 0.1 + 5 = 5.1; I_Q = I_R = (4.572136 + 5.1)/2 = 4.836068 = I_P → 4.84;
  //   polygon 1's normal at A: N̂_A = k̂, I_A = 5.1, and so I_Q = I_R = I_P = 5.10.
  //   (unnormalized-normal gives N_A·L̂ = 2, I_A = 10.1, and 10.1 at B and C: another number.)
  const Problem p = parse(nlohmann::json::parse(R"({
    "title": "Two polygons",
    "faces": [{"name": "1", "normal": [0, 0, 2]}, {"name": "2", "normal": [1, 0, 0]}],
    "vertices": [{"name": "A", "faces": ["1", "2"]}, {"name": "B", "faces": ["1"]}, {"name": "C", "faces": ["1"]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 10}],
    "ambient": 1,
    "material": {"ka": 0.1, "kd": 0.5},
    "conventions": {"specular": "none"},
    "techniques": ["gouraud"],
    "point": {"name": "P", "face": "1",
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
              "span_ratio": 0.5}
  })"));
  CHECK(final_of(solve(p)) == Approx(4.836068));
  SolveOptions o;
  o.mistake = Mistake::FaceNormalAtVertices;
  const Derivation wrong = solve(p, o);
  CHECK(wrong.carried(*wrong.find("gouraud.I_A")).num() == Approx(5.1));
  CHECK(final_of(wrong) == Approx(5.1));
  const Marker m(p);
  const Verdict v = named(mark_answers_of(m, {{"answers", {{"gouraud", 5.1}}}}), "gouraud.I_P", o.mistake);
  CHECK(rich_to_plain(v.message) ==
        "You used the normal of polygon 1 itself at vertex A in place of the vertex normal: the normal at a vertex "
        "adds the normals of every polygon that meets there (at A, polygons 1 and 2), so that the shading is smooth "
        "across the edges. Worked that way, $I_{P} = 5.10$; the right value is 4.84.");
  named(mark_answers_of(m, {{"answers", {{"gouraud.I_A", 5.1}}}}), "gouraud.I_A", o.mistake);
}

TEST_CASE("An unnormalised reflected ray in the right direction is explained as such", "[mistakes]") {
  // L = (0, 3, 4) used as it is (|L| = 5): N̂·L = 4 and R = 2 × 4 k̂ − L = (0, −3, 4) = 5 R̂, R̂ being
  // the key's (0, −0.6, 0.8): the right direction, five times too long.
  const Marker m(parse(lit_point({0, 0, 1}, "phong")));
  const Verdict v = named(mark_answers_of(m, {{"answers", {{"lighting.R_P", {0, -3, 4}}}}}), "lighting.R_P",
                          Mistake::UnnormalizedLight);
  const std::string message = rich_to_plain(v.message);
  INFO(message);
  CHECK(message.rfind("You used $L$ without dividing it by its length, $\\left|L\\right| = 5.00$. So your "
                      "$\\hat{R}_{P}$ points the right way but is not a unit vector, $\\left|\\hat{R}_{P}\\right| = "
                      "5.00$: the reflected ray must be worked from unit vectors. Worked that way, ",
                      0) == 0);
  // The right value is a vector, and so is math: no LaTeX outside the dollars.
  CHECK(message.find("the right value is $") != std::string::npos);
}

TEST_CASE("No mistake's message has LaTeX outside math", "[mistakes]") {
  // Every step of every mistaken derivation handed in, alone, on problems with vectors: a
  // backslash outside a math span would be raw LaTeX in Markdown, PDF, Moodle and the page.
  for (const char* file :
       {"problems/rogers-surface.json", "problems/cube-corner.json", "problems/diamond-lamp-and-eye.json",
        "problems/rogers-blinn.json", "problems/cyan-lacquer-colour.json"}) {
    const Problem problem = load_problem(shadestep::testing::source_path(file));
    const Marker marker(problem);
    for (Mistake mistake : all_mistakes()) {
      SolveOptions o;
      o.mistake = mistake;
      const Derivation wrong = solve(problem, o);
      for (const Step& s : wrong.steps()) {
        const auto at = marker.key().find(wrong.name(s));
        if (!at) continue;
        const Value &theirs = wrong.value(s), &right = marker.key().quantity(*at).value;
        bool differs = theirs.kind != right.kind;
        for (int i = 0; !differs && i < theirs.size(); ++i) differs = std::fabs(theirs[i] - right[i]) > 1e-6;
        if (!differs) continue;  // the mistake does not reach this step
        Submission sub;
        sub.answers.emplace_back(wrong.name(s), wrong.value(s));
        for (const auto& v : marker.mark(sub).verdicts) {
          INFO(file << " with " << mistake_code(mistake) << " at " << v.id << ": " << rich_to_plain(v.message));
          bool in_math = false;
          for (char c : v.message) {
            if (c == '\x01' || c == '\x02') in_math = c == '\x01';
            CHECK_FALSE((!in_math && c == '\\'));
          }
        }
      }
    }
  }
}
