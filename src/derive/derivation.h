// The derivation as data: the given quantities and an ordered list of steps, each with its
// words and a formula whose value is computed from the formula itself. A Derivation is
// made by a DerivationBuilder and does not change afterwards; the LaTeX of a step is
// rendered from its tree only when a renderer asks.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "derive/step_id.h"
#include "math/expr.h"
#include "problem/conventions.h"

namespace shadestep {

struct ScanPlan;  // the incremental table of a point that asks for scan lines (scanlines.h)

// A named quantity that formulas can refer to: a given datum or a step's result.
struct Quantity {
  StepId id;
  std::string name;              // the printed id, "gouraud.I_A"
  std::string symbol;            // LaTeX: "k_a", "I_{A}"
  bool symbol_compound = false;  // a symbol such as \hat{N}\cdot\hat{L}
  bool given = false;            // data from the problem: printed as written, never rounded
  bool written = false;          // given as an expression (1/sqrt(3)): printed rounded, carried exact
  bool bound = false;            // carries a value from outside (a student's answer)
  Value value;                   // full precision
  Value carried;                 // what later steps use: bound, else rounded under displayed, else value
};

struct Step {
  QuantityId quantity = 0;  // what it computes; its id says which technique it belongs to
  std::string title;        // the sentence that says what the step does
  ExprId formula{};
  std::vector<std::string> remarks;  // sentences printed after the equation
  bool mistaken = false;             // its formula was rewritten by a mistake made on purpose
};

// A look the solver took at a value while it built the derivation, to choose what to build
// (is the light in front, does the span have a length) or to refuse (a vector of length 0).
// The shape of a derivation (its steps and their trees) follows from the problem, the
// options and these choices alone: its trees evaluated again on other numbers (a student's)
// give the derivation those numbers would build exactly when each choice comes out the same.
struct Choice {
  enum class Test : unsigned char {
    Positive,  // a > 0 (a number)
    Greater,   // a > b (numbers)
    Length,    // |a| ≥ 1e-9 (a vector with a direction)
    Same,      // a is exactly `seen` (any other look at a value)
  };
  Test test;
  QuantityId a = 0, b = 0;
  bool outcome = false;
  Value seen;
};

// Whether choice c comes out as it did, over the carried values `carried` (by QuantityId).
bool holds(const Choice& c, const std::vector<Value>& carried);

class Derivation {
 public:
  int decimals() const { return decimals_; }
  Carry carry() const { return carry_; }
  const std::string& title() const { return title_; }
  const ExprPool& pool() const { return pool_; }

  const std::vector<Step>& steps() const { return steps_; }
  const std::vector<Quantity>& quantities() const { return quantities_; }
  const Quantity& quantity(QuantityId q) const { return quantities_[q]; }
  const Quantity& quantity(const Step& s) const { return quantities_[s.quantity]; }
  const std::string& name(const Step& s) const { return quantities_[s.quantity].name; }
  std::optional<QuantityId> find(std::string_view name) const;
  std::optional<QuantityId> find(const StepId& id) const { return find(to_string(id)); }
  // The step computing q (null for a given datum), and the step by printed id.
  const Step* step_of(QuantityId q) const;
  const Step* find_step(std::string_view name) const;
  size_t index(const Step& s) const { return static_cast<size_t>(&s - steps_.data()); }

  const Value& carried(QuantityId q) const { return quantities_[q].carried; }
  const Value& value(const Step& s) const { return quantities_[s.quantity].value; }
  // Every choice the solver made on a value, in order.
  const std::vector<Choice>& choices() const { return choices_; }

  // The final intensity of each technique solved, in order; with several points, of each
  // technique at each point (the quantity's id names the point).
  const std::vector<std::pair<Technique, QuantityId>>& results() const { return results_; }
  // The first of technique t's results.
  std::optional<QuantityId> result(Technique t) const;
  // The whole incremental scan-line table, generated as it is written; null when none was asked for.
  const ScanPlan* scan_plan() const { return scan_plan_.get(); }
  // Whether the problem asks for several points ("points"): its results are per point.
  bool several_points() const { return several_points_; }

  // The value rounded and printed for display (at `decimals` places: by default the derivation's).
  std::string display(const Value& v) const;
  std::string display(const Value& v, int decimals) const;
  void append_display(std::string& out, const Value& v) const { append_display(out, v, decimals_); }
  void append_display(std::string& out, const Value& v, int decimals) const;
  // How a quantity prints inside a formula: made once per quantity, when first asked for,
  // and valid while the derivation does not change.
  const RefText& ref_text(QuantityId q) const;
  // Whether a clamp zeroes the formula node e over the carried values (clamped_to_zero):
  // worked out once per node, when first asked for, as the values of what it reads never change.
  bool zeroed(ExprId e) const;
  // The quantities the step of quantity q reads, in order of first appearance (references()
  // of its formula; none for a given datum): found for every step when first asked for.
  std::span<const QuantityId> reads(QuantityId q) const;

 private:
  friend class DerivationBuilder;
  RefText make_ref_text(QuantityId q) const;
  int decimals_ = 2;
  Carry carry_ = Carry::Exact;
  std::string title_;
  ExprPool pool_;
  std::vector<Quantity> quantities_;
  std::vector<Step> steps_;
  std::vector<int> step_of_;  // quantity → its step's index, −1 for a given datum
  std::unordered_map<std::string, QuantityId> by_name_;
  std::vector<std::pair<Technique, QuantityId>> results_;
  std::shared_ptr<const ScanPlan> scan_plan_;
  std::vector<Choice> choices_;
  bool several_points_ = false;
  // ref_text of each quantity, made when first asked for: a quantity is printed in every
  // formula that reads it. A quantity does not change once added, except to be marked written.
  mutable std::vector<std::optional<RefText>> ref_texts_;
  mutable std::vector<signed char> zeroed_;    // zeroed() of each node: 1, 0, or −1 before it is asked
  mutable std::vector<QuantityId> reads_;      // reads() of every quantity, one after another,
  mutable std::vector<uint32_t> reads_start_;  // from reads_start_[q] to reads_start_[q + 1]
};

// What printing a formula needs of a derivation: how its quantities print, and their carried values.
class DerivationLookup final : public RenderLookup {
 public:
  explicit DerivationLookup(const Derivation& d) : d_(d) {}
  const RefText& text(QuantityId q) const override { return d_.ref_text(q); }
  const Value& value(QuantityId q) const override { return d_.carried(q); }
  bool zeroed(const ExprPool&, ExprId e) const override { return d_.zeroed(e); }

 private:
  const Derivation& d_;
};

class DerivationBuilder;
// A mistake made on purpose: given a step about to be added, its formula as a student who
// makes the mistake writes it (the formula itself when the mistake does not touch it).
using Rewrite = ExprId (*)(DerivationBuilder& b, const StepId& id, ExprId formula);

class DerivationBuilder {
 public:
  DerivationBuilder(int decimals, Carry carry);

  void set_title(std::string title) { d_.title_ = std::move(title); }
  // Values that replace computed ones in later steps (a student's answers), by printed id.
  void bind(const std::map<std::string, Value>* bound) { bound_ = bound; }
  // A second rewrite is made after the first, on its result (two mistakes made together).
  void set_rewrite(Rewrite rewrite, Rewrite second = nullptr) {
    rewrite_ = rewrite;
    second_rewrite_ = second;
  }

  // The polygon (face name) of the point being shaded, "" for none: the solver says it before
  // each point, for a mistake that reads it (face-normal-at-vertices).
  void set_polygon(std::string face) { polygon_ = std::move(face); }
  const std::string& polygon() const { return polygon_; }

  // The pool every formula is built in.
  ExprPool& e() { return d_.pool_; }
  const ExprPool& e() const { return d_.pool_; }

  // Binds a given datum. Its id must be new.
  QuantityId given(StepId id, std::string symbol, Value value);
  // Marks a given datum as written as an expression, which formulas print rounded like a
  // result (0.58, not 0.5773502691896258); Given prints the expression.
  void mark_written(QuantityId q) {
    d_.quantities_[q].written = true;
    if (q < d_.ref_texts_.size()) d_.ref_texts_[q].reset();  // it prints differently now
  }
  // Evaluates formula over the carried values of what it reads, and appends the step.
  QuantityId step(StepId id, std::string title, std::string symbol, ExprId formula, bool symbol_compound = false);
  // Adds a sentence to the step just added, or, before any step, to the first one.
  void remark(std::string sentence) {
    (d_.steps_.empty() ? early_remarks_ : d_.steps_.back().remarks).push_back(std::move(sentence));
  }
  // Records the final intensity of a technique.
  void result(Technique t, QuantityId q) { d_.results_.emplace_back(t, q); }
  void set_scan_plan(std::shared_ptr<const ScanPlan> plan) { d_.scan_plan_ = std::move(plan); }
  void set_several_points(bool several) { d_.several_points_ = several; }

  // Choosing on a value: the solver asks these, so that the derivation records each
  // choice (see Choice). A look through carried() is recorded as a choice on exactly that
  // value; so_far()'s values are for words only (a remark, a title).
  bool positive(QuantityId q);
  bool greater(QuantityId a, QuantityId b);
  bool has_length(QuantityId q);
  const Value& carried(QuantityId q);
  std::optional<QuantityId> find(const StepId& id) const { return d_.find(id); }
  const Derivation& so_far() const { return d_; }
  // The formula of the step computing q; q's own Ref for a given datum.
  ExprId formula_of(QuantityId q);

  Derivation build() && { return std::move(d_); }

 private:
  QuantityId add_quantity(StepId id, std::string symbol, bool compound, bool given, Value value);

  Derivation d_;
  const std::map<std::string, Value>* bound_ = nullptr;
  Rewrite rewrite_ = nullptr, second_rewrite_ = nullptr;
  std::string polygon_;
  std::vector<std::string> early_remarks_;
};

// What a person writes down for an equation: symbol = symbolic = substituted = result,
// with any form that only repeats the one before it left out. Rendered from the tree.
struct EquationForms {
  std::string symbol, symbolic, substituted, result;
  // Where each top-level term of symbolic and of substituted starts (see render_terms).
  std::vector<size_t> symbolic_terms, substituted_terms;
};
EquationForms equation_forms(const Derivation& d, const Step& s);
// The forms written, each a view into f.
std::vector<std::string_view> equation_parts(const EquationForms& f);
// The parts joined by " = ", written straight into one string.
std::string equation_latex(const Derivation& d, const Step& s);
// The same appended to out, with where each part written lies in out (the symbol first),
// and where the symbolic and the substituted form do (a form left out as a repeat: the part
// it repeats), so that a renderer can measure and break them without making the forms.
struct EquationSpans {
  size_t begin[4], end[4];
  int count = 0;
  size_t form_begin[2], form_end[2];  // symbolic, substituted
  std::string_view part(const std::string& out, int k) const { return {out.data() + begin[k], end[k] - begin[k]}; }
  std::string_view form(const std::string& out, int f) const {
    return {out.data() + form_begin[f], form_end[f] - form_begin[f]};
  }
};
// Where each top-level term of the symbolic and the substituted form starts, from the start
// of its form (see render_terms); appended to, when asked for.
struct EquationTerms {
  std::vector<size_t> symbolic, substituted;
};
EquationSpans append_equation_latex(std::string& out, const Derivation& d, const Step& s,
                                    EquationTerms* terms = nullptr);

// A vector in the notes' form "a\hat{i} + b\hat{j} + c\hat{k}", from component strings.
// Components that are exactly "0" are left out; given vectors also drop unit coefficients
// (\hat{i} + \hat{j} + \hat{k}), as the notes write them.
std::string vector_latex(const std::vector<std::string>& components, bool drop_trivial);
void append_vector_latex(std::string& out, const std::string_view (&components)[3], bool drop_trivial);

}  // namespace shadestep
