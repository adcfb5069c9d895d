// Accepted ranges: each tolerance type at its edges, and rounding-aware propagation.
#include "check/tolerance.h"

#include <catch2/catch.hpp>

#include "derive/solver.h"
#include "problem/error.h"

using namespace shadestep;

namespace {

// given a = 2; steps x = a/3 and y = x·a: y reads one step and one given datum; z = a + 2.
// Their printed ids are flat.I_x, flat.I_y and flat.I_z.
Derivation chain() {
  DerivationBuilder b(2, Carry::Exact);
  ExprPool& e = b.e();
  const QuantityId a = b.given({Technique::Given, Kind::Ia}, "a", Value::number(2));
  auto id = [](const char* at) { return StepId{Technique::Flat, Kind::I, Place::Point, at}; };
  const QuantityId x = b.step(id("x"), "x", "x", e.div(e.ref(a), e.num(3)));
  b.step(id("y"), "y", "y", e.mul({e.ref(x), e.ref(a)}));
  b.step(id("z"), "z", "z", e.add({e.ref(a), e.num(2)}));  // 4 exactly
  return std::move(b).build();
}

Tolerance tol(const std::string& spec) { return parse_tolerance(spec, 2, "p.json", "/checking/tolerance"); }

Interval range(const Derivation& d, const std::string& spec, const std::string& id) {
  return accepted_ranges(d, tol(spec), nullptr)[*d.find(id)][0];
}

bool accepts(const std::string& spec, const std::string& step, double v) {
  return range(chain(), spec, "flat.I_" + step).contains(v);
}

std::string tolerance_error(const std::string& spec) {
  try {
    tol(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("abs:A accepts |given - key| up to A and no further", "[tolerance]") {
  CHECK(accepts("abs:0.01", "z", 4.01));
  CHECK(accepts("abs:0.01", "z", 3.99));
  CHECK_FALSE(accepts("abs:0.01", "z", 4.0101));
  CHECK_FALSE(accepts("abs:0.01", "z", 3.9899));
}

TEST_CASE("rel:R scales with the size of the key", "[tolerance]") {
  CHECK(accepts("rel:0.01", "z", 4.04));
  CHECK_FALSE(accepts("rel:0.01", "z", 4.0401));
  CHECK(accepts("rel:0.01", "x", 2.0 / 3 * 1.01 - 1e-12));
  CHECK_FALSE(accepts("rel:0.01", "x", 2.0 / 3 * 1.01 + 1e-6));
}

TEST_CASE("sigfigs:S accepts half a unit of the S-th significant figure", "[tolerance]") {
  // 4 to 2 significant figures: the unit is 0.1, so 3.95 to 4.05.
  CHECK(accepts("sigfigs:2", "z", 4.05));
  CHECK(accepts("sigfigs:2", "z", 3.95));
  CHECK_FALSE(accepts("sigfigs:2", "z", 4.0501));
  // 0.6667 to 3 significant figures: the unit is 0.001, so 0.666167 to 0.667167.
  CHECK(accepts("sigfigs:3", "x", 0.6671));
  CHECK_FALSE(accepts("sigfigs:3", "x", 0.6672));
}

TEST_CASE("decimals:K accepts half a unit of the K-th decimal place", "[tolerance]") {
  CHECK(accepts("decimals:2", "z", 4.005));
  CHECK_FALSE(accepts("decimals:2", "z", 4.0051));
  CHECK(accepts("decimals:0", "z", 4.5));
  CHECK_FALSE(accepts("decimals:0", "z", 4.51));
}

TEST_CASE("rounding:K accepts what a student who rounds can write, not every number near it", "[tolerance]") {
  // x = 2/3 reads only given data: a student writes 0.666667…, or it rounded to 2 or more
  // places (0.67, 0.667, 0.6667): from 0.666667 to 0.67, and nothing below.
  CHECK(accepts("rounding:2", "x", 0.67));
  CHECK(accepts("rounding:2", "x", 0.667));
  CHECK(accepts("rounding:2", "x", 2.0 / 3));
  CHECK_FALSE(accepts("rounding:2", "x", 0.671));
  CHECK_FALSE(accepts("rounding:2", "x", 0.665));  // within half a unit, but no rounding of 2/3 gives it
  // y = 2x with x taken exactly or as 0.67: 1.333333 to 1.34, written from 1.33 to 1.34.
  CHECK(accepts("rounding:2", "y", 1.33));
  CHECK(accepts("rounding:2", "y", 1.34));
  CHECK(accepts("rounding:2", "y", 1.3333));
  CHECK_FALSE(accepts("rounding:2", "y", 1.345));
  CHECK_FALSE(accepts("rounding:2", "y", 1.325));
  // z = 4 exactly: only 4 itself, however it is written.
  CHECK(accepts("rounding:2", "z", 4));
  CHECK_FALSE(accepts("rounding:2", "z", 3.995));
  // Under decimals:2, y is accepted only within ± 0.005 of 1.3333.
  CHECK_FALSE(accepts("decimals:2", "y", 1.34));
}

TEST_CASE("rounding:2 accepts the notes' I_A = 4.25 for Rogers' example, and rounding:4 is far narrower",
          "[tolerance]") {
  const Derivation key = solve(load_problem(SHADESTEP_SOURCE_DIR "/problems/rogers-surface.json"));
  const Interval at2 = range(key, "rounding:2", "gouraud.I_A"), at4 = range(key, "rounding:4", "gouraud.I_A");
  // By hand: N̂_A·L̂ = 0.937428, R̂_A·V̂ = 0.575310 and I = 0.15 + 10 (0.15 c + 0.8 r²) = 4.2040.
  // With c and r exact or rounded to 2 places (0.94, 0.58) I runs from 4.2040 to 4.2512
  // (both rounded: 0.15 + 10 (0.141 + 0.26912)). With c and r exact and the terms inside
  // written rounded, 0.15 c = 0.140614 → 0.14, 0.8 r² = 0.264786 → 0.26 and 10 × 0.40 = 4.00:
  // I from 0.15 + 4.00 = 4.15. Written, from 4.15 to 4.2512.
  CHECK(key.value(*key.find_step("gouraud.I_A")).num() == Approx(4.204).margin(0.0005));
  CHECK(at2.lo == Approx(4.15).margin(1e-6));
  CHECK(at2.hi == Approx(4.2512).margin(1e-6));
  CHECK(at2.contains(4.25));
  // At 4 places (0.9374, 0.5753) I runs from 4.203861 to 4.203998; the terms rounded to 4 places,
  // 0.1406 and 0.2648, take it from 0.15 + 10 (0.1406 + 0.264786) = 4.203857 to
  // 0.15 + 10 (0.140614 + 0.2648) = 4.204142.
  CHECK(at4.lo == Approx(4.203857).margin(1e-6));
  CHECK(at4.hi == Approx(4.204142).margin(1e-6));
  CHECK_FALSE(at4.contains(4.25));
}

TEST_CASE("A tolerance that cannot be read says what is expected", "[tolerance]") {
  CHECK(tolerance_error("bogus") ==
        "p.json: /checking/tolerance: expected abs:A, rel:R, sigfigs:S, decimals:K or rounding:K, got \"bogus\"");
  CHECK(tolerance_error("sigfigs:0") ==
        "p.json: /checking/tolerance: sigfigs: expected a whole number from 1 to 15, got \"0\"");
  CHECK(tolerance_error("abs:-1") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"-1\"");
  CHECK(tolerance_error("decimals:2.5") ==
        "p.json: /checking/tolerance: decimals: expected a whole number from 0 to 10, got \"2.5\"");
  CHECK(tol("rounding").digits == 2);
  CHECK(tol("rounding:4").spec() == "rounding:4");
}

TEST_CASE("A tolerance's numbers are plain decimals", "[tolerance]") {
  // strtod once read 0x10 as 16, and strtol skipped the space of "abs: 1".
  CHECK(tolerance_error("abs:0x10") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"0x10\"");
  CHECK(tolerance_error("abs: 1") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \" 1\"");
  CHECK(tolerance_error("abs:1 ") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"1 \"");
  CHECK(tolerance_error("abs:+1") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"+1\"");
  CHECK(tolerance_error("rel:inf") == "p.json: /checking/tolerance: rel: expected a number ≥ 0, got \"inf\"");
  CHECK(tolerance_error("rel:nan") == "p.json: /checking/tolerance: rel: expected a number ≥ 0, got \"nan\"");
  CHECK(tolerance_error("abs:.5") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \".5\"");
  CHECK(tolerance_error("abs:1.") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"1.\"");
  CHECK(tolerance_error("abs:1e") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"1e\"");
  CHECK(tolerance_error("abs:1e400") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"1e400\"");
  CHECK(tolerance_error("rounding: 2") ==
        "p.json: /checking/tolerance: rounding: expected a whole number from 0 to 10, got \" 2\"");
  CHECK(tolerance_error("sigfigs:+3") ==
        "p.json: /checking/tolerance: sigfigs: expected a whole number from 1 to 15, got \"+3\"");
  CHECK(tolerance_error("decimals:0x2") ==
        "p.json: /checking/tolerance: decimals: expected a whole number from 0 to 10, got \"0x2\"");
  CHECK(tolerance_error("decimals:99999999999999999999") ==
        "p.json: /checking/tolerance: decimals: expected a whole number from 0 to 10, got \"99999999999999999999\"");
  CHECK(tol("abs:0.05").amount == 0.05);
  CHECK(tol("abs:5e-2").amount == 0.05);
  CHECK(tol("rel:1E-3").amount == 0.001);
  CHECK(tol("abs:2").amount == 2);
  CHECK(tol("abs:0").amount == 0);
  CHECK(tol("sigfigs:3").digits == 3);
  CHECK(tol("decimals:007").digits == 7);
}

TEST_CASE("A tolerance that cannot be read is quoted on one line", "[tolerance]") {
  CHECK(tolerance_error("abs:1\n") == "p.json: /checking/tolerance: abs: expected a number ≥ 0, got \"1\\n\"");
  CHECK(tolerance_error("\x1b[31m") ==
        "p.json: /checking/tolerance: expected abs:A, rel:R, sigfigs:S, decimals:K or rounding:K, got \"\\x1B[31m\"");
}
