// The problem's "checking" object, read and validated with the rest of the problem: the
// tolerance, the required steps and their marks, the credit for follow-through. Its step
// ids are checked against the derivation by validate_checking (derive/solver.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadestep {

class JsonReader;

// A "required" list names at most this many steps.
inline constexpr size_t kMaxRequired = 10000;

struct Tolerance {
  // How a value is judged against the key.
  enum class Mode {
    Abs,       // |given − key| ≤ A
    Rel,       // |given − key| ≤ R·|key|
    SigFigs,   // within half a unit of the S-th significant figure of the key
    Decimals,  // within 0.5·10^−K
    Rounding,  // what rounding every intermediate value to K decimals can honestly reach
  };
  Mode mode = Mode::Rounding;
  double amount = 0;  // A or R
  int digits = 2;     // S or K

  std::string spec() const;      // "rounding:2", as it would be written
  std::string describe() const;  // the same in a sentence, for a report
};

// Parses "abs:A", "rel:R", "sigfigs:S", "decimals:K", "rounding:K" or "rounding" (K is then
// default_decimals). Errors are InputErrors naming file and pointer.
Tolerance parse_tolerance(const std::string& text, int default_decimals, const std::string& file,
                          const std::string& pointer);

// A step id as written in the problem file, and where.
struct WrittenId {
  std::string id, pointer;
};

struct Checking {
  bool given = false;  // the problem has a "checking" object: it is meant to be marked
  std::optional<Tolerance> tolerance;
  std::optional<std::vector<WrittenId>> required;     // default: each technique's final intensity
  std::vector<std::pair<WrittenId, double>> weights;  // marks of required steps (default 1)
  std::string weights_pointer;                        // "/checking/weights", when given
  double follow_through_credit = 1;                   // the fraction of a step's marks it earns
  // "once": a mistake costs the first required step it is named at, and a later step that
  // repeats it gets follow-through credit; "every": it costs each step it is named at.
  bool repeated_once = true;
};

// Reads {"tolerance", "required", "weights", "follow_through_credit", "repeated_mistake"}; InputError on any
// wrong shape or value, with its pointer. decimals is the problem's, for "rounding" alone.
// Its numbers are JSON numbers, never expressions, whatever reader c is.
Checking parse_checking(const JsonReader& c, int decimals);

}  // namespace shadestep
