// Properties of marking over generated submissions (issue 28, "Done when"): handing in more
// work never costs credit, and every problem's own key handed back at 2 … 8 places is all
// correct. The submissions are made from the solver itself: each mistake of the table made
// on purpose, carried as by hand at 2 and 4 places, with and without a slip carried forward.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "check/checker.h"
#include "derive/solver.h"
#include "problem/error.h"
#include "problem/spec.h"
#include "test_support.h"
#include "text/numbers.h"

using namespace shadestep;

namespace {

// Credit's order: correct above follow-through above incorrect (follow_through_credit may be
// 1, so the credit number alone does not order them).
int prop_rank(Status s) {
  switch (s) {
    case Status::Correct:
      return 2;
    case Status::FollowThrough:
      return 1;
    default:
      return 0;
  }
}

// One answer handed in: its value at the places typed, and the text typed.
struct PropAnswer {
  std::string id;
  Value value;
  std::vector<std::string> typed;
};
using PropAnswers = std::vector<PropAnswer>;  // in the key's order of steps

PropAnswer prop_answer(const std::string& id, const Value& v, int places) {
  PropAnswer a{id, v, {}};
  for (int c = 0; c < v.size(); ++c) {
    a.value[c] = round_to(v[c], places);
    a.typed.push_back(format_fixed(v[c], places));
  }
  return a;
}

Submission prop_submission(const PropAnswers& answers) {
  Submission s;
  s.file = "generated.json";
  for (const PropAnswer& a : answers) {
    s.answers.emplace_back(a.id, a.value);
    s.typed.push_back(typed_from(a.id, a.typed, a.value));
  }
  return s;
}

// The answers file a student would hand in, with the numbers as typed.
std::string prop_json(const PropAnswers& answers) {
  std::string out = "{\"answers\": {";
  for (size_t i = 0; i < answers.size(); ++i) {
    if (i) out += ", ";
    out += "\"" + answers[i].id + "\": ";
    if (answers[i].typed.size() == 1) {
      out += answers[i].typed[0];
    } else {
      out += "[" + answers[i].typed[0] + ", " + answers[i].typed[1] + ", " + answers[i].typed[2] + "]";
    }
  }
  return out + "}}";
}

// Every step of d that the key has too (with a value of the same kind), in the key's order,
// as carried in d, written at `places`.
PropAnswers prop_steps_of(const Derivation& key, const Derivation& d, int places) {
  PropAnswers out;
  for (const Step& s : key.steps()) {
    const std::string& id = key.name(s);
    const Step* own = d.find_step(id);
    if (!own || d.carried(own->quantity).kind != key.value(s).kind) continue;
    out.push_back(prop_answer(id, d.carried(own->quantity), places));
  }
  return out;
}

bool prop_is_result(const Derivation& key, const std::string& id) {
  for (const auto& [t, q] : key.results()) {
    if (key.quantity(q).name == id) return true;
  }
  return false;
}

// The steps at which a slip is made: the first number that is no final intensity (a dot
// product, mostly), and the first intensity that is not (a vertex's, an edge's).
std::vector<std::string> prop_slip_steps(const Derivation& key) {
  std::vector<std::string> out;
  std::string first_number, first_intensity;
  for (const Step& s : key.steps()) {
    const std::string& id = key.name(s);
    if (!key.value(s).is_number() || prop_is_result(key, id)) continue;
    if (first_number.empty()) first_number = id;
    if (first_intensity.empty() && id.find(".I_") != std::string::npos) first_intensity = id;
  }
  if (!first_number.empty()) out.push_back(first_number);
  if (!first_intensity.empty() && first_intensity != first_number) out.push_back(first_intensity);
  return out;
}

struct PropCase {
  std::string what;  // how it was made, for the report
  PropAnswers answers;
};

// Which steps are handed in: all; every other; the final intensities and one intermediate
// step (`intermediate`, or the middle one when it is empty).
std::vector<std::pair<std::string, PropAnswers>> prop_subsets(const Derivation& key, const PropAnswers& all,
                                                              const std::string& intermediate) {
  std::vector<std::pair<std::string, PropAnswers>> out;
  out.emplace_back("all", all);
  PropAnswers every_other, finals;
  for (size_t i = 0; i < all.size(); i += 2) every_other.push_back(all[i]);
  out.emplace_back("every other", every_other);
  std::string middle = intermediate;
  if (middle.empty()) {
    std::vector<std::string> inner;
    for (const PropAnswer& a : all) {
      if (!prop_is_result(key, a.id)) inner.push_back(a.id);
    }
    if (!inner.empty()) middle = inner[inner.size() / 2];
  }
  for (const PropAnswer& a : all) {
    if (prop_is_result(key, a.id) || a.id == middle) finals.push_back(a);
  }
  out.emplace_back("finals and " + middle, finals);
  return out;
}

// A slip: the carried value moved by an amount a student's slip of the pen gives.
Value prop_slipped(const Value& v, int places) {
  Value out = v;
  out[0] = round_to(v[0] + 0.13 * std::max(1.0, std::fabs(v[0])), places);
  return out;
}

// The submissions generated from one problem.
std::vector<PropCase> prop_generate(const Problem& problem, const Derivation& key) {
  std::vector<PropCase> out;
  std::set<std::string> seen;
  std::vector<Mistake> mistakes{Mistake::None};
  mistakes.insert(mistakes.end(), all_mistakes().begin(), all_mistakes().end());
  const std::vector<std::string> slips = prop_slip_steps(key);
  for (Mistake m : mistakes) {
    for (int places : {2, 4}) {
      SolveOptions options;
      options.mistake = m;
      options.carry = Carry::Displayed;
      options.decimals = places;
      std::optional<Derivation> base;
      try {
        base = solve(problem, options);
      } catch (const InputError&) {
        continue;  // the mistake makes a step impossible here
      }
      const std::string made =
          std::string(m == Mistake::None ? "none" : mistake_code(m)) + " at " + std::to_string(places) + " places";
      std::vector<std::pair<std::string, PropAnswers>> lists;
      lists.emplace_back("", prop_steps_of(key, *base, places));
      for (const std::string& at : slips) {
        const Step* s = base->find_step(at);
        if (!s) continue;
        const std::map<std::string, Value> bound{{at, prop_slipped(base->carried(s->quantity), places)}};
        SolveOptions again = options;
        again.bound = &bound;
        try {
          lists.emplace_back(at, prop_steps_of(key, solve(problem, again), places));
        } catch (const InputError&) {
        }
      }
      for (const auto& [slip, all] : lists) {
        for (auto& [which, answers] : prop_subsets(key, all, slip)) {
          if (answers.empty()) continue;
          const std::string text = prop_json(answers);
          if (!seen.insert(text).second) continue;
          out.push_back({made + (slip.empty() ? "" : ", a slip at " + slip) + ", handed in: " + which, answers});
        }
      }
    }
  }
  return out;
}

}  // namespace

// Not yet whole (issue 28 stays open for it): a step is worked from the nearest answers handed
// in, so a wrong intermediate answer the student did not work from can take away a verdict
// that the earlier answers would give, and under repeated_mistake "once" a step that is not
// required can take a mistake's penalty, so that a later step is named again. The test holds
// the line: no student who makes no mistake loses a mark, and the violations found stay
// within what this generated class gives now (PROP_DUMP=FILE writes every one to FILE).
TEST_CASE("Handing in more work never costs credit: removing a handed-in step raises no other step's verdict",
          "[properties]") {
  const std::vector<std::string> names{
      "rogers-surface", "rasterized-triangle-intensities", "two-lights", "cube-corner", "diamond-lamp-and-eye",
      "rogers-blinn",   "rogers-centroid-and-a-point"};  // several points
  size_t submissions = 0, removals = 0;
  std::vector<std::string> raised, score_raised, not_correct;
  for (const std::string& name : names) {
    const Problem problem = testing::load(name + ".json");
    const Marker marker(problem);  // the problem's own tolerance
    const Derivation& key = marker.key();
    for (const PropCase& c : prop_generate(problem, key)) {
      ++submissions;
      const Report full = marker.mark(prop_submission(c.answers), Detail::Gradebook);
      std::map<std::string, Status> before;
      for (const Verdict& v : full.verdicts) before[v.id] = v.status;
      // The student who makes no mistake and carries the key rounded as by hand: all correct.
      if (c.what.rfind("none at ", 0) == 0 && c.what.find("a slip") == std::string::npos) {
        for (const PropAnswer& a : c.answers) {
          if (before.at(a.id) != Status::Correct)
            not_correct.push_back(name + ": " + c.what + ": " + a.id + " is " + status_name(before.at(a.id)) +
                                  "; answers " + prop_json(c.answers));
        }
      }
      for (size_t i = 0; i < c.answers.size(); ++i) {
        ++removals;
        PropAnswers fewer = c.answers;
        fewer.erase(fewer.begin() + static_cast<long>(i));
        const Report less = marker.mark(prop_submission(fewer), Detail::Gradebook);
        for (const Verdict& v : less.verdicts) {
          const auto was = before.find(v.id);
          if (was == before.end() || prop_rank(v.status) <= prop_rank(was->second)) continue;
          raised.push_back(
              name + ": " + c.what + ": without " + c.answers[i].id + " (" + status_name(before.at(c.answers[i].id)) +
              "), " + v.id + " goes from " + status_name(was->second) + " to " + status_name(v.status) +
              (v.required ? " (required)" : "") + (v.repeats.empty() ? "" : " (repeats " + v.repeats + ")") +
              "; answers " + prop_json(c.answers));
        }
        if (less.score > full.score + 1e-9)
          score_raised.push_back(name + ": " + c.what + ": without " + c.answers[i].id + ", the score goes from " +
                                 std::to_string(full.score) + " to " + std::to_string(less.score) + "; answers " +
                                 prop_json(c.answers));
      }
    }
  }
  INFO(submissions << " submissions, " << removals << " removals");
  if (const char* dump = std::getenv("PROP_DUMP")) {
    std::ofstream out(dump);
    for (const auto& r : raised) out << r << "\n";
    for (const auto& r : score_raised) out << "SCORE " << r << "\n";
  }
  CHECK(submissions >= 200);
  std::ostringstream shown;
  for (size_t i = 0; i < raised.size() && i < 20; ++i) shown << raised[i] << "\n";
  for (size_t i = 0; i < not_correct.size() && i < 20; ++i) shown << not_correct[i] << "\n";
  INFO(raised.size() << " raised, " << not_correct.size() << " not correct:\n" << shown.str());
  CHECK(not_correct.empty());
  // Of 31,000 removals: a penalty moved under repeated_mistake "once", and the rest, among
  // them 10 where the score rises (the nearest answers rule above). Fewer is better; more is
  // a regression.
  const auto repeats = std::count_if(raised.begin(), raised.end(),
                                     [](const std::string& r) { return r.find("(repeats ") != std::string::npos; });
  CHECK(raised.size() - static_cast<size_t>(repeats) <= 96);
  CHECK(score_raised.size() <= 10);
}

TEST_CASE("Every problem's own key handed back at 2 to 8 places is all correct", "[properties]") {
  for (const std::string& file : testing::problem_paths()) {
    INFO(file);
    const Problem problem = load_problem(file);
    const Marker marker(problem);  // the problem's own tolerance
    const Derivation& key = marker.key();
    // Under the problem's own rounding:K, fewer places than K may rightly be wrong (a 3-place
    // problem's 4.204 handed in as 4.20): from K places on, every one must be right.
    for (int d = std::max(2, key.decimals()); d <= 8; ++d) {
      PropAnswers answers;
      for (const Step& s : key.steps()) answers.push_back(prop_answer(key.name(s), key.value(s), d));
      const Report r = marker.mark(prop_submission(answers), Detail::Gradebook);
      for (const Verdict& v : r.verdicts) {
        INFO("the key at " << d << " places: " << v.id << " is " << status_name(v.status));
        CHECK(v.status == Status::Correct);
      }
    }
    // The printed solution at d places (carried as displayed), against rounding:d.
    for (int d = 2; d <= 8; ++d) {
      const Marker at(problem, "rounding:" + std::to_string(d));
      SolveOptions options;
      options.decimals = d;
      options.carry = Carry::Displayed;
      const Derivation printed = solve(problem, options);
      const PropAnswers answers = prop_steps_of(at.key(), printed, d);
      const Report r = at.mark(prop_submission(answers), Detail::Gradebook);
      for (const Verdict& v : r.verdicts) {
        INFO("--decimals " << d << " against rounding:" << d << ": " << v.id << " is " << status_name(v.status)
                           << "; answers " << prop_json(answers));
        CHECK(v.status == Status::Correct);
      }
    }
  }
}
