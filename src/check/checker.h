// Marking a student's answers against the derivation: per-step verdicts with a rounding-
// aware tolerance, follow-through credit, and named mistakes.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "check/answers.h"
#include "check/tolerance.h"
#include "derive/derivation.h"
#include "derive/mistakes.h"
#include "derive/solver.h"
#include "problem/spec.h"

namespace shadestep {

// The problem's "checking" object: {"tolerance", "required", "weights", "follow_through_credit"}.
struct CheckingRules {
  Tolerance tolerance;
  std::vector<std::string> required;      // step ids; default the final intensity of each technique
  std::map<std::string, double> weights;  // marks per required step (default 1)
  double follow_through_credit = 1;       // the fraction of a step's marks follow-through earns
  bool repeated_once = true;              // checking.repeated_mistake: "once" (true) or "every"
  double marks(const std::string& id) const;
};

// Reads p.checking against the derivation; `tolerance` (from the command line) wins over
// the problem's. Errors name the problem file (or --tolerance) and the JSON pointer.
CheckingRules read_checking_rules(const Problem& p, const Derivation& key, const std::optional<std::string>& tolerance);

enum class Status { Correct, FollowThrough, Incorrect, UnknownStep, Missing };
// "correct", "follow-through", "incorrect", "unknown-step", "missing"
const std::string& status_name(Status s);

// What a mark is for: a report, which prints each verdict's words (its message, and the
// answers a follow-through was worked from); a report of hints, for a student before the
// answers are out, whose words give no value of the key (a wrong value is told what kind of
// thing is wrong: the mistake, or the quantities the step is worked from) and which holds no
// expected value or accepted range; or a gradebook, which prints only statuses and scores, so
// that a verdict's words are not built for it. The verdicts, named mistakes, marks and credit
// are the same.
enum class Detail : unsigned char { Report, Hints, Gradebook };

// How many objects of type T this thread holds, and the most it held at once since
// reset_peak(): a member of each. A gradebook keeps no submission's verdicts once its row is
// written, nor every variant's Marker, so that marking a class holds as many as marking one
// submission does (tests count them).
template <class T>
class LiveTally {
 public:
  LiveTally() noexcept { up(); }
  LiveTally(const LiveTally&) noexcept { up(); }  // moves too, so that vectors of T move
  LiveTally& operator=(const LiveTally&) noexcept { return *this; }
  ~LiveTally() { --live_; }
  static long live() { return live_; }
  static long peak() { return peak_; }
  static void reset_peak() { peak_ = live_; }

 private:
  static void up() { peak_ = std::max(peak_, ++live_); }
  inline static thread_local long live_ = 0, peak_ = 0;
};

struct Verdict {
  std::string id;  // the step id (as written, for an unknown step)
  Status status = Status::Incorrect;
  std::optional<Value> given;  // the student's number (absent when missing or unknown)
  // given as the student typed it, a text a component (Detail::Report; empty: not kept).
  std::vector<std::string> typed;
  nlohmann::json given_raw;       // what was written, for an unknown step or a cell that holds no number
  std::optional<Value> expected;  // the key's value, full precision
  std::optional<IntervalValue> accepted;
  std::optional<Mistake> mistake;         // the mistake named
  std::optional<Mistake> also;            // and the other of a pair made together
  std::vector<Mistake> mistakes() const;  // both, in that order
  std::string repeats;                    // repeated_mistake "once": the step that already lost marks for them
  std::string message;                    // rich text (see rich_text.h); empty for Detail::Gradebook
  std::vector<std::string> used;          // follow-through: the earlier answers it was worked from (Detail::Report)
  bool required = false;
  double marks = 0, credit = 0;
  LiveTally<Verdict> tally;
};

struct Report {
  std::string file, student;  // student: from the file, else empty
  std::string student_name;   // the submission's, else the variant's when it is this student's; else empty
  std::vector<BadCell> bad;   // the submission's cells that hold no number, each an incorrect verdict
  bool hints = false;         // marked for Detail::Hints: no value of the key in it
  // The steps handed in in derivation order, then the scan-line table's entries, then the
  // steps of cells that hold no number, then missing ones, then unknown.
  std::vector<Verdict> verdicts;
  double score = 0, max = 0;
  // Every required step correct or follow-through.
  bool passed() const;
  std::string name() const { return student.empty() ? file : student; }
};

// A required step whose accepted range, at the tolerance, is wider than a tenth of its
// value: rounding to K places cannot pin it, and the report says so.
struct IllConditioned {
  std::string id;
  IntervalValue accepted;
  std::optional<int> decimals;  // the fewest places at which it would be pinned (none up to 10)
};

// A required step at which the tolerance cannot tell a named mistake from the right answer:
// the mistake's value is accepted as correct, or the range within which it would be named
// holds the key's value (so it is never named there). The lecturer is told (check's report,
// a warning line from solve, vary and check); a finer rounding may tell them apart.
struct Indistinct {
  std::string id;
  std::vector<Mistake> mistakes;  // in the table's order
  std::optional<int> decimals;  // under rounding:K or decimals:K, the fewest places that tell all apart (none up to 10)
};
// "p.json: under rounding:2, phong.I_P cannot tell the right answer from missing-ambient (a
// student who left out the ambient term I_a k_a); rounding:3 tells them apart": one line.
std::string indistinct_warning(const std::string& file, const Tolerance& t, const Indistinct& i);

// Two mistakes whose values lie within this many half-widths of their ranges as close to a
// student's number are a tie, which goes to the one first in the table (all_mistakes()).
inline constexpr double kMistakeTie = 1e-3;

// How far x is from a mistake's value `centre`, in half-widths of the range r within which
// it is named: how closely the mistake explains x (a vector's worst component counts).
inline double mistake_offset(double x, double centre, const Interval& r) {
  return std::fabs(x - centre) / std::max(0.5 * (r.hi - r.lo), 1e-12);
}
// Whether a mistake later in the table at `offset` explains a number better than the best so
// far, at `best`: closer by more than a tie. The checker names the mistakes in the table's
// order by this rule, and the Moodle bank writes its answers by it.
inline bool closer_mistake(double offset, double best) { return offset < best - kMistakeTie; }

// Marks submissions of one problem. The key, its accepted ranges and the derivations with
// each mistake are worked out once; a submission's numbers are then worked through the same
// trees (check/rework.h), and only the ranges its verdicts need are found, so marking many
// submissions is quick.
class Marker;
// Writes indistinct_warning's line for each of the marker's indistinct steps to out; with
// `said`, only a line not said before but for its file (a class's variants of one template).
void warn_indistinct(const Marker& marker, const std::string& file, std::ostream& out,
                     std::set<std::string>* said = nullptr);

class Marker {
 public:
  Marker(Problem problem, const std::optional<std::string>& tolerance = std::nullopt);

  const Problem& problem() const { return problem_; }
  const Derivation& key() const { return key_; }
  // What is accepted for each quantity of the key, by its QuantityId.
  const Ranges& key_ranges() const { return key_ranges_; }
  const IntervalValue& accepted(const std::string& id) const { return key_ranges_.at(*key_.find(id)); }
  const CheckingRules& rules() const { return rules_; }
  // The kind of value of the scan-line table's entry id that is no step ("phong.N[18,3]": a
  // vector), or nothing when the table has no such entry.
  std::optional<ValueKind> table_entry_kind(const std::string& id) const;
  const std::vector<IllConditioned>& ill_conditioned() const { return ill_conditioned_; }
  const std::vector<Indistinct>& indistinct() const { return indistinct_; }

  Submission load(const std::string& path) const;
  // Not for several threads at once on one Marker: it keeps the derivations it solves again
  // (resolved_) for the submissions after.
  Report mark(const Submission& submission, Detail detail = Detail::Report) const;

  // The wrong value of step `id` that each mistake gives, made on the key's own numbers, the
  // range within which the checker names it, and the message it then gives: for each mistake
  // that changes the step, in the order of all_mistakes(). For quizzes (Moodle's wrong answers).
  struct MistakenValue {
    Mistake mistake;
    Value value;
    IntervalValue named;
    std::string message;  // rich text
  };
  std::vector<MistakenValue> mistaken_values(const std::string& id) const;

 private:
  // A student's answer, by the key's QuantityId: their number, and what it stands for (half a
  // unit of the last place written, per component: Numbers::spread).
  struct Answer {
    QuantityId q;
    Value value, spread;
  };
  using Bound = std::vector<Answer>;
  // One side of a worked derivation: trees and their numbers. The trees are those of a
  // shape (the key, or the key with a mistake) worked on a student's numbers, or of the
  // derivation solved again when a choice the solver makes on a value went the other way.
  struct Side {
    const Derivation* d = nullptr;
    std::unique_ptr<const Derivation> solved;  // d, when solved again and not kept in resolved_
    Numbers n;
    const Ranges* natural = nullptr;            // what the problem allows (without a mistake)
    std::unique_ptr<const Ranges> own_natural;  // natural, for a derivation solved again
  };
  // A derivation and its accepted ranges, found when first asked for: under rounding:K
  // widened to take in the same derivation worked as by hand (carry: displayed at K places).
  // Only the key's own ranges are cut to what the problem allows: what follows from a
  // student's numbers, or from a mistake, follows whatever the problem allows.
  struct Worked {
    Mistake mistake = Mistake::None, also = Mistake::None;
    Side main;
    // Worked as by hand, found when a range first needs it: a step whose inputs are all the
    // student's numbers or data has the same range either way. (bound, shape, from_key and
    // options say how, and must outlive the Worked.)
    mutable std::optional<std::optional<Side>> hand;
    const Bound* bound = nullptr;
    const Derivation* shape = nullptr;
    const std::vector<MaybeQuantity>* from_key = nullptr;
    SolveOptions by_hand;
    Tolerance tolerance;
    bool keep_values = false;  // the key's own (no student's numbers bound in)
    bool cut = false;          // cut to what the problem allows: the key's own
    bool inner = true;         // rounding:K reaches the terms inside a formula
    // A mistake's shape on the key's numbers, asked for by every submission: a place for every
    // quantity's range, each found when first asked for (known), else empty.
    mutable Ranges ranges;
    mutable std::vector<char> known;
    mutable std::vector<std::pair<QuantityId, IntervalValue>> found;  // without ranges: those asked for
    const Derivation& d() const { return *main.d; }
    const Value& value(QuantityId q) const { return main.n.value[q]; }
  };
  // A mistake's shape (or a pair's): the key with it made, on the key's own numbers; for each
  // of the key's quantities its own (none when it has none), whether the mistake can change
  // it (a student's value for any other step is never explained by it, so the derivation on
  // their numbers need not be worked out), and whether it does change its value beyond what
  // is accepted; and for each of its own quantities the key's.
  struct Mistaken {
    Mistake mistake, also = Mistake::None;
    Worked worked;
    std::vector<MaybeQuantity> from_key, to_key;
    std::vector<char> affected, changes;
    // What may_explain walks, found once: what each of its own quantities' formula reads from
    // which a step built with the mistake can be reached, refs[ref_start[q] … ref_start[q + 1]);
    // and the affected steps each affected step of the key is worked from, through any depth,
    // by the key's QuantityId, above[above_start[q] … above_start[q + 1]).
    std::vector<QuantityId> ref_start, refs;
    std::vector<QuantityId> above_start, above;
  };

  // The shape of mistake m (with `also`, a pair), or nothing when it cannot be worked.
  std::optional<Mistaken> make_mistaken(Mistake m, Mistake also) const;
  // The pair of mistaken_[a] and mistaken_[b] (a < b), made when first asked for.
  const Mistaken* pair(size_t a, size_t b) const;
  // The derivation worked on `bound` with mistake m (and `also`): the trees of its shape (the
  // key's, or the mistake's; none: solved from scratch) worked on them, or solved again when a
  // choice goes the other way. Nothing when their numbers make a step impossible (a normal of
  // length 0, a value that overflows).
  std::optional<Worked> try_work(const Bound& bound, Mistake m, Mistake also, const Mistaken* shape,
                                 const Tolerance& tolerance, bool inner = true) const;
  // Shape's trees worked on `bound` (by the key's QuantityId; from_key maps them to the
  // shape's own, null: the key's shape): nothing when a choice goes the other way.
  std::optional<Side> on_shape(const Bound& bound, const Derivation& shape, const std::vector<MaybeQuantity>* from_key,
                               const SolveOptions& options) const;
  // One side: options.carry and options.decimals say how it carries; with a shape, its
  // trees are worked first, from_key mapping the key's quantities to its own (null: the
  // key's shape). Throws InputError when the solver does.
  Side side(const Bound& bound, const Derivation* shape, const std::vector<MaybeQuantity>* from_key,
            const SolveOptions& options) const;
  // w worked as by hand (null when the rounded numbers make a step impossible).
  const Side* hand_of(const Worked& w) const;
  // The accepted range of quantity q of w, and of w's step `id` when it has one (found
  // once, then kept), and of all its quantities.
  IntervalValue range_of(const Worked& w, QuantityId q) const;
  std::optional<IntervalValue> range(const Worked& w, const std::string& id) const;
  Ranges all_ranges(const Worked& w) const;
  // What a student whose value of step id is w's is told: the mistake and the right value.
  // With hints, without the right value.
  std::string mistake_message(const Worked& w, const std::string& id, bool hints = false) const;
  // Beside the value w works out for step id, the range within which the mistake is named,
  // when it reaches far from that value ("" else): see mistake_reach in checker.cpp.
  std::string mistake_reach(const Worked& w, const std::string& id, const Value& value) const;
  // Whether mk may explain the key's step q for a student who handed in `answer` (by the
  // key's QuantityId): its rewrite changes q's formula, or that of a step q reads that they
  // did not hand in, and no step q is worked from that they handed in and got right is one it
  // changes. key_numbers: whether its value on the key's own numbers may, too (no step q is
  // worked from that they handed in is one it can change).
  // seen and todo are the caller's, kept from call to call.
  bool may_explain(const Mistaken& mk, QuantityId q, const std::vector<const Value*>& answer, bool& key_numbers,
                   std::vector<char>& seen, std::vector<QuantityId>& todo) const;

  // Marking one submission (checker.cpp): what it keeps from step to step, and its parts.
  struct Marking;
  // The key's trees worked on all the student's numbers, and with mistaken_[k] (found once).
  const Worked* from_all(Marking& m) const;
  const Worked* with_mistake(Marking& m, size_t k) const;
  // The answers handed in for steps before q.
  Bound before(const Bound& all, QuantityId q) const;
  void mark_answer(Marking& m, size_t i, Verdict& v) const;
  void right_as_written(Marking& m, size_t i) const;
  void take_in_key(Answer& a) const;
  void spread_answers(Marking& m) const;
  // The single mistake, or pair, that best explains the student's value of step q.
  const Worked* name_mistake(Marking& m, QuantityId q, const std::string& id, const Value& given) const;
  // repeated_mistake: whether the mistakes named in v lose the marks of step `id`.
  void charge(Marking& m, const std::string& id, Verdict& v) const;
  std::string incorrect_message(const Verdict& v, QuantityId q, const Worked* named, const Worked* from_theirs,
                                bool hints) const;
  bool mark_table_entry(const Submission& sub, const std::pair<std::string, nlohmann::json>& entry, bool words,
                        bool hints, Report& report) const;
  // Each step (or table entry) a cell that holds no number was given for: incorrect, its
  // marks lost, and no value for any other step to be worked from.
  void mark_bad_cells(const Submission& sub, bool words, Report& report) const;
  // The student's name, and each given value as it was typed (for a report).
  void add_as_typed(const Submission& sub, bool words, Report& report) const;

  Problem problem_;
  Derivation key_;
  CheckingRules rules_;
  Ranges key_natural_;
  Ranges key_ranges_;
  std::vector<IllConditioned> ill_conditioned_;
  std::vector<Indistinct> indistinct_;
  // Whether a tolerance tells a mistake (made on the key's numbers, at that tolerance) from the
  // key at step q, whose range there is `accepted`: each value outside the other's range.
  bool tells_apart(const IntervalValue& accepted, const Worked& mistaken, QuantityId q) const;
  // Whether a mistake's range at step q holds the key's own value there: then the mistake is
  // never named at q, as it cannot be told from a right answer.
  bool holds_key(const IntervalValue& named, QuantityId q) const { return within(key_.quantity(q).value, named); }
  Ranges key_plain_ranges_;         // key_ranges_ without rounding inside a formula
  std::vector<char> inner_wider_;   // by QuantityId: whether key_ranges_ is wider than key_plain_ranges_
  std::vector<Value> key_rounded_;  // by QuantityId: the key's value rounded as take_in_key rounds it
  // The entries of the key's scan-line table that are no step of the derivation (the pixels
  // after the first two, …), sorted by id: the key's value and what is accepted, as the key
  // works the table and, under rounding:K, as it is worked by hand (carry: displayed at K).
  // Marked against these alone: the table is a walk, with no trees to work a student's
  // numbers through.
  struct TableEntry {
    std::string id;
    Value value;
    IntervalValue accepted;
  };
  std::vector<TableEntry> table_;
  const TableEntry* table_entry(const std::string& id) const;   // null: no entry of the table
  std::vector<char> required_;                                  // by the key's QuantityId
  std::vector<QuantityId> required_ids_;                        // rules_.required's, in its order
  std::vector<Mistaken> mistaken_;                              // each mistake made on the key's own numbers
  mutable std::vector<std::unique_ptr<const Mistaken>> pairs_;  // by a·n + b, made when first needed
  mutable std::vector<char> pair_tried_;
  // A derivation solved again on a student's numbers, for the options it was solved with:
  // the shape of every later student's whose numbers make the same choices, which are then
  // worked through its trees instead of solved again. The first kResolvedKept are kept,
  // found when first needed (so a Marker is not for several threads at once).
  struct Resolved {
    Mistake mistake, also;
    std::optional<Carry> carry;
    std::optional<int> decimals;
    std::unique_ptr<const Derivation> d;
    std::vector<MaybeQuantity> from_key;
    std::unique_ptr<const Ranges> natural;  // without a mistake
  };
  static constexpr size_t kResolvedKept = 64;
  mutable std::vector<Resolved> resolved_;
  LiveTally<Marker> tally_;
};

}  // namespace shadestep
