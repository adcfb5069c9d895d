// `check --moodle-responses`: a Moodle quiz's attempts marked as `check` marks them.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>

#include "check/checker.h"
#include "check/moodle_responses.h"
#include "check/render_check.h"
#include "cli/cli_check.h"
#include "cli/cli_vary.h"
#include "derive/step_id.h"
#include "problem/error.h"
#include "text/quote.h"
#include "text/rich_text.h"

namespace shadestep {

namespace fs = std::filesystem;

namespace {

// The state of an attempt that is marked (quiz_attempt::state_name(FINISHED): "statefinished"
// in mod/quiz/lang/en/quiz.php). The others are "In progress", "Overdue" and "Never
// submitted"; a user with no attempt has "-".
constexpr std::string_view kFinished = "Finished";

// One row of the download: a user's attempt (or a user with none), marked or why not.
struct Attempt {
  size_t r = 0;
  std::string user;        // the user's identity: the first identity column filled in, else the name
  std::string identity;    // the user's in the column Moodle's grade import is keyed by
  std::string file;        // "FILE:ROW"
  std::string not_marked;  // why it is not marked (its state, or what is wrong with it), else empty
  bool finished = false;   // finished, though perhaps not marked for an error
  // Each of shadestep's questions, marked, with the variant file it was marked against ("":
  // the problem's): a variant's marker may be let go of before the reports are written.
  std::vector<std::pair<std::string, Report>> questions;
  Report total;  // all of them in one, "2:gouraud.I_P" for question 2's
};

// The quiz's questions that are shadestep's, each a slot of the download, and what is marked
// in each: the required steps of the first variant (or the problem) met in it.
struct Quiz {
  std::vector<size_t> slots;
  std::vector<std::vector<std::string>> required;  // by question
  std::vector<std::string> first;                  // by question: the variant file first met there ("": the problem)
};

class MoodleMarking {
 public:
  MoodleMarking(const CheckArgs& a, const MoodleResponses& responses, VariantMarkers* variants, const Marker* plain,
                Detail detail)
      : a_(a), responses_(responses), variants_(variants), plain_(plain), detail_(detail) {}

  // The questions that are shadestep's: with one problem, the only slot (or the one whose
  // question names a variant); with variants, each slot a question of some attempt names one in.
  Quiz quiz() {
    Quiz q;
    if (!variants_) {
      q.slots.push_back(responses_.slots() == 1 ? 0 : kUnknownSlot);
      q.required.push_back(plain_->rules().required);
      q.first.emplace_back();
      return q;
    }
    for (size_t slot = 0; slot < responses_.slots(); ++slot) {
      for (size_t r = 0; r < responses_.rows(); ++r) {
        const auto named = responses_.named_variant(r, slot);
        const std::string* file = named ? variants_->file_of(named->first, named->second) : nullptr;
        if (!file) continue;
        q.slots.push_back(slot);
        q.required.push_back(variants_->marker(*file).rules().required);
        q.first.push_back(*file);
        break;
      }
    }
    return q;
  }

  Attempt mark(size_t r, const Quiz& quiz) {
    Attempt t;
    t.r = r;
    t.file = fmt::format("{}:{}", responses_.file(), responses_.row(r));
    t.user = user_of(r);
    const auto* key = responses_.grade_key();
    t.identity = key ? responses_.cell(r, key->second) : "";
    const std::string status = responses_.status(r);
    if (!status.empty() && status != kFinished) {
      t.not_marked = status == "-" ? "no attempt" : fmt::format("the attempt is {}, not {}", quote(status), kFinished);
      return t;
    }
    t.finished = true;
    try {
      for (size_t i = 0; i < quiz.slots.size(); ++i) {
        const size_t slot = quiz.slots[i] == kUnknownSlot ? responses_.only_slot(r) : quiz.slots[i];
        std::string whose, file;  // whose: said when the variant is not the user's own
        const Marker& marker = marker_of(r, slot, quiz.required[i], whose, file);
        Submission s = responses_.submission(r, slot, marker, t.user);
        if (quiz.slots.size() > 1) s.file += fmt::format(", question {}", responses_.slot_number(slot));
        s.file += whose;
        t.questions.emplace_back(file, marker.mark(s, detail_));
      }
    } catch (const InputError& e) {
      t.not_marked = e.message();
      t.questions.clear();
      return t;
    }
    t.total = combined(t.questions);
    return t;
  }

 private:
  static constexpr size_t kUnknownSlot = static_cast<size_t>(-1);

  // The user of row r: their first identity column filled in, else their name, else the row.
  std::string user_of(size_t r) const {
    for (const auto& [header, k] : responses_.identities()) {
      if (std::string v = responses_.cell(r, k); !v.empty()) return v;
    }
    const std::string name = responses_.name(r);
    return name.empty() ? fmt::format("row {}", responses_.row(r)) : name;
  }

  // The marker of row r's question in slot: the problem's, or the variant its question text
  // names (whoever's it is: whose then says so when it is not this user's).
  const Marker& marker_of(size_t r, size_t slot, const std::vector<std::string>& required, std::string& whose,
                          std::string& variant) {
    if (!variants_) return *plain_;
    const auto named = responses_.named_variant(r, slot);
    const std::string where = fmt::format("row {}: ", responses_.row(r));
    if (!named) {
      throw InputError(responses_.file(), "",
                       where + fmt::format("the question in slot {} names no variant (\"Variant: ID · template: "
                                           "STEM\"), though other attempts' do: the quiz drew another question",
                                           responses_.slot_number(slot)));
    }
    const std::string* file = variants_->file_of(named->first, named->second);
    if (!file) {
      throw InputError(responses_.file(), "",
                       where + fmt::format("the question names the variant of {} of template {}, which is not in {}",
                                           quote(named->first), quote(named->second), a_.variants));
    }
    variant = *file;
    const Marker& marker = variants_->marker(*file);
    if (marker.rules().required != required) {
      throw InputError(*file, "",
                       "its required steps differ from the other variants' of its question, so it has no column in "
                       "the gradebook");
    }
    // The user's own when the variant's student is one of their identities, or its roster's
    // name is theirs (a site that shows the email address alone, a roster of ID numbers).
    const auto& origin = marker.problem().variant;
    bool own = origin && !origin->name.empty() && origin->name == responses_.name(r);
    for (const auto& [header, k] : responses_.identities()) own = own || responses_.cell(r, k) == named->first;
    if (!own) whose = fmt::format(" (the variant of {}, which the quiz gave this attempt)", named->first);
    return marker;
  }

  // The questions' reports as one: each verdict's id "N:id" for question N when there are several.
  static Report combined(const std::vector<std::pair<std::string, Report>>& questions) {
    if (questions.size() == 1) return questions[0].second;
    Report total = questions[0].second;
    total.verdicts.clear(), total.bad.clear();
    total.score = total.max = 0;
    for (size_t i = 0; i < questions.size(); ++i) {
      const Report& r = questions[i].second;
      const std::string prefix = std::to_string(i + 1) + ":";
      for (Verdict v : r.verdicts) {
        v.id = prefix + v.id;
        total.verdicts.push_back(std::move(v));
      }
      for (BadCell b : r.bad) {
        b.id = prefix + b.id;
        total.bad.push_back(std::move(b));
      }
      total.score += r.score, total.max += r.max;
    }
    total.file = total.file.substr(0, total.file.find(", question "));
    return total;
  }

  const CheckArgs& a_;
  const MoodleResponses& responses_;
  VariantMarkers* variants_;
  const Marker* plain_;
  Detail detail_;
};

// The gradebook's columns: each question's required steps, "N:id" and "Question N, …" in
// words when the quiz has several.
std::vector<GradebookColumn> quiz_columns(const Quiz& quiz, VariantMarkers* variants, const Marker* plain) {
  std::vector<GradebookColumn> out;
  for (size_t i = 0; i < quiz.required.size(); ++i) {
    // The first variant met in this slot: its steps' words are every variant's.
    const Marker* marker = quiz.first[i].empty() ? plain : &variants->marker(quiz.first[i]);
    for (const auto& id : quiz.required[i]) {
      std::string words = rich_to_plain(step_words(marker->key().quantity(*marker->key().find(id)).id));
      if (quiz.required.size() == 1) {
        out.push_back({id, std::move(words)});
      } else {
        out.push_back({std::to_string(i + 1) + ":" + id, fmt::format("Question {}, {}", i + 1, words)});
      }
    }
  }
  return out;
}

// Which of a user's attempts counts: the finished and marked one by the grading method,
// else (none was) nothing.
const Attempt* counted(const std::vector<const Attempt*>& mine, CheckArgs::Attempts method) {
  const Attempt* best = nullptr;
  for (const Attempt* t : mine) {
    if (!t->not_marked.empty()) continue;
    if (!best || method == CheckArgs::Attempts::Last ||
        (method == CheckArgs::Attempts::Highest && t->total.score > best->total.score)) {
      best = t;
    }
  }
  return best;
}

}  // namespace

int run_check_moodle(const CheckArgs& a, std::ostream& out, std::ostream& err) {
  if (a.gradebook.empty()) {
    throw UsageError("--moodle-responses marks a quiz's attempts: give --gradebook FILE to write the marks to");
  }
  if (!a.output.empty()) throw UsageError("-o writes one report; with --gradebook the marks go to the CSV");
  if (!a.submissions.empty() || a.variants.empty() == a.problem.empty()) {
    throw UsageError("--moodle-responses FILE takes either PROBLEM or --variants DIR, and no answer files");
  }
  const MoodleResponses responses(a.moodle_responses, a.decimal_comma);
  const std::pair<std::string, size_t>* key = responses.grade_key();
  if (a.moodle_gradebook && !key) {
    throw InputError(responses.file(), "",
                     "no \"ID number\", \"Email address\" or \"Username\" column to key Moodle's "
                     "grade import by: download the report with the students' identity shown");
  }
  const std::optional<std::string> tolerance = a.tolerance.empty() ? std::nullopt : std::optional(a.tolerance);
  std::optional<VariantMarkers> variants;
  std::optional<Marker> plain;
  std::vector<std::string> inputs{a.moodle_responses};
  if (!a.variants.empty()) {
    variants.emplace(a.variants, tolerance, &err);
    for (const auto& file : variants->files()) inputs.push_back(file);
    // A quiz drawing a random question from a category serves a student any variant: only
    // the question text says which.
    if (!responses.has_question_text()) {
      throw InputError(responses.file(), "",
                       "the download has no question text, so which variant each attempt was given is not known: "
                       "download the Responses report again with \"Question text\" ticked among what it shows");
    }
  } else {
    plain.emplace(load_problem(a.problem), tolerance);
    warn_indistinct(*plain, a.problem, err);
    inputs.push_back(a.problem);
  }
  VariantMarkers* v = variants ? &*variants : nullptr;
  const Marker* p = plain ? &*plain : nullptr;
  MoodleMarking marking(a, responses, v, p, detail_for(a));
  const Quiz quiz = marking.quiz();
  if (quiz.slots.empty()) {
    throw InputError(
        responses.file(), "",
        fmt::format("no attempt's question names a variant in {} (\"Variant: ID · template: STEM\")", a.variants));
  }

  // Every row marked, then each user's rows in the order they first appear.
  std::vector<Attempt> attempts;
  attempts.reserve(responses.rows());
  for (size_t r = 0; r < responses.rows(); ++r) attempts.push_back(marking.mark(r, quiz));
  std::vector<std::string> users;
  std::map<std::string, std::vector<const Attempt*>> by_user;
  for (const Attempt& t : attempts) {
    auto& mine = by_user[t.user];
    if (mine.empty()) users.push_back(t.user);
    mine.push_back(&t);
  }

  // The reports of --out-dir: one per counted attempt, and with several questions one per question.
  std::vector<std::pair<std::string, std::string>> names;
  std::vector<const Attempt*> counts(users.size(), nullptr);
  for (size_t u = 0; u < users.size(); ++u) {
    counts[u] = counted(by_user[users[u]], a.attempts);
    if (!counts[u]) continue;
    for (size_t q = 0; q < counts[u]->questions.size(); ++q) {
      const std::string who = quiz.slots.size() == 1 ? users[u] : fmt::format("{} (question {})", users[u], q + 1);
      names.emplace_back(who, counts[u]->file);
    }
  }
  ReportFiles reports(a, names, inputs);
  Gradebook book(quiz_columns(quiz, v, p),
                 (p ? p : &variants->marker(variants->files().front()))->rules().repeated_once,
                 moodle_grades(a, key ? key->first : "ID number", responses.quiz_grade()),
                 quiz.slots.size() > 1 ? quiz.slots.size() : 0);
  bool all_passed = true;
  for (size_t u = 0; u < users.size(); ++u) {
    const auto& mine = by_user[users[u]];
    const Attempt* c = counts[u];
    // A user with no attempt that counts has one row, saying why: their last finished attempt's
    // error, else their last row's state. Every attempt not counted is said on the terminal.
    const Attempt* shown = nullptr;
    for (const Attempt* t : mine) {
      if (!c && (!shown || t->finished || !shown->finished)) shown = t;
    }
    for (const Attempt* t : mine) {
      if (t == c) continue;
      const std::string why = !t->not_marked.empty()
                                  ? t->not_marked
                                  : fmt::format("--attempts {} counts the attempt at row {}",
                                                a.attempts == CheckArgs::Attempts::Highest ? "highest"
                                                : a.attempts == CheckArgs::Attempts::First ? "first"
                                                                                           : "last",
                                                responses.row(c->r));
      out << fmt::format("{}: not marked: {}\n", escape_controls(t->file), escape_controls(why));
      if (t == shown) {
        book.add_error(t->file, t->finished ? why : "not marked: " + why, t->user);
        all_passed = false;
      }
    }
    if (!c) continue;
    const Report& total = c->total;
    if (a.moodle_gradebook && c->identity.empty()) {
      // Moodle's import would match no user and stop there: this attempt has no row.
      out << fmt::format("{}: not in Moodle's gradebook: no {} to key it by\n", escape_controls(c->file),
                         key ? key->first : "identity");
      all_passed = false;
      continue;
    }
    all_passed = all_passed && total.passed();
    const std::string bad = bad_cells_text(total);
    out << fmt::format("{}: {} of {}{}\n", escape_controls(total.name()), total.score, total.max,
                       bad.empty() ? "" : " (" + escape_controls(bad) + ")");
    std::vector<double> scores;
    for (const auto& question : c->questions) scores.push_back(question.second.score);
    book.add(total, c->identity, quiz.slots.size() > 1 ? scores : std::vector<double>());
    for (size_t q = 0; reports.on() && q < c->questions.size(); ++q) {
      Report report = c->questions[q].second;
      if (quiz.slots.size() > 1) report.student = fmt::format("{} (question {})", users[u], q + 1);
      const std::string& file = c->questions[q].first;
      reports.write(file.empty() ? *p : variants->marker(file), report);
    }
  }
  write_file_atomically(a.gradebook, book.csv(), inputs);
  reports.commit();
  return all_passed ? kExitOk : kExitWrongAnswers;
}

}  // namespace shadestep
