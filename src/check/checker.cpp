#include "check/checker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "check/render_check.h"
#include "derive/scanlines.h"
#include "derive/solver.h"
#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/suggest.h"
#include "text/numbers.h"
#include "text/quote.h"
#include "text/rich_text.h"

namespace shadestep {

namespace {

std::vector<std::string> step_ids(const Derivation& d) {
  std::vector<std::string> ids;
  for (const auto& s : d.steps()) ids.push_back(d.name(s));
  return ids;
}

// A value in a sentence: a number as it prints, a vector or a colour as math.
std::string as_math(const Derivation& d, const Value& v, int places = -1) {
  const std::string shown = places < 0 ? d.display(v) : d.display(v, places);
  return v.is_number() ? shown : math(shown);
}

// "$I_{Q} = 4.49$": a step's symbol and a value as the derivation prints it.
std::string equals(const Derivation& d, const std::string& id, const Value& v) {
  return math(d.quantity(*d.find(id)).symbol + " = " + d.display(v));
}

// The student's answers a step of d was worked from: the bound steps (by n) its formula
// reaches without passing through another bound step, in derivation order.
std::vector<QuantityId> worked_from(const Derivation& d, const Numbers& n, QuantityId id) {
  const auto first = d.reads(id);
  std::vector<QuantityId> found, todo(first.begin(), first.end());
  std::vector<char> seen(d.quantities().size(), 0);
  while (!todo.empty()) {
    const QuantityId at = todo.back();
    todo.pop_back();
    if (seen[at]) continue;
    seen[at] = 1;
    const Step* s = d.step_of(at);
    if (!s) continue;
    if (n.bound[at])
      found.push_back(at);
    else
      for (QuantityId r : d.reads(at)) todo.push_back(r);
  }
  std::sort(found.begin(), found.end());  // quantities are numbered in derivation order
  return found;
}

// Whether every quantity formula e reads is one for which pick holds.
template <class Pick>
bool reads_only(const ExprPool& pool, ExprId e, const Pick& pick) {
  const Node& n = pool.node(e);
  if (n.op == Op::Ref) return pick(n.ref);
  for (size_t i = 0; i < n.count; ++i) {
    if (!reads_only(pool, pool.arg(e, i), pick)) return false;
  }
  return true;
}

// How far v is from centre, in half-widths of the range r (the worst component): how
// closely a candidate explains a student's number.
double offset(const Value& v, const Value& centre, const IntervalValue& r) {
  double worst = 0;
  for (int k = 0; k < v.size(); ++k) worst = std::max(worst, mistake_offset(v[k], centre[k], r[k]));
  return worst;
}

// Whether a mistake leaves a value as it is (here it is no mistake at all): to rounding noise.
bool same_value(const Value& a, const Value& b) {
  for (int i = 0; i < a.size(); ++i) {
    if (std::fabs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::fabs(b[i]))) return false;
  }
  return true;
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

std::vector<Mistake> Verdict::mistakes() const {
  std::vector<Mistake> out;
  if (mistake) out.push_back(*mistake);
  if (also) out.push_back(*also);
  return out;
}

bool Report::passed() const {
  return std::all_of(verdicts.begin(), verdicts.end(), [](const Verdict& v) {
    return !v.required || v.status == Status::Correct || v.status == Status::FollowThrough;
  });
}

CheckingRules read_checking_rules(const Problem& p, const Derivation& key,
                                  const std::optional<std::string>& tolerance) {
  CheckingRules rules;
  rules.required = validate_checking(p, key);
  rules.tolerance.digits = p.decimals;
  if (p.checking.tolerance) rules.tolerance = *p.checking.tolerance;
  if (tolerance) rules.tolerance = parse_tolerance(*tolerance, p.decimals, "--tolerance", "");
  for (const auto& [w, marks] : p.checking.weights) rules.weights[resolve_step_id(w.id, key, p.point.name)] = marks;
  rules.follow_through_credit = p.checking.follow_through_credit;
  rules.repeated_once = p.checking.repeated_once;
  return rules;
}

std::optional<Marker::Mistaken> Marker::make_mistaken(Mistake m, Mistake also) const {
  auto w = try_work({}, m, also, nullptr, rules_.tolerance);
  if (!w) return std::nullopt;
  // Its ranges are found when a step first needs one, and kept: most of a pair's steps never do.
  w->ranges.assign(w->d().quantities().size(), IntervalValue{});
  w->known.assign(w->ranges.size(), 0);
  const Derivation& d = w->d();
  const size_t count = key_.quantities().size();
  Mistaken made{m,
                also,
                std::move(*w),
                std::vector<MaybeQuantity>(count),
                std::vector<MaybeQuantity>(d.quantities().size()),
                std::vector<char>(count, 0),
                std::vector<char>(count, 0),
                {},
                {},
                {},
                {}};
  // A step is affected when it is built with the mistake or reads an affected step.
  std::vector<bool> changed(d.quantities().size(), false);
  for (QuantityId q = 0; q < d.quantities().size(); ++q) {
    const Step* s = d.step_of(q);
    if (!s) continue;
    bool c = s->mistaken;
    for (QuantityId r : d.reads(q)) c = c || changed[r];
    changed[q] = c;
  }
  // What may_explain walks, found once: for each step the steps it reads from which a step
  // built with the mistake can be reached (any other reaches none), …
  made.ref_start.assign(d.quantities().size() + 1, 0);
  for (QuantityId q = 0; q < d.quantities().size(); ++q) {
    made.ref_start[q] = static_cast<QuantityId>(made.refs.size());
    const Step* s = d.step_of(q);
    if (!s) continue;
    for (QuantityId r : d.reads(q)) {
      if (changed[r]) made.refs.push_back(r);
    }
  }
  made.ref_start.back() = static_cast<QuantityId>(made.refs.size());
  for (QuantityId q = 0; q < count; ++q) {
    const auto own = d.find(key_.quantity(q).name);
    if (!own) continue;
    made.from_key[q] = *own;
    made.to_key[*own] = q;
    made.affected[q] = d.step_of(*own) && changed[*own];
    made.changes[q] = made.affected[q] && !within(made.worked.value(*own), key_ranges_[q]);
  }
  // … and for each affected step of the key, the affected steps it is worked from, through
  // any depth, by the key's QuantityId.
  made.above_start.assign(count + 1, 0);
  std::vector<char> seen(d.quantities().size(), 0);
  std::vector<QuantityId> todo;
  for (QuantityId q = 0; q < count; ++q) {
    made.above_start[q] = static_cast<QuantityId>(made.above.size());
    if (!made.affected[q]) continue;
    std::fill(seen.begin(), seen.end(), 0);
    todo.assign(1, *made.from_key[q]);
    while (!todo.empty()) {
      const QuantityId at = todo.back();
      todo.pop_back();
      const Step* s = d.step_of(at);
      if (seen[at] || !s) continue;
      seen[at] = 1;
      const MaybeQuantity k = made.to_key[at];
      if (at != made.from_key[q] && k && made.affected[*k]) made.above.push_back(*k);
      for (QuantityId r : d.reads(at)) todo.push_back(r);
    }
  }
  made.above_start.back() = static_cast<QuantityId>(made.above.size());
  return made;
}

const Marker::Mistaken* Marker::pair(size_t a, size_t b) const {
  const size_t n = mistaken_.size(), at = a * n + b;
  if (pairs_.empty()) pairs_.resize(n * n), pair_tried_.assign(n * n, 0);
  if (!pair_tried_[at]) {
    pair_tried_[at] = 1;
    if (auto made = make_mistaken(mistaken_[a].mistake, mistaken_[b].mistake)) {
      pairs_[at] = std::make_unique<const Mistaken>(std::move(*made));
    }
  }
  return pairs_[at].get();
}

Marker::Marker(Problem problem, const std::optional<std::string>& tolerance)
    : problem_(std::move(problem)), key_(solve(problem_)), rules_(read_checking_rules(problem_, key_, tolerance)) {
  key_natural_ = natural_ranges(key_);
  key_ranges_ = all_ranges(*try_work({}, Mistake::None, Mistake::None, nullptr, rules_.tolerance));
  key_plain_ranges_ = rules_.tolerance.mode == Tolerance::Mode::Rounding
                          ? all_ranges(*try_work({}, Mistake::None, Mistake::None, nullptr, rules_.tolerance, false))
                          : key_ranges_;
  if (key_.scan_plan()) {
    std::map<std::string, IntervalValue> hand;  // the table worked by hand, by id
    if (rules_.tolerance.mode == Tolerance::Mode::Rounding) {
      SolveOptions by_hand;
      by_hand.carry = Carry::Displayed;
      by_hand.decimals = rules_.tolerance.digits;
      const Derivation d = solve(problem_, by_hand);
      if (d.scan_plan()) {
        for_each_table_entry(*d.scan_plan(), [&](const char*, const std::string& id, const Value& v) {
          if (!key_.find(id)) hand.emplace(id, to_interval(v));
        });
      }
    }
    for_each_table_entry(*key_.scan_plan(), [&](const char*, const std::string& id, const Value& v) {
      if (key_.find(id)) return;  // one of the first steps, a step of the derivation
      IntervalValue reach = to_interval(v);
      if (const auto h = hand.find(id); h != hand.end()) join(reach, h->second);
      table_.push_back({id, v, as_accepted(reach, v, rules_.tolerance)});
    });
    std::sort(table_.begin(), table_.end(), [](const TableEntry& a, const TableEntry& b) { return a.id < b.id; });
  }
  inner_wider_.assign(key_.quantities().size(), 0);
  for (QuantityId q = 0; q < key_.quantities().size(); ++q) {
    for (int i = 0; i < key_ranges_[q].size(); ++i) {
      const Interval &a = key_ranges_[q][i], &b = key_plain_ranges_[q][i];
      if (a.lo != b.lo || a.hi != b.hi) inner_wider_[q] = 1;
    }
  }
  // The places an answer marked correct is taken to stand for the key's value rounded at.
  const int key_places = rules_.tolerance.mode == Tolerance::Mode::Rounding ? rules_.tolerance.digits : key_.decimals();
  key_rounded_.reserve(key_.quantities().size());
  for (const Quantity& quantity : key_.quantities()) {
    Value& r = key_rounded_.emplace_back(quantity.value);
    for (int c = 0; c < r.size(); ++c) r[c] = round_to(r[c], key_places);
  }
  required_.assign(key_.quantities().size(), 0);
  for (const auto& id : rules_.required) {
    required_[*key_.find(id)] = 1;
    required_ids_.push_back(*key_.find(id));
  }
  for (Mistake m : all_mistakes()) {
    if (auto made = make_mistaken(m, Mistake::None)) mistaken_.push_back(std::move(*made));
  }
  // A required step that rounding to K places cannot pin: the report says how many places would.
  if (rules_.tolerance.mode == Tolerance::Mode::Rounding) {
    for (const auto& id : rules_.required) {
      const QuantityId q = *key_.find(id);
      if (!too_wide(key_ranges_[q], key_.quantity(q).value)) continue;
      IllConditioned ill{id, key_ranges_[q], std::nullopt};
      for (int places = rules_.tolerance.digits + 1; places <= 10 && !ill.decimals; ++places) {
        Tolerance finer = rules_.tolerance;
        finer.digits = places;
        const auto w = try_work({}, Mistake::None, Mistake::None, nullptr, finer);
        if (!too_wide(range_of(*w, q), key_.quantity(q).value)) ill.decimals = places;
      }
      ill_conditioned_.push_back(ill);
    }
  }
  // A required step where a mistake cannot be told from the right answer, and at how many
  // places it could be: found a rounding at a time, each derivation at each rounding worked
  // once for every step that still needs it (a mesh's many steps share them) and let go
  // before the next.
  for (const QuantityId q : required_ids_) {
    Indistinct in{key_.quantity(q).name, {}, std::nullopt};
    for (const Mistaken& mk : mistaken_) {
      if (!mk.affected[q]) continue;
      if (!same_value(mk.worked.value(*mk.from_key[q]), key_.quantity(q).value) &&
          !tells_apart(key_ranges_[q], mk.worked, q)) {
        in.mistakes.push_back(mk.mistake);
      }
    }
    if (!in.mistakes.empty()) indistinct_.push_back(std::move(in));
  }
  const bool places =
      rules_.tolerance.mode == Tolerance::Mode::Rounding || rules_.tolerance.mode == Tolerance::Mode::Decimals;
  for (int k = rules_.tolerance.digits + 1; places && k <= 10; ++k) {
    Tolerance finer = rules_.tolerance;
    finer.digits = k;
    std::map<Mistake, std::optional<Worked>> at;  // this rounding's derivations, worked when first needed
    const auto worked_at = [&](Mistake m) -> const Worked* {
      auto it = at.find(m);
      if (it == at.end()) it = at.emplace(m, try_work({}, m, Mistake::None, nullptr, finer)).first;
      return it->second ? &*it->second : nullptr;
    };
    bool open = false;
    for (Indistinct& in : indistinct_) {
      if (in.decimals) continue;
      open = true;
      const QuantityId q = *key_.find(in.id);
      const Worked* key_at = worked_at(Mistake::None);
      bool all = key_at != nullptr;
      for (size_t i = 0; all && i < in.mistakes.size(); ++i) {
        const Worked* mk_at = worked_at(in.mistakes[i]);
        all = mk_at && tells_apart(range_of(*key_at, q), *mk_at, q);
      }
      if (all) in.decimals = k;
    }
    if (!open) break;
  }
}

bool Marker::tells_apart(const IntervalValue& accepted, const Worked& mistaken, QuantityId q) const {
  const std::string& id = key_.quantity(q).name;
  const auto own = mistaken.d().find(id);
  const auto named = range(mistaken, id);
  if (!own || !named) return true;
  return !holds_key(*named, q) && !within(mistaken.value(*own), accepted);
}

void warn_indistinct(const Marker& marker, const std::string& file, std::ostream& out, std::set<std::string>* said) {
  for (const Indistinct& in : marker.indistinct()) {
    if (said && !said->insert(indistinct_warning("", marker.rules().tolerance, in)).second) continue;
    out << indistinct_warning(file, marker.rules().tolerance, in) << '\n';
  }
}

std::string indistinct_warning(const std::string& file, const Tolerance& t, const Indistinct& in) {
  std::vector<std::string> which;
  // One mistake with what it is; several by their codes (the README's table says each).
  for (Mistake m : in.mistakes) which.push_back(mistake_code(m));
  if (which.size() == 1) which[0] += fmt::format(" (a student who {})", mistake_summary(in.mistakes[0]));
  std::string listed = which.back();
  if (which.size() > 1) {
    which.pop_back();
    listed = fmt::format("{} or {}", fmt::join(which, ", "), listed);
  }
  std::string out = fmt::format("{}: under {}, {} cannot tell the right answer from {}", file, t.spec(), in.id, listed);
  if (in.decimals) {
    Tolerance finer = t;
    finer.digits = *in.decimals;
    out += fmt::format("; {} tells them apart", finer.spec());
  } else if (t.mode == Tolerance::Mode::Rounding || t.mode == Tolerance::Mode::Decimals) {
    out += "; no number of places up to 10 tells them apart";
  } else {
    out += "; a tighter tolerance may tell them apart";
  }
  return out;
}

std::optional<Marker::Side> Marker::on_shape(const Bound& bound, const Derivation& shape,
                                             const std::vector<MaybeQuantity>* from_key,
                                             const SolveOptions& options) const {
  std::vector<const Value*> at(shape.quantities().size(), nullptr), spread(at.size(), nullptr);
  for (const Answer& a : bound) {
    const MaybeQuantity own = from_key ? (*from_key)[a.q] : a.q;
    if (own) at[*own] = &a.value, spread[*own] = &a.spread;
  }
  auto n = rework(shape, at, options.carry.value_or(shape.carry()), options.decimals.value_or(shape.decimals()),
                  std::move(spread));
  if (!n) return std::nullopt;
  Side s;
  s.d = &shape;
  s.n = std::move(*n);
  return s;
}

Marker::Side Marker::side(const Bound& bound, const Derivation* shape, const std::vector<MaybeQuantity>* from_key,
                          const SolveOptions& options) const {
  const bool natural = options.mistake == Mistake::None && options.also == Mistake::None;
  if (shape) {
    if (auto s = on_shape(bound, *shape, from_key, options)) {
      if (natural) s->natural = &key_natural_;  // a shape without a mistake is the key's
      return std::move(*s);
    }
  }
  // A choice went the other way (a light now behind the surface), or no shape: the shape an
  // earlier student's numbers were solved into, when these make the same choices, else solve.
  for (const Resolved& r : resolved_) {
    if (r.mistake != options.mistake || r.also != options.also || r.carry != options.carry ||
        r.decimals != options.decimals) {
      continue;
    }
    if (auto s = on_shape(bound, *r.d, &r.from_key, options)) {
      s->natural = r.natural.get();
      return std::move(*s);
    }
  }
  std::map<std::string, Value> named;
  for (const Answer& a : bound) named.emplace(key_.quantity(a.q).name, a.value);
  SolveOptions o = options;
  o.bound = &named;
  auto solved = std::make_unique<const Derivation>(solve(problem_, o));
  std::unique_ptr<const Ranges> own_natural;
  if (natural) own_natural = std::make_unique<const Ranges>(natural_ranges(*solved));
  Side s;
  s.d = solved.get();
  s.n = numbers_of(*solved);
  if (!bound.empty()) s.n.spread.assign(solved->quantities().size(), nullptr);
  for (const Answer& a : bound) {  // what each answer stands for, by the solved derivation's QuantityId
    if (const auto own = solved->find(key_.quantity(a.q).name)) s.n.spread[*own] = &a.spread;
  }
  s.natural = own_natural.get();
  if (!bound.empty() && resolved_.size() < kResolvedKept) {  // kept for the students after
    Resolved r{options.mistake,       options.also,      options.carry,
               options.decimals,      std::move(solved), std::vector<MaybeQuantity>(key_.quantities().size()),
               std::move(own_natural)};
    for (QuantityId q = 0; q < key_.quantities().size(); ++q) r.from_key[q] = r.d->find(key_.quantity(q).name);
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
// follows through, or of one a mistake explains) spans both.
std::optional<Marker::Worked> Marker::try_work(const Bound& bound, Mistake m, Mistake also, const Mistaken* shape,
                                               const Tolerance& tolerance, bool inner) const {
  Worked w;
  w.mistake = m;
  w.also = also;
  w.tolerance = tolerance;
  w.inner = inner;
  const bool none = m == Mistake::None;
  // The key itself (no student's numbers bound in) keeps its own values: at 0 places with
  // carry: displayed a "cosine" of rounded vectors can be 2, and the key's I_P lie above
  // what the light allows; a student who works as the problem says must still be right.
  w.keep_values = none && bound.empty();
  w.cut = none && bound.empty();
  SolveOptions options;
  options.mistake = m;
  options.also = also;
  const Derivation* d = none ? &key_ : shape ? &shape->worked.d() : nullptr;
  const std::vector<MaybeQuantity>* from_key = none || !shape ? nullptr : &shape->from_key;
  try {
    w.main = side(bound, d, from_key, options);
  } catch (const InputError&) {
    return std::nullopt;
  }
  if (tolerance.mode == Tolerance::Mode::Rounding) {
    w.by_hand = options;
    w.by_hand.carry = Carry::Displayed;
    w.by_hand.decimals = tolerance.digits;
    w.bound = &bound, w.shape = d, w.from_key = from_key;
    if (bound.empty()) hand_of(w), w.bound = nullptr;  // the key's, or a mistake's on it: every range needs it
  }
  return w;
}

const Marker::Side* Marker::hand_of(const Worked& w) const {
  if (!w.hand) {
    try {
      w.hand = side(*w.bound, w.shape, w.from_key, w.by_hand);
    } catch (const InputError&) {
      w.hand.emplace();  // the rounded numbers make a step impossible: only the exact chain counts
    }
  }
  return *w.hand ? &**w.hand : nullptr;
}

IntervalValue Marker::range_of(const Worked& w, QuantityId q) const {
  const Side& main = w.main;
  const Tolerance& t = w.tolerance;
  // Rounding inside a formula is reached from the exact chain only: on top of the hand's
  // rounded numbers it would reach slips (check/tolerance.h).
  const auto one = [&](const Side& s, QuantityId at, bool cut, bool keep, bool inner) {
    return accepted_range(*s.d, s.n, at, t, cut && s.natural ? &(*s.natural)[at] : nullptr, keep, inner);
  };
  const auto both = [&](bool cut) {
    IntervalValue r = one(main, q, cut, w.keep_values, w.inner);
    const Step* s = main.d->step_of(q);
    if (t.mode != Tolerance::Mode::Rounding || !s) return r;
    if (!w.hand) {  // a step whose inputs are all data or the student's has the hand's range
      const auto data_or_theirs = [&](QuantityId in) { return main.d->quantity(in).given || main.n.bound[in]; };
      if (reads_only(main.d->pool(), s->formula, data_or_theirs)) return r;
    }
    const Side* by_hand = hand_of(w);
    if (!by_hand) return r;
    const Side& hand = *by_hand;
    const auto h = hand.d == main.d ? std::optional(q) : hand.d->find(main.d->quantity(q).name);
    if (h) join(r, one(hand, *h, cut, false, false));
    return r;
  };
  IntervalValue r = both(w.cut);
  // What follows from a student's numbers is not cut to what the problem allows, unless it
  // would be unbounded (a division by a length that rounding can take to 0).
  if (!w.cut && w.mistake == Mistake::None) {
    for (int i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].lo) || !std::isfinite(r[i].hi)) return both(true);
    }
  }
  return r;
}

std::optional<IntervalValue> Marker::range(const Worked& w, const std::string& id) const {
  const auto q = w.d().find(id);
  if (!q) return std::nullopt;
  if (!w.ranges.empty()) {
    if (!w.known[*q]) w.ranges[*q] = range_of(w, *q), w.known[*q] = 1;
    return w.ranges[*q];
  }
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

std::string Marker::mistake_message(const Worked& w, const std::string& id, bool hints) const {
  const QuantityId wrong = *w.d().find(id);
  const Value& right = key_.quantity(*key_.find(id)).value;
  const std::string& symbol = key_.quantity(*key_.find(id)).symbol;
  // A hint: the mistake in words and what it gives at the problem's places, nothing of the
  // key's (the explanation's numbers, the places at which the two differ, the range, are).
  if (hints) {
    const std::string worked = "Worked that way, " + math(symbol + " = " + key_.display(w.value(wrong))) + ".";
    if (w.also == Mistake::None) return "You seem to have " + mistake_summary(w.mistake) + ". " + worked;
    return fmt::format("You seem to have made two mistakes together: you {}, and you {}. {}",
                       mistake_summary(w.mistake), mistake_summary(w.also), worked);
  }
  // At the problem's places, or more where the two would print alike (never "3.42; … is 3.42"),
  // up to 12 (a value the same to 12 places prints at the problem's).
  int places = key_.decimals();
  while (places <= 12 && key_.display(w.value(wrong), places) == key_.display(right, places)) ++places;
  if (places > 12) places = key_.decimals();
  const std::string worked = fmt::format("Worked that way, {}{}; the right value is {}.",
                                         math(symbol + " = " + key_.display(w.value(wrong), places)),
                                         mistake_reach(w, id, w.value(wrong)), as_math(key_, right, places));
  if (w.also == Mistake::None) return explain_mistake(w.mistake, key_, w.d(), wrong, &w.main.n.carried) + " " + worked;
  return fmt::format("You made two mistakes together: you {}, and you {}. {}", mistake_summary(w.mistake),
                     mistake_summary(w.also), worked);
}

// ", and rounding every intermediate value to 2 decimal places can give anything in [7.13,
// 7.33]": the range within which the mistake is named, when it reaches further from the value
// worked than a unit of the place before the problem's last (0.1 at 2 places: rounding at the
// tolerance's places often moves a value by a few units of the last, rarely by more). A value
// the mistake is named for lies in that range, so the message never quotes only a number far
// from the student's (7.33 named by swapped weights worked as 7.136, the hand's rounding of
// (R·V)^6 reaching 7.33). The message depends on the mistake alone, not on the student's
// number, so that a quiz's feedback for the whole range (moodle_bank.cpp) is the same message.
std::string Marker::mistake_reach(const Worked& w, const std::string& id, const Value& value) const {
  const std::optional<IntervalValue> r = range(w, id);
  if (!r) return "";
  const double far = std::pow(10.0, 1 - key_.decimals());
  bool reaches = false;
  for (int c = 0; c < r->size(); ++c) {
    if (!std::isfinite((*r)[c].lo) || !std::isfinite((*r)[c].hi)) return "";
    reaches = reaches || value[c] - (*r)[c].lo > far || (*r)[c].hi - value[c] > far;
  }
  if (!reaches) return "";
  const std::string in = math(report_parts::range_latex(*r, report_parts::range_decimals(*r, key_.decimals())));
  if (w.tolerance.mode == Tolerance::Mode::Rounding) {
    return fmt::format(", and rounding every intermediate value to {} decimal place{} can give anything in {}",
                       w.tolerance.digits, w.tolerance.digits == 1 ? "" : "s", in);
  }
  return ", and within the tolerance anything in " + in;
}

std::vector<Marker::MistakenValue> Marker::mistaken_values(const std::string& id) const {
  std::vector<MistakenValue> out;
  const auto q = key_.find(id);
  if (!q) return out;
  for (const Mistaken& mk : mistaken_) {
    if (!mk.affected[*q]) continue;
    const auto named = range(mk.worked, id);
    if (!named || holds_key(*named, *q)) continue;  // never named: it cannot be told from the key
    out.push_back({mk.mistake, mk.worked.value(*mk.worked.d().find(id)), *named, mistake_message(mk.worked, id)});
  }
  return out;
}

bool Marker::may_explain(const Mistaken& mk, QuantityId q, const std::vector<const Value*>& answer, bool& key_numbers,
                         std::vector<char>& seen, std::vector<QuantityId>& todo) const {
  if (!mk.affected[q]) return false;
  const Derivation& d = mk.worked.d();
  const QuantityId start = *mk.from_key[q];
  const auto handed = [&](QuantityId own) { return mk.to_key[own] && answer[*mk.to_key[own]]; };
  // Through the steps q reads that were not handed in: does a rewrite act there? (Only the
  // steps from which one built with the mistake can be reached are walked.)
  bool acts = d.step_of(start)->mistaken;
  todo.clear();
  for (QuantityId i = mk.ref_start[start]; i < mk.ref_start[start + 1] && !acts; ++i) {
    if (!handed(mk.refs[i])) todo.push_back(mk.refs[i]);
  }
  if (!todo.empty()) seen.assign(d.quantities().size(), 0);
  while (!todo.empty() && !acts) {
    const QuantityId at = todo.back();
    todo.pop_back();
    if (seen[at]) continue;
    seen[at] = 1;
    acts = d.step_of(at)->mistaken;
    for (QuantityId i = mk.ref_start[at]; i < mk.ref_start[at + 1]; ++i) {
      if (!handed(mk.refs[i])) todo.push_back(mk.refs[i]);
    }
  }
  if (!acts) return false;
  // Every affected step q is worked from, through any depth: one handed in means the
  // student's q came from their own number there (so not from the key's with the mistake),
  // and if the mistake changes it and they got it right, the mistake did not happen.
  key_numbers = true;
  for (QuantityId i = mk.above_start[q]; i < mk.above_start[q + 1]; ++i) {
    const QuantityId k = mk.above[i];
    if (!answer[k]) continue;
    key_numbers = false;
    if (mk.changes[k] && within(*answer[k], key_ranges_[k])) return false;
  }
  return true;
}

Submission Marker::load(const std::string& path) const { return load_submission(path, key_, problem_.point.name); }

namespace {

const char* const kChannels[] = {"red", "green", "blue"};

// " The blue channel is off, by −0.063.": which channels of a colour lie outside their
// accepted range, and by how much the student's differ from the key's.
std::string channels_off(const Derivation& key, const Value& given, const Value& expected, const IntervalValue& r,
                         bool hints) {
  if (given.kind != ValueKind::Colour) return "";
  std::vector<std::string> names, by;
  for (int i = 0; i < 3; ++i) {
    if (r[i].contains(given[i])) continue;
    names.push_back(kChannels[i]);
    int places = key.decimals();
    const double diff = given[i] - expected[i];
    while (places < 10 && round_to(diff, places) == 0) ++places;
    by.push_back(format_fixed(diff, places));
  }
  if (names.empty()) return "";
  if (hints)
    return fmt::format(" The {} channel{} {} off.", and_list(names), names.size() == 1 ? "" : "s",
                       names.size() == 1 ? "is" : "are");
  return fmt::format(" The {} channel{} {} off, by {}.", and_list(names), names.size() == 1 ? "" : "s",
                     names.size() == 1 ? "is" : "are", and_list(by));
}

}  // namespace

// What marking one submission keeps from step to step: the student's answers by the key's
// QuantityId, the derivations worked on them (found when first needed), and which mistakes
// were named for this student and where each lost its marks.
struct Marker::Marking {
  const Submission& sub;
  bool words;
  bool hints;                        // Detail::Hints: words that give no value of the key
  Bound all;                         // in derivation order
  std::vector<const Value*> answer;  // by the key's QuantityId
  std::vector<char> correct;  // by the key's QuantityId: an answer marked correct (they are marked in derivation order)
  bool spread = false;        // each answer's spread found (spread_answers)
  std::optional<std::optional<Worked>> theirs;                        // the key's trees on all of them
  std::vector<std::optional<std::optional<Worked>>> theirs_mistaken;  // each mistake's, sized when first needed
  std::vector<char> named;                                            // by mistaken_ index, sized when first named
  std::vector<const std::string*> penalised;                          // the required step each lost marks at
  std::vector<char> seen;                                             // may_explain's, kept from step to step
  std::vector<QuantityId> todo;
};

const Marker::Worked* Marker::from_all(Marking& m) const {
  if (!m.theirs) m.theirs = try_work(m.all, Mistake::None, Mistake::None, nullptr, rules_.tolerance);
  return *m.theirs ? &**m.theirs : nullptr;
}

const Marker::Worked* Marker::with_mistake(Marking& m, size_t k) const {
  if (m.theirs_mistaken.empty()) m.theirs_mistaken.resize(mistaken_.size());
  auto& w = m.theirs_mistaken[k];
  if (!w) w = try_work(m.all, mistaken_[k].mistake, mistaken_[k].also, &mistaken_[k], rules_.tolerance);
  return *w ? &**w : nullptr;
}

Marker::Bound Marker::before(const Bound& all, QuantityId q) const {
  Bound earlier;
  const size_t at = key_.index(*key_.step_of(q));
  for (const Answer& a : all) {
    if (key_.index(*key_.step_of(a.q)) < at) earlier.push_back(a);
  }
  return earlier;
}

// The mistakes that may explain a step's value: each that acts on this step, made on the
// key's or on the student's numbers, whose range holds the value. One already named for this
// student comes first, then the closest; a tie (within rounding noise) goes to the one first
// in the table, and to the one made on the key's numbers.
const Marker::Worked* Marker::name_mistake(Marking& m, QuantityId q, const std::string& id, const Value& given) const {
  double best = INFINITY;
  bool best_named = false;
  const Worked* best_worked = nullptr;
  const auto was_named = [&m](size_t k) { return !m.named.empty() && m.named[k]; };
  const auto consider = [&](const Mistaken& mk, const size_t* own_index, bool named, bool key_numbers) {
    const Worked* own = own_index ? with_mistake(m, *own_index) : nullptr;
    for (const Worked* w : {key_numbers ? &mk.worked : nullptr, own}) {
      const auto r = w ? range(*w, id) : std::nullopt;
      // Never a mistake whose range holds the key's own value: it cannot be told from the key.
      if (!r || !within(given, *r) || holds_key(*r, q)) continue;
      const double off = offset(given, w->value(*w->d().find(id)), *r);
      if ((named && !best_named) || (named == best_named && closer_mistake(off, best))) {
        best = off, best_named = named, best_worked = w;
      }
    }
  };
  // Whether mistaken_[k] may explain the step (may_explain), found once: 0 no, 1 yes on the
  // student's numbers, 2 yes on the key's numbers too. On the stack for the table as it is.
  char on_stack[32];
  std::vector<char> on_heap;
  char* const explains =
      mistaken_.size() <= sizeof on_stack ? on_stack : (on_heap.resize(mistaken_.size()), on_heap.data());
  for (size_t k = 0; k < mistaken_.size(); ++k) {
    bool key_numbers = false;
    explains[k] = 0;
    if (mistaken_[k].affected[q] && may_explain(mistaken_[k], q, m.answer, key_numbers, m.seen, m.todo)) {
      explains[k] = key_numbers ? 2 : 1;
    }
  }
  // A mistake already named for this student wins over one that is not, however close, so
  // those are tried first, in the table's order; when one of them explains the value, no
  // other is worked out on the student's numbers.
  for (const bool named : {true, false}) {
    for (size_t k = 0; k < mistaken_.size(); ++k) {
      if (explains[k] && was_named(k) == named) consider(mistaken_[k], &k, named, explains[k] == 2);
    }
    if (best_worked) return best_worked;
  }
  // Two mistakes at once, when no one explains it: each pair of those that act on the step
  // and, made on the key's numbers, change its value; made on the key's numbers only (so
  // where nothing handed in that the step is worked from is one they change), which keeps
  // the search to ranges found once per Marker.
  std::vector<size_t> acting;
  for (size_t k = 0; k < mistaken_.size(); ++k) {
    if (mistaken_[k].changes[q] && explains[k]) acting.push_back(k);
  }
  for (size_t a = 0; a < acting.size(); ++a) {
    for (size_t b = a + 1; b < acting.size(); ++b) {
      const Mistaken* mk = pair(acting[a], acting[b]);
      bool key_numbers = false;
      if (mk && mk->affected[q] && may_explain(*mk, q, m.answer, key_numbers, m.seen, m.todo)) {
        consider(*mk, nullptr, was_named(acting[a]) && was_named(acting[b]), key_numbers);
      }
    }
  }
  return best_worked;
}

// Under repeated_mistake "once", a mistake costs the first required step it is named at; a
// later step that repeats only mistakes already penalised gets follow-through credit.
void Marker::charge(Marking& m, const std::string& id, Verdict& v) const {
  const auto index_of = [this](Mistake mistake) {
    size_t k = 0;
    while (k < mistaken_.size() && mistaken_[k].mistake != mistake) ++k;
    return k;
  };
  if (m.named.empty()) m.named.assign(mistaken_.size(), 0), m.penalised.assign(mistaken_.size(), nullptr);
  const std::string* at = nullptr;
  bool all_penalised = rules_.repeated_once;
  Mistake made[2] = {*v.mistake, v.also.value_or(Mistake::None)};
  const size_t count = v.also ? 2 : 1;
  for (size_t j = 0; j < count; ++j) {
    const size_t k = index_of(made[j]);
    m.named[k] = 1;
    all_penalised = all_penalised && m.penalised[k];
    if (m.penalised[k] && !at) at = m.penalised[k];
  }
  if (all_penalised) {
    v.status = Status::FollowThrough;
    v.repeats = *at;
  } else if (v.required) {
    for (size_t j = 0; j < count; ++j) {
      const size_t k = index_of(made[j]);
      if (!m.penalised[k]) m.penalised[k] = &id;
    }
  }
}

// What a student whose step was not explained, or was explained by a mistake, is told.
std::string Marker::incorrect_message(const Verdict& v, QuantityId q, const Worked* named, const Worked* from_theirs,
                                      bool hints) const {
  const std::string& id = v.id;
  if (named) {
    std::string message = mistake_message(*named, id, hints);
    if (v.repeats.empty()) return message;
    const StepId& there = key_.quantity(*key_.find(v.repeats)).id;
    const bool same_technique = there.technique == key_.quantity(q).id.technique;
    // Not penalised again only where follow-through earns the step's whole marks.
    return fmt::format("The same mistake as at {}{}, which lost its marks there; {}. ",
                       math(key_.quantity(*key_.find(v.repeats)).symbol),
                       same_technique ? "" : std::string(" of ") + technique_name(there.technique),
                       rules_.follow_through_credit >= 1 ? "it is not penalised again"
                       : rules_.follow_through_credit > 0
                           ? "here it earns follow-through credit"
                           : "follow-through earns no marks, so it loses its marks here too") +
           message;
  }
  const auto own = from_theirs ? from_theirs->d().find(id) : std::nullopt;
  const bool had_earlier =
      own && from_theirs->d().step_of(*own) && !worked_from(from_theirs->d(), from_theirs->main.n, *own).empty();
  const std::string either = had_earlier ? ", and it does not follow from your earlier answers either" : "";
  if (hints) {                        // which quantities to look at, not the value
    std::vector<std::string> inputs;  // the earlier steps it reads (the problem's data aside)
    bool data = false;
    for (const QuantityId r : key_.reads(q)) {
      if (key_.step_of(r))
        inputs.push_back(math(key_.quantity(r).symbol));
      else
        data = true;
    }
    const std::string look =
        inputs.empty() ? " It is worked from the problem's data alone: check the numbers you put in."
                       : fmt::format(" It is worked from {}{}: check {} first, then how the step puts them together.",
                                     and_list(inputs), data ? ", with the problem's data" : "",
                                     inputs.size() == 1 ? "that" : "those");
    return "Not right" + either + "." + look + channels_off(key_, *v.given, *v.expected, *v.accepted, true);
  }
  return fmt::format("Expected {}{}.", equals(key_, id, *v.expected), either) +
         channels_off(key_, *v.given, *v.expected, *v.accepted, false);
}

// Answer i is marked correct. What it stands for then takes in the key's own value, exact and
// rounded, as well as every number that rounds to it: a step worked from it follows from
// whatever the key's would give, so that handing it in never takes credit away.
void Marker::right_as_written(Marking& m, size_t i) const {
  m.correct[m.all[i].q] = 1;
  if (m.spread) take_in_key(m.all[i]);
}

// An answer marked correct stands for the key's value, exact or rounded, too.
void Marker::take_in_key(Answer& a) const {
  const Value &key = key_.quantity(a.q).value, &rounded = key_rounded_[a.q];
  for (int c = 0; c < a.spread.size(); ++c) {
    a.spread[c] = std::max({a.spread[c], std::fabs(a.value[c] - key[c]), std::fabs(a.value[c] - rounded[c])});
  }
}

// What each answer stands for (Answer::spread), found when a step first needs more than the
// key's range: every number that rounds to it at the places typed (where the reader kept the
// text; else at least the problem's places), and for those marked correct so far the key's.
void Marker::spread_answers(Marking& m) const {
  if (m.spread) return;
  m.spread = true;
  for (size_t i = 0; i < m.all.size(); ++i) {
    Answer& a = m.all[i];
    const std::string& id = m.sub.answers[i].first;
    const Typed* typed =
        i < m.sub.typed.size() && m.sub.typed[i].id == id ? &m.sub.typed[i] : typed_of(m.sub.typed, id);
    for (int c = 0; c < a.value.size(); ++c) {
      const int places = typed ? typed->places[static_cast<size_t>(c)]
                               : std::max(decimals_written(format_given(a.value[c])), key_.decimals());
      a.spread[c] = half_unit(places);
    }
    if (m.correct[a.q]) take_in_key(a);
  }
}

// One step handed in: correct, else follow-through from the student's own earlier numbers,
// else incorrect, with the mistake that explains it when one does.
void Marker::mark_answer(Marking& m, size_t i, Verdict& v) const {
  const std::string& id = m.sub.answers[i].first;
  const Value& given = m.sub.answers[i].second;
  const QuantityId q = m.all[i].q;
  v.id = id;
  v.given = given;
  v.expected = key_.quantity(q).value;
  v.accepted = key_ranges_[q];
  v.required = required_[q];
  if (within(given, key_ranges_[q])) {
    v.status = Status::Correct;
    right_as_written(m, i);
    if (m.words) {
      v.message = !inner_wider_[q] || within(given, key_plain_ranges_[q])
                      ? "Correct."
                      : "Correct, reached by rounding inside the formula: each term written rounded to " +
                            std::to_string(rules_.tolerance.digits) + " places.";
    }
    return;
  }
  Bound earlier;  // outlives fallback, which refers to it
  std::optional<Worked> fallback;
  spread_answers(m);
  const Worked* from_theirs = from_all(m);
  // If their numbers make some step impossible, each step is worked from the answers before it alone.
  if (!from_theirs && (earlier = before(m.all, q),
                       fallback = try_work(earlier, Mistake::None, Mistake::None, nullptr, rules_.tolerance))) {
    from_theirs = &*fallback;
  }
  // What follows from the student's own earlier answers: follow-through when one of them was
  // not right, and correct when all were (their rounding of right numbers, carried on). From
  // nothing handed in, nothing follows but the key.
  const auto follows = from_theirs ? range(*from_theirs, id) : std::nullopt;
  const std::vector<QuantityId> used =
      follows && within(given, *follows)
          ? worked_from(from_theirs->d(), from_theirs->main.n, *from_theirs->d().find(id))
          : std::vector<QuantityId>();
  if (!used.empty()) {
    const Worked& w = *from_theirs;
    const QuantityId own = *w.d().find(id);
    bool all_correct = true;
    for (QuantityId u : used) all_correct = all_correct && m.correct[*key_.find(w.d().quantity(u).name)];
    v.status = all_correct ? Status::Correct : Status::FollowThrough;
    if (all_correct) right_as_written(m, i);
    if (m.words) {
      std::vector<std::string> shown;
      for (QuantityId u : used) {
        const std::string& name = w.d().quantity(u).name;
        v.used.push_back(name);
        shown.push_back(equals(key_, name, *m.answer[*key_.find(name)]));
      }
      v.message =
          all_correct
              ? fmt::format("Correct: it follows from your {}, {} right as you wrote {}{}.", and_list(shown),
                            used.size() == 1 ? "which is" : "all", used.size() == 1 ? "it" : "them",
                            m.hints ? "" : " (worked unrounded, the key gives " + as_math(key_, *v.expected) + ")")
          : m.hints ? fmt::format("It follows correctly from your {}, which {} {}: look at {} first.", and_list(shown),
                                  used.size() == 1 ? "gives" : "give", equals(key_, id, w.value(own)),
                                  used.size() == 1 ? "that" : "those")
                    : fmt::format("Not the key's {}, but it follows correctly from your {}, which {} {}.",
                                  as_math(key_, *v.expected), and_list(shown), used.size() == 1 ? "gives" : "give",
                                  equals(key_, id, w.value(own)));
    }
    return;
  }
  v.status = Status::Incorrect;
  const Worked* named = name_mistake(m, q, id, given);
  if (named) {
    v.mistake = named->mistake;
    if (named->also != Mistake::None) v.also = named->also;
    charge(m, id, v);
  }
  if (m.words) v.message = incorrect_message(v, q, named, from_theirs, m.hints);
}

// A row of the scan-line table: right or wrong against the table alone. Nothing when the
// id is no entry of the table.
bool Marker::mark_table_entry(const Submission& sub, const std::pair<std::string, nlohmann::json>& entry, bool words,
                              bool hints, Report& report) const {
  const auto row = std::lower_bound(table_.begin(), table_.end(), entry.first,
                                    [](const TableEntry& e, const std::string& id) { return e.id < id; });
  if (row == table_.end() || row->id != entry.first) return false;
  Verdict& v = report.verdicts.emplace_back();
  v.id = entry.first;
  v.given = parse_answer(row->value.kind, entry.second, sub.file, entry.first);
  v.expected = row->value;
  v.accepted = row->accepted;
  v.status = within(*v.given, row->accepted) ? Status::Correct : Status::Incorrect;
  if (words) {
    v.message = v.status == Status::Correct ? "Correct."
                : hints ? "Not right: work this entry of the scan-line table again from the one before it." +
                              channels_off(key_, *v.given, row->value, row->accepted, true)
                        : fmt::format("Expected {} in the scan-line table.", math(key_.display(row->value))) +
                              channels_off(key_, *v.given, row->value, row->accepted, false);
  }
  return true;
}

const Marker::TableEntry* Marker::table_entry(const std::string& id) const {
  const auto row = std::lower_bound(table_.begin(), table_.end(), id,
                                    [](const TableEntry& e, const std::string& x) { return e.id < x; });
  return row == table_.end() || row->id != id ? nullptr : &*row;
}

std::optional<ValueKind> Marker::table_entry_kind(const std::string& id) const {
  const TableEntry* row = table_entry(id);
  return row ? std::optional(row->value.kind) : std::nullopt;
}

void Marker::mark_bad_cells(const Submission& sub, bool words, Report& report) const {
  const size_t first = report.verdicts.size();
  for (const BadCell& bad : sub.bad) {
    // A vector's or colour's second bad cell: its step already has its verdict.
    if (std::any_of(report.verdicts.begin() + static_cast<std::ptrdiff_t>(first), report.verdicts.end(),
                    [&](const Verdict& v) { return v.id == bad.id; })) {
      continue;
    }
    Verdict& v = report.verdicts.emplace_back();
    v.id = bad.id;
    v.status = Status::Incorrect;
    v.given_raw = bad.written;
    if (const Step* step = key_.find_step(bad.id)) {
      const QuantityId q = step->quantity;
      v.expected = key_.quantity(q).value;
      v.accepted = key_ranges_[q];
      v.required = required_[q];
    } else if (const TableEntry* row = table_entry(bad.id)) {
      v.expected = row->value;
      v.accepted = row->accepted;
    }
    if (words) {
      v.message = bad.why + ".";
      if (v.message[0] >= 'a' && v.message[0] <= 'z') v.message[0] = static_cast<char>(v.message[0] - 'a' + 'A');
    }
  }
  report.bad = sub.bad;
}

void Marker::add_as_typed(const Submission& sub, bool words, Report& report) const {
  report.student_name = sub.name;
  for (size_t i = 0; words && i < sub.read_as.size(); ++i) {  // how a number was read, before its verdict
    for (Verdict& v : report.verdicts) {
      if (v.id == sub.read_as[i].first) v.message = sub.read_as[i].second + " " + v.message;
    }
  }
  if (report.student_name.empty() && problem_.variant && !sub.student.empty() &&
      problem_.variant->student == sub.student)
    report.student_name = problem_.variant->name;
  if (!words || sub.typed.empty()) return;
  for (Verdict& v : report.verdicts) {
    if (!v.given) continue;
    if (const Typed* typed = typed_of(sub.typed, v.id)) {
      v.typed.clear();
      for (int c = 0; c < v.given->size(); ++c) v.typed.push_back(typed->text(*v.given, c));
    }
  }
}

Report Marker::mark(const Submission& sub, Detail detail) const {
  Marking m{sub,
            detail != Detail::Gradebook,
            detail == Detail::Hints,
            {},
            std::vector<const Value*>(key_.quantities().size(), nullptr),
            std::vector<char>(key_.quantities().size(), 0),
            {},
            {},
            {},
            {},
            {},
            {},
            {}};
  Report report;
  report.file = sub.file;
  report.student = sub.student;
  report.verdicts.reserve(sub.answers.size() + rules_.required.size() + sub.unknown.size());
  m.all.reserve(sub.answers.size());
  // The answers are in derivation order: each found by walking on from the last, by name,
  // which costs less than hashing its id (else, as for a submission made by hand, by id).
  const std::vector<Step>& steps = key_.steps();
  size_t next = 0;
  for (const auto& [id, v] : sub.answers) {
    while (next < steps.size() && key_.name(steps[next]) != id) ++next;
    m.all.push_back({next < steps.size() ? steps[next].quantity : *key_.find(id), v, v});  // spread: spread_answers
    if (next == steps.size()) next = 0;
  }
  for (const Answer& a : m.all) m.answer[a.q] = &a.value;

  for (size_t i = 0; i < sub.answers.size(); ++i) mark_answer(m, i, report.verdicts.emplace_back());

  std::vector<const std::pair<std::string, nlohmann::json>*> unknown;
  for (const auto& entry : sub.unknown) {
    if (!mark_table_entry(sub, entry, m.words, m.hints, report)) unknown.push_back(&entry);
  }
  mark_bad_cells(sub, m.words, report);

  for (size_t r = 0; r < rules_.required.size(); ++r) {
    const QuantityId q = required_ids_[r];
    if (m.answer[q] ||
        std::any_of(sub.bad.begin(), sub.bad.end(), [&](const BadCell& b) { return b.id == rules_.required[r]; })) {
      continue;  // handed in, or a cell that holds no number (incorrect, above)
    }
    Verdict& v = report.verdicts.emplace_back();
    v.id = rules_.required[r];
    v.status = Status::Missing;
    v.expected = key_.quantity(q).value;
    v.accepted = key_ranges_[q];
    v.required = true;
    if (m.words) v.message = "Not handed in.";
  }

  const std::vector<std::string> ids = unknown.empty() || !m.words ? std::vector<std::string>() : step_ids(key_);
  for (const auto* entry : unknown) {
    const auto& [written, value] = *entry;
    Verdict& v = report.verdicts.emplace_back();
    v.id = written;
    v.status = Status::UnknownStep;
    v.given_raw = value;
    v.required = std::find(rules_.required.begin(), rules_.required.end(), v.id) != rules_.required.end();
    if (m.words && key_.find(written)) {
      v.message = fmt::format("{} is data of the problem, not a step; it is not marked.", quote(written));
    } else if (m.words) {
      v.message = fmt::format("There is no step {} in this derivation{}; it is not marked.", quote(written),
                              did_you_mean(written, ids));
    }
  }

  for (auto& v : report.verdicts) {
    if (!v.required) continue;
    v.marks = rules_.marks(v.id);
    if (v.status == Status::Correct)
      v.credit = v.marks;
    else if (v.status == Status::FollowThrough)
      v.credit = v.marks * rules_.follow_through_credit;
    report.score += v.credit;
    report.max += v.marks;
    // The message says what the step earns when that is neither nothing nor all its marks.
    if (m.words && v.credit > 0 && v.credit < v.marks) {
      v.message += fmt::format(" This step earns {} of its {} mark{}.", report_parts::score_text(v.credit),
                               report_parts::score_text(v.marks), v.marks == 1 ? "" : "s");
    }
  }
  add_as_typed(sub, m.words, report);
  if (m.hints) {  // what the key gives is not the student's to see yet
    report.hints = true;
    for (Verdict& v : report.verdicts) v.expected.reset(), v.accepted.reset();
  }
  return report;
}

}  // namespace shadestep
