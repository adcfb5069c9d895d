#include "check/checker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/suggest.h"
#include "text/numbers.h"
#include "text/rich_text.h"
#include "text/quote.h"

namespace shadestep {

namespace {

std::vector<std::string> step_ids(const Derivation& d) {
  std::vector<std::string> ids;
  for (const auto& s : d.steps()) ids.push_back(d.name(s));
  return ids;
}

// "$I_{Q} = 4.49$": a step's symbol and a value as the derivation prints it.
std::string equals(const Derivation& d, const std::string& id, const Value& v) {
  return math(d.quantity(*d.find(id)).symbol + " = " + d.display(v));
}

// The student's answers a step of d was worked from: the bound steps (by n) its formula
// reaches without passing through another bound step, in derivation order.
std::vector<std::string> worked_from(const Derivation& d, const Numbers& n, QuantityId id) {
  std::vector<QuantityId> found, todo = references(d.pool(), d.step_of(id)->formula);
  std::set<QuantityId> seen;
  while (!todo.empty()) {
    const QuantityId at = todo.back();
    todo.pop_back();
    if (!seen.insert(at).second) continue;
    const Step* s = d.step_of(at);
    if (!s) continue;
    if (n.bound[at]) found.push_back(at);
    else for (QuantityId r : references(d.pool(), s->formula)) todo.push_back(r);
  }
  std::sort(found.begin(), found.end());  // quantities are numbered in derivation order
  std::vector<std::string> out;
  for (QuantityId q : found) out.push_back(d.quantity(q).name);
  return out;
}

// How far v is from centre, in half-widths of the range r (the worst component): how
// closely a candidate explains a student's number.
double offset(const Value& v, const Value& centre, const IntervalValue& r) {
  double worst = 0;
  for (int k = 0; k < v.size(); ++k) {
    worst = std::max(worst, std::fabs(v[k] - centre[k]) / std::max(0.5 * (r[k].hi - r[k].lo), 1e-12));
  }
  return worst;
}

// Whether a range is too wide to pin a value: more than a tenth of its size.
bool too_wide(const IntervalValue& r, const Value& key) {
  double size = 0;
  for (int i = 0; i < key.size(); ++i) size = std::max(size, std::fabs(key[i]));
  return size > 0 && width(r) > 0.1 * size;
}

}  // namespace

double CheckingRules::marks(const std::string& id) const {
  auto it = weights.find(id);
  return it == weights.end() ? 1.0 : it->second;
}

const std::string& status_name(Status s) {
  static const std::string names[] = {"correct", "follow-through", "incorrect", "unknown-step", "missing"};
  return names[static_cast<int>(s)];
}

bool Report::passed() const {
  return std::all_of(verdicts.begin(), verdicts.end(), [](const Verdict& v) {
    return !v.required || v.status == Status::Correct || v.status == Status::FollowThrough;
  });
}

CheckingRules read_checking_rules(const Problem& p, const Derivation& key, const std::optional<std::string>& tolerance) {
  CheckingRules rules;
  rules.required = validate_checking(p, key);
  rules.tolerance.digits = p.decimals;
  if (p.checking.tolerance) rules.tolerance = *p.checking.tolerance;
  if (tolerance) rules.tolerance = parse_tolerance(*tolerance, p.decimals, "--tolerance", "");
  for (const auto& [w, marks] : p.checking.weights) rules.weights[resolve_step_id(w.id, key, p.point.name)] = marks;
  rules.follow_through_credit = p.checking.follow_through_credit;
  return rules;
}

Marker::Marker(Problem problem, const std::optional<std::string>& tolerance)
    : problem_(std::move(problem)), key_(solve(problem_)), rules_(read_checking_rules(problem_, key_, tolerance)) {
  key_natural_ = natural_ranges(key_);
  key_ranges_ = all_ranges(*try_work({}, Mistake::None, nullptr, rules_.tolerance));
  for (Mistake m : all_mistakes()) {
    auto w = try_work({}, m, nullptr, rules_.tolerance);
    if (!w) continue;
    w->ranges = all_ranges(*w);
    const Derivation& d = w->d();
    Mistaken made{m, std::move(*w), std::vector<QuantityId>(key_.quantities().size(), kNone),
                  std::vector<char>(key_.quantities().size(), 0)};
    // A step is affected when it is built with the mistake or reads an affected step.
    std::vector<bool> changed(d.quantities().size(), false);
    for (const auto& s : d.steps()) {
      bool c = s.mistaken;
      for (QuantityId r : references(d.pool(), s.formula)) c = c || changed[r];
      changed[s.quantity] = c;
    }
    for (QuantityId q = 0; q < key_.quantities().size(); ++q) {
      const auto own = d.find(key_.quantity(q).name);
      if (!own) continue;
      made.from_key[q] = *own;
      made.affected[q] = d.step_of(*own) && changed[*own];
    }
    mistaken_.push_back(std::move(made));
  }
  // A required step that rounding to K places cannot pin: the report says how many places would.
  if (rules_.tolerance.kind == Tolerance::Kind::Rounding) {
    for (const auto& id : rules_.required) {
      const QuantityId q = *key_.find(id);
      if (!too_wide(key_ranges_[q], key_.quantity(q).value)) continue;
      IllConditioned ill{id, key_ranges_[q], std::nullopt};
      for (int places = rules_.tolerance.digits + 1; places <= 10 && !ill.decimals; ++places) {
        Tolerance finer = rules_.tolerance;
        finer.digits = places;
        const auto w = try_work({}, Mistake::None, nullptr, finer);
        if (!too_wide(range_of(*w, q), key_.quantity(q).value)) ill.decimals = places;
      }
      ill_conditioned_.push_back(ill);
    }
  }
}

std::optional<Marker::Side> Marker::on_shape(const Bound& bound, const Derivation& shape,
                                             const std::vector<QuantityId>* from_key, const SolveOptions& options) const {
  std::vector<const Value*> at(shape.quantities().size(), nullptr);
  for (const auto& [q, v] : bound) {
    const QuantityId own = from_key ? (*from_key)[q] : q;
    if (own != kNone) at[own] = &v;
  }
  auto n = rework(shape, at, options.carry.value_or(shape.carry()), options.decimals.value_or(shape.decimals()));
  if (!n) return std::nullopt;
  Side s;
  s.d = &shape;
  s.n = std::move(*n);
  return s;
}

Marker::Side Marker::side(const Bound& bound, const Derivation* shape, const std::vector<QuantityId>* from_key,
                          const SolveOptions& options) const {
  const bool natural = options.mistake == Mistake::None;
  if (shape) {
    if (auto s = on_shape(bound, *shape, from_key, options)) {
      if (natural) s->natural = &key_natural_;  // a shape without a mistake is the key's
      return std::move(*s);
    }
  }
  // A choice went the other way (a light now behind the surface), or no shape: the shape an
  // earlier student's numbers were solved into, when these make the same choices, else solve.
  for (const Resolved& r : resolved_) {
    if (r.mistake != options.mistake || r.carry != options.carry || r.decimals != options.decimals) continue;
    if (auto s = on_shape(bound, *r.d, &r.from_key, options)) {
      s->natural = r.natural.get();
      return std::move(*s);
    }
  }
  std::map<std::string, Value> named;
  for (const auto& [q, v] : bound) named.emplace(key_.quantity(q).name, v);
  SolveOptions o = options;
  o.bound = &named;
  auto solved = std::make_unique<const Derivation>(solve(problem_, o));
  std::unique_ptr<const Ranges> own_natural;
  if (natural) own_natural = std::make_unique<const Ranges>(natural_ranges(*solved));
  Side s;
  s.d = solved.get();
  s.n = numbers_of(*solved);
  s.natural = own_natural.get();
  if (!bound.empty() && resolved_.size() < kResolvedKept) {  // kept for the students after
    Resolved r{options.mistake, options.carry, options.decimals, std::move(solved),
               std::vector<QuantityId>(key_.quantities().size(), kNone), std::move(own_natural)};
    for (QuantityId q = 0; q < key_.quantities().size(); ++q) r.from_key[q] = r.d->find(key_.quantity(q).name).value_or(kNone);
    resolved_.push_back(std::move(r));
  } else {
    s.solved = std::move(solved);
    s.own_natural = std::move(own_natural);
  }
  return s;
}

// Under rounding:K a student who rounds every step to K places and carries the rounded
// numbers on reaches the values of the derivation worked with carry: displayed at K places,
// which can lie further from the exact ones than one step's rounding explains (for Rogers'
// flat I_P at K = 2: 3.94 against 3.86). Both are honest, and a student who carries some
// steps more exactly lands between them, so the range of a right answer (or of one that
// follows through) spans both. A mistake is named on narrower evidence: only when the
// student's value is within rounding of the mistaken derivation itself, so that the value
// the message quotes is the one the student's matches.
std::optional<Marker::Worked> Marker::try_work(const Bound& bound, Mistake m, const Mistaken* shape,
                                               const Tolerance& tolerance) const {
  Worked w;
  w.mistake = m;
  w.tolerance = tolerance;
  // The key itself (no student's numbers bound in) keeps its own values: at 0 places with
  // carry: displayed a "cosine" of rounded vectors can be 2, and the key's I_P lie above
  // what the light allows; a student who works as the problem says must still be right.
  w.keep_values = m == Mistake::None && bound.empty();
  SolveOptions options;
  options.mistake = m;
  try {
    w.main = m == Mistake::None ? side(bound, &key_, nullptr, options)
                                : side(bound, shape ? &shape->worked.d() : nullptr, shape ? &shape->from_key : nullptr,
                                       options);
  } catch (const InputError&) {
    return std::nullopt;
  }
  if (m == Mistake::None && tolerance.kind == Tolerance::Kind::Rounding) {
    SolveOptions by_hand;
    by_hand.carry = Carry::Displayed;
    by_hand.decimals = tolerance.digits;
    try {
      w.hand = side(bound, &key_, nullptr, by_hand);
    } catch (const InputError&) {
      // the rounded numbers make a step impossible: only the exact chain counts
    }
  }
  return w;
}

IntervalValue Marker::range_of(const Worked& w, QuantityId q) const {
  const Side& main = w.main;
  const Tolerance& t = w.tolerance;
  if (w.mistake != Mistake::None) return accepted_range(*main.d, main.n, q, t, nullptr);
  IntervalValue r = accepted_range(*main.d, main.n, q, t, &(*main.natural)[q], w.keep_values);
  if (!w.hand || !main.d->step_of(q)) return r;
  const Side& hand = *w.hand;
  const auto h = hand.d == main.d ? std::optional(q) : hand.d->find(main.d->quantity(q).name);
  if (h) join(r, accepted_range(*hand.d, hand.n, *h, t, &(*hand.natural)[*h]));
  return r;
}

std::optional<IntervalValue> Marker::range(const Worked& w, const std::string& id) const {
  const auto q = w.d().find(id);
  if (!q) return std::nullopt;
  if (!w.ranges.empty()) return w.ranges[*q];
  for (const auto& [at, r] : w.found) {
    if (at == *q) return r;
  }
  return w.found.emplace_back(*q, range_of(w, *q)).second;
}

Ranges Marker::all_ranges(const Worked& w) const {
  Ranges out(w.d().quantities().size());
  for (QuantityId q = 0; q < out.size(); ++q) out[q] = range_of(w, q);
  return out;
}

std::string Marker::mistake_message(Mistake m, const Worked& w, const std::string& id) const {
  const QuantityId wrong = *w.d().find(id);
  return explain_mistake(m, key_, w.d(), wrong, &w.main.n.carried) + " " +
         fmt::format("Worked that way, {}; the right value is {}.", equals(key_, id, w.value(wrong)),
                     key_.display(key_.quantity(*key_.find(id)).value));
}

std::vector<Marker::MistakenValue> Marker::mistaken_values(const std::string& id) const {
  std::vector<MistakenValue> out;
  const auto q = key_.find(id);
  if (!q) return out;
  for (const Mistaken& mk : mistaken_) {
    if (!mk.affected[*q]) continue;
    const auto named = range(mk.worked, id);
    if (!named) continue;
    out.push_back({mk.mistake, mk.worked.value(*mk.worked.d().find(id)), *named, mistake_message(mk.mistake, mk.worked, id)});
  }
  return out;
}

Submission Marker::load(const std::string& path) const { return load_submission(path, key_, problem_.point.name); }

Report Marker::mark(const Submission& sub, Detail detail) const {
  const bool words = detail == Detail::Report;
  Report report;
  report.file = sub.file;
  report.student = sub.student;
  report.verdicts.reserve(sub.answers.size() + rules_.required.size() + sub.unknown.size());
  Bound all;  // by the key's QuantityId, in derivation order
  all.reserve(sub.answers.size());
  for (const auto& [id, v] : sub.answers) all.emplace_back(*key_.find(id), v);
  std::vector<const Value*> answer(key_.quantities().size(), nullptr);
  for (const auto& [q, v] : all) answer[q] = &v;

  // The derivation worked from all the student's numbers: each step's own value there is
  // what follows from the student's earlier answers. If their numbers make some step
  // impossible, each step is worked from the answers before it alone. Worked out when
  // first needed, as is the same for each mistake.
  std::optional<std::optional<Worked>> theirs;
  auto from_all = [&]() -> const Worked* {
    if (!theirs) theirs = try_work(all, Mistake::None, nullptr, rules_.tolerance);
    return *theirs ? &**theirs : nullptr;
  };
  auto before = [&](QuantityId q) {
    Bound earlier;
    const size_t at = key_.index(*key_.step_of(q));
    for (const auto& [other, v] : all) {
      if (key_.index(*key_.step_of(other)) < at) earlier.emplace_back(other, v);
    }
    return earlier;
  };
  std::vector<std::optional<std::optional<Worked>>> theirs_mistaken(mistaken_.size());
  auto with_mistake = [&](size_t k) -> const Worked* {
    auto& w = theirs_mistaken[k];
    if (!w) w = try_work(all, mistaken_[k].mistake, &mistaken_[k], rules_.tolerance);
    return *w ? &**w : nullptr;
  };

  for (size_t i = 0; i < sub.answers.size(); ++i) {
    const auto& [id, given] = sub.answers[i];
    const QuantityId q = all[i].first;
    Verdict v;
    v.id = id;
    v.given = given;
    v.expected = key_.quantity(q).value;
    v.accepted = key_ranges_[q];
    if (within(given, *v.accepted)) {
      v.status = Status::Correct;
      if (words) v.message = "Correct.";
      report.verdicts.push_back(std::move(v));
      continue;
    }
    std::optional<Worked> fallback;
    const Worked* from_theirs = from_all();
    if (!from_theirs && (fallback = try_work(before(q), Mistake::None, nullptr, rules_.tolerance))) {
      from_theirs = &*fallback;
    }
    const auto follows = from_theirs ? range(*from_theirs, id) : std::nullopt;
    if (follows && within(given, *follows)) {
      v.status = Status::FollowThrough;
      if (words) {
        const QuantityId own = *from_theirs->d().find(id);
        v.used = worked_from(from_theirs->d(), from_theirs->main.n, own);
        std::vector<std::string> shown;
        for (const auto& u : v.used) shown.push_back(equals(key_, u, *answer[*key_.find(u)]));
        v.message = fmt::format("Not the key's {}, but it follows correctly from your {}, which {} {}.",
                                key_.display(*v.expected), and_list(shown), v.used.size() == 1 ? "gives" : "give",
                                equals(key_, id, from_theirs->value(own)));
      }
      report.verdicts.push_back(std::move(v));
      continue;
    }
    // The closest of the mistakes that, made on the key's or on the student's numbers, give the value.
    double best = INFINITY;
    const Worked* best_worked = nullptr;
    for (size_t k = 0; k < mistaken_.size(); ++k) {
      if (!mistaken_[k].affected[q]) continue;
      const Worked* own = with_mistake(k);
      for (const Worked* w : {&mistaken_[k].worked, own}) {
        const auto r = w ? range(*w, id) : std::nullopt;
        if (!r || !within(given, *r)) continue;
        const double off = offset(given, w->value(*w->d().find(id)), *r);
        // A tie (within rounding noise) goes to the mistake first in the table, and to the
        // one made on the key's numbers.
        if (off < best - kMistakeTie) best = off, v.mistake = mistaken_[k].mistake, best_worked = w;
      }
    }
    v.status = Status::Incorrect;
    if (words && v.mistake) {
      v.message = mistake_message(*v.mistake, *best_worked, id);
    } else if (words) {
      const auto own = from_theirs ? from_theirs->d().find(id) : std::nullopt;
      const bool had_earlier = own && from_theirs->d().step_of(*own) &&
                               !worked_from(from_theirs->d(), from_theirs->main.n, *own).empty();
      v.message = fmt::format("Expected {}{}.", equals(key_, id, *v.expected),
                              had_earlier ? ", and it does not follow from your earlier answers either" : "");
    }
    report.verdicts.push_back(std::move(v));
  }

  for (const auto& id : rules_.required) {
    if (answer[*key_.find(id)]) continue;
    Verdict v;
    v.id = id;
    v.status = Status::Missing;
    v.expected = key_.quantity(*key_.find(id)).value;
    v.accepted = accepted(id);
    if (words) v.message = "Not handed in.";
    report.verdicts.push_back(std::move(v));
  }

  const std::vector<std::string> ids = sub.unknown.empty() || !words ? std::vector<std::string>() : step_ids(key_);
  for (const auto& [written, value] : sub.unknown) {
    Verdict v;
    v.id = written;
    v.status = Status::UnknownStep;
    v.given_raw = value;
    if (words && key_.find(written)) {
      v.message = fmt::format("{} is data of the problem, not a step; it is not marked.", quote(written));
    } else if (words) {
      v.message = fmt::format("There is no step {} in this derivation{}; it is not marked.", quote(written),
                              did_you_mean(written, ids));
    }
    report.verdicts.push_back(std::move(v));
  }

  for (auto& v : report.verdicts) {
    if (std::find(rules_.required.begin(), rules_.required.end(), v.id) == rules_.required.end()) continue;
    v.required = true;
    v.marks = rules_.marks(v.id);
    if (v.status == Status::Correct) v.credit = v.marks;
    else if (v.status == Status::FollowThrough) v.credit = v.marks * rules_.follow_through_credit;
    report.score += v.credit;
    report.max += v.marks;
  }
  return report;
}

}  // namespace shadestep
