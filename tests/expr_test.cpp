#include "math/expr.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <type_traits>
#include <utility>

#include "derive/derivation.h"
#include "derive/solver.h"
#include "test_support.h"

using namespace shadestep;

namespace {

// N = (−2.25, 3.897, 10), L = k̂ and u = 0.4 bound as given data.
struct Small {
  DerivationBuilder b;
  QuantityId N, L, u;
  explicit Small(Carry carry = Carry::Exact) : b(2, carry) {
    N = b.given({Technique::Given, Kind::N, Place::Face, "3"}, "N", Value::vector({-2.25, 3.897, 10}));
    L = b.given({Technique::Given, Kind::L}, "L", Value::vector({0, 0, 1}));
    u = b.given({Technique::Given, Kind::u}, "u", Value::number(0.4));
  }
  ExprPool& e() { return b.e(); }
  QuantityId step(Kind kind, ExprId f, bool compound = false) {
    return b.step({Technique::Flat, kind, Place::Point, "P"}, "", "S", f, compound);
  }
};

const Step& only_step(const Derivation& d, QuantityId q) { return *d.step_of(q); }

}  // namespace

TEST_CASE("a node of the pool and a quantity of the derivation are types that do not mix", "[expr]") {
  // Passing a node where a quantity is meant (or the reverse) must not compile.
  STATIC_REQUIRE_FALSE(std::is_convertible_v<ExprId, QuantityId>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<QuantityId, ExprId>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<ExprId, size_t>);
  // The pool's nodes are still numbered: a node's index is its position.
  ExprPool pool;
  const ExprId a = pool.num(1);
  const ExprId b = pool.ref(QuantityId{7});
  CHECK(index_of(a) == 0);
  CHECK(index_of(b) == 1);
  CHECK(pool.node(b).ref == 7);
}

TEST_CASE("a step's value is the evaluation of its formula", "[expr]") {
  Small s;
  const QuantityId q = s.step(Kind::Nhat, s.e().unit(s.e().ref(s.N)));
  // |N| = √(5.0625 + 15.186609 + 100) = 10.965821…
  CHECK(s.b.carried(q).vec().x == Approx(-2.25 / 10.965821).margin(1e-6));
  CHECK(s.b.carried(q).vec().z == Approx(10 / 10.965821).margin(1e-6));
}

TEST_CASE("a step prints its symbol, formula, numbers and rounded value, rendered from its tree", "[expr]") {
  Small s;
  const QuantityId q = s.step(Kind::Nhat, s.e().unit(s.e().ref(s.N)));
  const Derivation d = std::move(s.b).build();
  const EquationForms f = equation_forms(d, only_step(d, q));
  CHECK(f.symbolic == "\\frac{N}{\\left|N\\right|}");
  CHECK(f.substituted ==
        "\\frac{-2.25\\hat{i} + 3.897\\hat{j} + 10\\hat{k}}{\\sqrt{(-2.25)^{2} + 3.897^{2} + 10^{2}}}");
  CHECK(f.result == "-0.21\\hat{i} + 0.36\\hat{j} + 0.91\\hat{k}");
  CHECK(equation_latex(d, only_step(d, q)) == "S = " + f.symbolic + " = " + f.substituted + " = " + f.result);
}

TEST_CASE("products bracket sums, negative numbers and dot products", "[expr]") {
  Small s;
  ExprPool& e = s.e();
  const QuantityId c = s.b.step({Technique::Flat, Kind::NdotL, Place::Point, "P"}, "", "N \\cdot L",
                                e.dot(e.ref(s.N), e.ref(s.L)), true);
  const QuantityId r = s.step(Kind::R, e.sub(e.mul({e.num(2), e.ref(c), e.ref(s.N)}), e.ref(s.L)));
  const QuantityId w = s.step(Kind::I, e.add({e.mul({e.sub(e.num(1), e.ref(s.u)), e.ref(c)})}));
  CHECK(s.b.carried(w).num() == Approx(6).margin(1e-12));  // (1 − 0.4) × 10
  const Derivation d = std::move(s.b).build();
  CHECK(equation_forms(d, only_step(d, r)).symbolic == "2 (N \\cdot L) N - L");
  CHECK(equation_forms(d, only_step(d, r)).substituted ==
        "2 \\times 10.00 \\times (-2.25\\hat{i} + 3.897\\hat{j} + 10\\hat{k}) - (\\hat{k})");
  CHECK(equation_forms(d, only_step(d, w)).symbolic == "(1 - u) (N \\cdot L)");
  CHECK(equation_forms(d, only_step(d, w)).substituted == "(1 - 0.4) \\times 10.00");
}

TEST_CASE("every vector in a sum of vectors is bracketed", "[expr]") {
  Small s;
  const QuantityId q = s.step(Kind::N, s.e().add({s.e().ref(s.N), s.e().ref(s.L)}));
  const Derivation d = std::move(s.b).build();
  CHECK(equation_forms(d, only_step(d, q)).substituted == "(-2.25\\hat{i} + 3.897\\hat{j} + 10\\hat{k}) + (\\hat{k})");
  CHECK(equation_forms(d, only_step(d, q)).result == "-2.25\\hat{i} + 3.90\\hat{j} + 11.00\\hat{k}");
}

TEST_CASE("under carry displayed later steps use the rounded values", "[expr]") {
  Small exact(Carry::Exact), shown(Carry::Displayed);
  QuantityId twice[2];
  int i = 0;
  for (Small* s : {&exact, &shown}) {
    ExprPool& e = s->e();
    const QuantityId n = s->step(Kind::Nhat, e.unit(e.ref(s->N)));
    twice[i++] = s->b.step({Technique::Flat, Kind::I, Place::Point, "P"}, "", "2\\hat{N}_z",
                           e.mul({e.num(2), e.dot(e.ref(n), e.ref(s->L))}));
  }
  CHECK(exact.b.carried(twice[0]).num() == Approx(2 * 10 / 10.965821).margin(1e-6));  // 1.823848…
  CHECK(shown.b.carried(twice[1]).num() == 1.82);                                     // 2 × 0.91
}

TEST_CASE("a bound value replaces the computed one in later steps", "[expr]") {
  Small s;
  const std::map<std::string, Value> bound{{"flat.NdotL_P", Value::number(0.5)}};
  s.b.bind(&bound);
  ExprPool& e = s.e();
  const QuantityId c = s.b.step({Technique::Flat, Kind::NdotL, Place::Point, "P"}, "", "N \\cdot L",
                                e.dot(e.ref(s.N), e.ref(s.L)), true);
  CHECK(s.b.so_far().quantity(c).value.num() == 10);  // the step itself is still computed
  const QuantityId twice = s.step(Kind::I, e.mul({e.num(2), e.ref(c)}));
  CHECK(s.b.carried(twice).num() == 1);  // but carries the bound 0.5
}

TEST_CASE("the same tree evaluates over intervals", "[expr]") {
  ExprPool e;
  const ExprId f = e.add({e.mul({e.ref(0), e.ref(1)}), e.ref(0)});
  const auto lookup = [](QuantityId q) { return IntervalValue::number(q == 0 ? Interval{1, 2} : Interval{-1, 3}); };
  const IntervalValue v = evaluate<Interval>(e, f, lookup);
  CHECK(v[0].lo == -1);  // a b ∈ [−2, 6], plus a ∈ [1, 2]
  CHECK(v[0].hi == 8);
}

TEST_CASE("references lists each quantity a formula reads once", "[expr]") {
  ExprPool e;
  const ExprId f = e.sub(e.mul({e.num(2), e.ref(7), e.ref(3)}), e.add({e.ref(5), e.ref(3)}));
  CHECK(references(e, f) == std::vector<QuantityId>{7, 3, 5});
  // A sum of thousands (a mesh's vertex normal): each once, in the order first read.
  std::vector<ExprId> terms;
  std::vector<QuantityId> expected;
  for (QuantityId q = 0; q < 3000; ++q) {
    const QuantityId r = (q * 7919) % 1000;  // every one of 0..999, three times over, shuffled
    terms.push_back(e.mul({e.ref(r), e.ref(1000 + r % 3)}));
    if (q < 1000) expected.push_back(r), expected.push_back(1000 + r % 3);
  }
  std::vector<QuantityId> first;
  for (QuantityId x : expected) {
    if (std::find(first.begin(), first.end(), x) == first.end()) first.push_back(x);
  }
  CHECK(references(e, e.add(terms)) == first);
}

TEST_CASE("clamps are nodes: max(0, x) and a term that waits for the light", "[expr]") {
  ExprPool e;
  const ExprId specular = e.max0(e.ref(0));
  const ExprId diffuse = e.if_lit(e.ref(1), e.ref(2));
  const auto at = [](double rdotv, double ndotl) {
    return [=](QuantityId q) { return Value::number(q == 0 ? rdotv : q == 1 ? ndotl : 7.0); };
  };
  CHECK(evaluate<double>(e, specular, at(-0.3, 0.5)).num() == 0);
  CHECK(evaluate<double>(e, specular, at(0.3, 0.5)).num() == 0.3);
  CHECK(evaluate<double>(e, diffuse, at(0.3, 0.5)).num() == 7);   // the light is in front
  CHECK(evaluate<double>(e, diffuse, at(0.3, -0.5)).num() == 0);  // behind: nothing
  CHECK(evaluate<double>(e, diffuse, at(0.3, 0)).num() == 0);     // grazing: nothing
  CHECK(clamped_to_zero(e, e.mul({e.ref(2), specular}), at(-0.3, 0.5)));
  CHECK_FALSE(clamped_to_zero(e, e.mul({e.ref(2), specular}), at(0.3, 0.5)));
  // Over intervals a cosine either side of 0 gives the term or nothing, and max(0, ·) cuts.
  const auto span = [](QuantityId q) {
    return IntervalValue::number(q == 0 ? Interval{-0.2, 0.4} : q == 1 ? Interval{-0.1, 0.1} : Interval{2, 3});
  };
  CHECK(evaluate<Interval>(e, specular, span)[0].lo == 0);
  CHECK(evaluate<Interval>(e, specular, span)[0].hi == 0.4);
  CHECK(evaluate<Interval>(e, diffuse, span)[0].lo == 0);
  CHECK(evaluate<Interval>(e, diffuse, span)[0].hi == 3);
}

TEST_CASE("a term zeroed by a clamp is left out of the printed sum", "[expr]") {
  Small s;
  ExprPool& e = s.e();
  const QuantityId c = s.b.step({Technique::Flat, Kind::NdotL, Place::Point, "P"}, "", "c",
                                e.sub(e.num(0), e.dot(e.ref(s.N), e.ref(s.L))), true);  // −10
  const QuantityId I = s.step(Kind::I, e.add({e.ref(s.u), e.if_lit(e.ref(c), e.mul({e.ref(s.u), e.ref(c)}))}));
  const Derivation d = std::move(s.b).build();
  CHECK(d.carried(I).num() == 0.4);
  CHECK(equation_forms(d, only_step(d, I)).symbolic == "u");
  CHECK(equation_forms(d, only_step(d, I)).substituted == "0.4");
}

TEST_CASE("colours multiply channel by channel, and a number applies to every channel", "[expr]") {
  ExprPool e;
  const auto lookup = [](QuantityId q) {
    return q == 0 ? Value::colour({1, 0.5, 0.2}) : q == 1 ? Value::colour({0.1, 0.2, 0.3}) : Value::number(2);
  };
  const Value product = evaluate<double>(e, e.mul({e.ref(2), e.ref(0), e.ref(1)}), lookup);
  CHECK(product.kind == ValueKind::Colour);
  CHECK(product[0] == Approx(0.2).margin(1e-12));   // 2 × 1 × 0.1
  CHECK(product[1] == Approx(0.2).margin(1e-12));   // 2 × 0.5 × 0.2
  CHECK(product[2] == Approx(0.12).margin(1e-12));  // 2 × 0.2 × 0.3
  const Value sum = evaluate<double>(e, e.add({e.ref(2), e.ref(0)}), lookup);
  CHECK(sum.kind == ValueKind::Colour);
  CHECK(sum[2] == Approx(2.2).margin(1e-12));
  CHECK_THROWS_AS(evaluate<double>(e, e.dot(e.ref(0), e.ref(1)), lookup), std::logic_error);
}

TEST_CASE("a quantity's printed text is made once, and made again once it is marked written", "[expr]") {
  DerivationBuilder b(2, Carry::Exact);
  const QuantityId k = b.given({Technique::Given, Kind::u}, "u", Value::number(1 / std::sqrt(3.0)));
  const Derivation& d = b.so_far();
  const RefText& first = d.ref_text(k);
  CHECK(&d.ref_text(k) == &first);              // the same text, not a copy
  CHECK(first.number == "0.5773502691896258");  // as given: the shortest decimal that reads back
  b.mark_written(k);                            // written as 1/sqrt(3): printed rounded
  CHECK(d.ref_text(k).number == "0.58");
}

TEST_CASE("equation_latex writes each step's forms joined, and the terms cut its forms, in every problem", "[expr]") {
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("problems"))) {
    if (entry.path().extension() != ".json") continue;
    for (const Carry carry : {Carry::Exact, Carry::Displayed}) {
      SolveOptions o;
      o.carry = carry;
      const Derivation d = solve(load_problem(entry.path().string()), o);
      for (const Step& s : d.steps()) {
        INFO(entry.path().filename().string() << " " << d.name(s));
        const EquationForms f = equation_forms(d, s);
        std::string joined;
        for (const std::string_view part : equation_parts(f)) {
          if (!joined.empty()) joined += " = ";
          joined += part;
        }
        CHECK(equation_latex(d, s) == joined);
        for (const auto& [form, starts] :
             {std::pair{&f.symbolic, &f.symbolic_terms}, std::pair{&f.substituted, &f.substituted_terms}}) {
          REQUIRE(!starts->empty());
          CHECK(starts->front() == 0);
          for (size_t t = 1; t < starts->size(); ++t) {
            CHECK((*starts)[t] > (*starts)[t - 1]);
            const std::string sign = form->substr((*starts)[t], 3);
            CHECK((sign == " + " || sign == " - "));
          }
        }
      }
    }
  }
}

TEST_CASE("A derivation remembers which nodes a clamp zeroes, as clamped_to_zero works them out", "[expr]") {
  // By hand: max(0, -0.5) is zeroed, max(0, 0.5) is not; a product with a zeroed factor is,
  // and a sum only when every term is.
  DerivationBuilder b(2, Carry::Exact);
  const QuantityId neg = b.given({Technique::Given, Kind::u}, "a", Value::number(-0.5));
  const QuantityId pos = b.given({Technique::Given, Kind::w}, "b", Value::number(0.5));
  ExprPool& e = b.e();
  const ExprId off = e.max0(e.ref(neg)), on = e.max0(e.ref(pos));
  const ExprId product = e.mul({e.ref(pos), off}), some = e.add({off, on}), none = e.add({off, product});
  const Derivation& d = b.so_far();
  CHECK(d.zeroed(off));
  CHECK_FALSE(d.zeroed(on));
  CHECK(d.zeroed(product));
  CHECK_FALSE(d.zeroed(some));
  CHECK(d.zeroed(none));
  // Every node of every problem's derivation (lights behind included) against the tree walked afresh.
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("problems"))) {
    if (entry.path().extension() != ".json") continue;
    const Derivation solved = solve(load_problem(entry.path().string()));
    const auto carried = [&solved](QuantityId q) -> const Value& { return solved.carried(q); };
    int differ = 0;
    for (std::uint32_t i = 0; i < solved.pool().size(); ++i) {
      const ExprId n{i};
      differ += solved.zeroed(n) != clamped_to_zero(solved.pool(), n, carried);
    }
    INFO(entry.path().filename().string());
    CHECK(differ == 0);
  }
}
