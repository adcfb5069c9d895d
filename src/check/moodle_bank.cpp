#include "check/moodle_bank.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "problem/json_reader.h"

namespace shadestep {

namespace {

// The smallest whole k (up to 3000) for which each weight × k / components is whole.
double marks_scale(const std::vector<std::pair<double, int>>& parts) {
  for (int k = 1; k <= 3000; ++k) {
    bool whole = true;
    for (const auto& [w, n] : parts) {
      const double m = w * k / n;
      whole = whole && std::fabs(m - std::round(m)) < 1e-6;
    }
    if (whole) return k;
  }
  return 3000;
}

// What the checker says of a number x handed in alone as component k of a step: right
// (kRight), a mistake (its index in `mistaken`), or nothing it can name (kNobody). The
// checker's rule (Marker::name_mistake for a step handed in alone): the accepted range
// first, then each mistake whose range holds x, in the table's order, the closest winning
// unless a later one is no closer by more than a tie. A vector's component is judged alone,
// as Moodle judges its box.
constexpr int kRight = -2, kNobody = -1;

int named_for(const Interval& accepted, const std::vector<Marker::MistakenValue>& mistaken, int k, double x) {
  if (accepted.contains(x)) return kRight;
  double best = INFINITY;
  int owner = kNobody;
  for (size_t m = 0; m < mistaken.size(); ++m) {
    const Interval& r = mistaken[m].named[k];
    if (!r.contains(x)) continue;
    const double off = mistake_offset(x, mistaken[m].value[k], r);
    if (closer_mistake(off, best)) best = off, owner = static_cast<int>(m);
  }
  return owner;
}

// Every number where what the checker says may change: the ends of the ranges, the
// mistakes' values, and where one mistake's offset crosses another's less a tie (each offset
// is linear between and beyond the two values, so each crossing is found on the three
// pieces). Within ±kMaxMagnitude, the most a spreadsheet of answers or a problem file takes:
// Moodle is given no answer beyond it (where a JSON answers file may still be told a
// mistake, for numbers no intensity comes near).
std::vector<double> cut_points(const Interval& accepted, const std::vector<Marker::MistakenValue>& mistaken, int k) {
  std::vector<double> cuts{accepted.lo, accepted.hi, -kMaxMagnitude, kMaxMagnitude};
  for (const auto& m : mistaken) {
    cuts.insert(cuts.end(), {m.named[k].lo, m.named[k].hi, m.value[k]});
  }
  for (size_t i = 0; i < mistaken.size(); ++i) {
    for (size_t j = i + 1; j < mistaken.size(); ++j) {
      const auto& a = mistaken[i];
      const auto& b = mistaken[j];
      const double va = a.value[k], vb = b.value[k];
      const double lo = std::min(va, vb), hi = std::max(va, vb), span = std::max(hi - lo, 1.0);
      for (const double tie : {kMistakeTie, -kMistakeTie}) {
        const auto f = [&](double x) {
          return mistake_offset(x, vb, b.named[k]) - mistake_offset(x, va, a.named[k]) + tie;
        };
        for (const auto& [x0, x1] : {std::pair(lo - span, lo), std::pair(lo, hi), std::pair(hi, hi + span)}) {
          if (!(x1 > x0)) continue;
          const double f0 = f(x0), f1 = f(x1);  // f is linear on each of the three
          if (f0 != f1) cuts.push_back(x0 - f0 * (x1 - x0) / (f1 - f0));
        }
      }
    }
  }
  std::vector<double> kept;
  for (double c : cuts) {
    if (std::isfinite(c) && std::fabs(c) <= kMaxMagnitude) kept.push_back(c);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

// A stretch of numbers, a cut point alone (lo == hi) or the open stretch between two, with
// what the checker says of each number in it.
struct Piece {
  double lo, hi;
  int owner;
};

// The numbers of component k from −kMaxMagnitude to kMaxMagnitude as pieces, each cut
// point and each stretch between two, with what the checker says of it (a stretch's owner
// is the same all through it, so it is asked at its middle).
std::vector<Piece> pieces_of(const Interval& accepted, const std::vector<Marker::MistakenValue>& mistaken, int k) {
  const std::vector<double> cuts = cut_points(accepted, mistaken, k);
  std::vector<Piece> pieces;
  for (size_t i = 0; i < cuts.size(); ++i) {
    pieces.push_back({cuts[i], cuts[i], named_for(accepted, mistaken, k, cuts[i])});
    if (i + 1 < cuts.size()) {
      const double mid = cuts[i] + 0.5 * (cuts[i + 1] - cuts[i]);
      pieces.push_back({cuts[i], cuts[i + 1], named_for(accepted, mistaken, k, mid)});
    }
  }
  return pieces;
}

// Whether piece p lies within [lo, hi] (an open stretch may share its ends with it).
bool inside(const Piece& p, double lo, double hi) { return lo <= p.lo && p.hi <= hi; }

using Before = std::vector<std::vector<char>>;  // before[m][o]: o's answer must come before m's

// Whether the mistakes not yet written (not `done`) can each be written after all those it must follow.
bool orderable(const Before& before, std::vector<char> done) {
  const size_t n = done.size();
  for (bool moved = true; moved;) {
    moved = false;
    for (size_t m = 0; m < n; ++m) {
      bool ready = !done[m];
      for (size_t o = 0; o < n && ready; ++o) ready = !(before[m][o] && !done[o]);
      if (ready) done[m] = 1, moved = true;
    }
  }
  return std::find(done.begin(), done.end(), 0) == done.end();
}

// Of the mistakes not yet written, the fewest (then those named over the fewest stretches)
// which, written as several answers, let the rest be ordered; all of them past 10 (a fuzzer's
// problem: 2^10 subsets are tried at most).
std::vector<size_t> to_split(const Before& before, const std::vector<char>& done, const std::vector<int>& runs) {
  std::vector<size_t> left;
  for (size_t m = 0; m < done.size(); ++m) {
    if (!done[m]) left.push_back(m);
  }
  if (left.size() > 10) return left;
  unsigned best = (1u << left.size()) - 1;
  const auto cost = [&](unsigned mask) {
    int count = 0, stretches = 0;
    for (size_t i = 0; i < left.size(); ++i) {
      if (mask >> i & 1) ++count, stretches += runs[left[i]];
    }
    return std::pair(count, stretches);
  };
  for (unsigned mask = 1; mask < best; ++mask) {
    if (cost(mask) >= cost(best)) continue;
    std::vector<char> d = done;
    for (size_t i = 0; i < left.size(); ++i) d[left[i]] = d[left[i]] || (mask >> i & 1);
    if (orderable(before, d)) best = mask;
  }
  std::vector<size_t> out;
  for (size_t i = 0; i < left.size(); ++i) {
    if (best >> i & 1) out.push_back(left[i]);
  }
  return out;
}

// The wrong answers of component k, in the order Moodle is to try them: each mistake the
// checker names somewhere gets one answer over all the numbers it names (from the first to
// the last), after the answers of every mistake the checker names somewhere in between, so
// that the first answer holding a number is the checker's choice (the right answer comes
// before them all). Where mistakes would each have to come first (each named inside the
// other's stretch: the checker's choice interleaves them), the fewest that let the rest be
// ordered are written as several answers instead, each over one stretch it is named over,
// and first: the bank names what the checker names at the cost of a mistake in more than
// one answer of the box.
std::vector<MoodleAnswer> wrong_answers(const Interval& accepted, const std::vector<Marker::MistakenValue>& mistaken,
                                        int k) {
  const std::vector<Piece> pieces = pieces_of(accepted, mistaken, k);
  const size_t n = mistaken.size();
  std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
  std::vector<int> runs(n, 0);  // how many stretches each is named over
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    if (p.owner < 0) continue;
    lo[p.owner] = std::min(lo[p.owner], p.lo), hi[p.owner] = std::max(hi[p.owner], p.hi);
    if (i == 0 || pieces[i - 1].owner != p.owner) ++runs[p.owner];
  }
  Before before(n, std::vector<char>(n, 0));
  std::vector<char> done(n, 0);
  std::vector<size_t> split;  // those a number named by nothing lies among: always several answers
  for (size_t m = 0; m < n; ++m) {
    done[m] = !(lo[m] <= hi[m]);  // never named
    for (const Piece& p : pieces) {
      if (done[m] || p.owner == static_cast<int>(m) || p.owner == kRight || !inside(p, lo[m], hi[m])) continue;
      if (p.owner == kNobody && (split.empty() || split.back() != m)) split.push_back(m);
      if (p.owner >= 0) before[m][p.owner] = 1;
    }
  }
  std::vector<MoodleAnswer> out;
  const auto write_split = [&](size_t m) {
    done[m] = 1;
    for (size_t i = 0; i < pieces.size(); ++i) {  // each stretch of its own
      if (pieces[i].owner != static_cast<int>(m)) continue;
      const double a = pieces[i].lo;
      while (i + 1 < pieces.size() && pieces[i + 1].owner == static_cast<int>(m)) ++i;
      out.push_back({a, pieces[i].hi, 0, mistaken[m].message});
    }
  };
  for (size_t m : split) write_split(m);
  while (std::find(done.begin(), done.end(), 0) != done.end()) {
    size_t next = n;  // the first in the table that may go now
    for (size_t m = 0; m < n && next == n; ++m) {
      bool ready = !done[m];
      for (size_t o = 0; o < n && ready; ++o) ready = !(before[m][o] && !done[o]);
      if (ready) next = m;
    }
    if (next == n) {
      for (size_t m : to_split(before, done, runs)) write_split(m);
      continue;
    }
    done[next] = 1;
    out.push_back({lo[next], hi[next], 0, mistaken[next].message});
  }
  return out;
}

}  // namespace

MoodleQuestion moodle_question(const Marker& marker, const std::string& category) {
  const Derivation& key = marker.key();
  const CheckingRules& rules = marker.rules();
  MoodleQuestion q;
  q.category = category;
  q.problem = &marker.problem();
  q.derivation = &key;
  const Tolerance& t = rules.tolerance;
  const bool places = t.mode == Tolerance::Mode::Rounding || t.mode == Tolerance::Mode::Decimals;
  const int digits = places ? t.digits : key.decimals();
  q.instructions =
      "Give each number to " + std::to_string(digits) + (digits == 1 ? " decimal place." : " decimal places.");
  // Moodle judges each box alone: no follow-through, and a mistake costs every box it is in.
  q.instructions += rules.repeated_once
                        ? " Each box is marked on its own: a mistake made again in a later box loses that box's marks "
                          "too, where shadestep check (repeated_mistake: once) counts it once and gives credit for "
                          "working carried on from your own numbers."
                        : " Each box is marked on its own: a mistake loses the marks of every box it is made in "
                          "(repeated_mistake: every).";

  std::vector<std::pair<double, int>> parts;
  for (const auto& id : rules.required) parts.emplace_back(rules.marks(id), key.quantity(*key.find(id)).value.size());
  const double scale = marks_scale(parts);

  for (const auto& id : rules.required) {
    MoodleStep s;
    s.step = key.find_step(id);
    const IntervalValue& accepted = marker.accepted(id);
    const std::vector<Marker::MistakenValue> mistaken = marker.mistaken_values(id);
    const int n = accepted.size();
    for (int k = 0; k < n; ++k) {
      MoodleBox box;
      box.marks = static_cast<int>(std::lround(rules.marks(id) * scale / n));
      box.answers.push_back({accepted[k].lo, accepted[k].hi, 100, "Correct."});
      for (MoodleAnswer& a : wrong_answers(accepted[k], mistaken, k)) box.answers.push_back(std::move(a));
      s.boxes.push_back(std::move(box));
    }
    q.steps.push_back(std::move(s));
  }
  return q;
}

std::string moodle_bank(const std::vector<Problem>& problems, std::ostream* warn) {
  std::vector<Marker> markers;
  markers.reserve(problems.size());
  for (const auto& p : problems) {
    markers.emplace_back(p);
    if (warn) warn_indistinct(markers.back(), p.file, *warn);
  }
  std::vector<MoodleQuestion> questions;
  for (const auto& m : markers) {
    // A variant goes with the others of its template, so that a quiz can draw one at random.
    const Problem& p = m.problem();
    const std::string& file = p.variant ? p.variant->template_name : p.file;
    const bool named = !file.empty() && file != "<stdin>" && file != "-";
    questions.push_back(moodle_question(m, named ? std::filesystem::path(file).stem().string() : p.title));
  }
  return moodle_xml(questions);
}

}  // namespace shadestep
