#include "problem/checking.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "problem/error.h"
#include "problem/json_reader.h"
#include "text/numbers.h"
#include "text/quote.h"

namespace shadestep {

std::string Tolerance::spec() const {
  switch (mode) {
    case Mode::Abs:
      return fmt::format("abs:{}", amount);
    case Mode::Rel:
      return fmt::format("rel:{}", amount);
    case Mode::SigFigs:
      return fmt::format("sigfigs:{}", digits);
    case Mode::Decimals:
      return fmt::format("decimals:{}", digits);
    case Mode::Rounding:
      return fmt::format("rounding:{}", digits);
  }
  return "";
}

std::string Tolerance::describe() const {
  switch (mode) {
    case Mode::Abs:
      return fmt::format("a value is accepted within {} of the key", amount);
    case Mode::Rel:
      return fmt::format("a value is accepted within {}% of the key", amount * 100);
    case Mode::SigFigs:
      return fmt::format("a value is accepted when it is the key to {} significant figures", digits);
    case Mode::Decimals:
      return fmt::format("a value is accepted when it is the key to {} decimal places", digits);
    case Mode::Rounding:
      return fmt::format("a value is accepted when rounding every intermediate value to {} decimal places can give it",
                         digits);
  }
  return "";
}

Tolerance parse_tolerance(const std::string& text, int default_decimals, const std::string& file,
                          const std::string& pointer) {
  auto fail = [&](const std::string& message) { throw InputError(file, pointer, message); };
  const std::string usage = "expected abs:A, rel:R, sigfigs:S, decimals:K or rounding:K, got " + quote(text);
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : text.substr(colon + 1);
  // Numbers are plain decimals as JSON writes them: an optional minus, digits, then for an
  // amount an optional fraction and exponent ("0.05", "5e-2"). No "+", space, hex or "inf",
  // which strtod would take.
  auto digits_end = [&](size_t i) {
    while (i < arg.size() && arg[i] >= '0' && arg[i] <= '9') ++i;
    return i;
  };
  auto is_decimal = [&](bool whole_only) {
    size_t i = arg.rfind('-', 0) == 0 ? 1 : 0;
    size_t end = digits_end(i);
    if (end == i) return false;
    if (!whole_only && end < arg.size() && arg[end] == '.') {
      i = end + 1;
      if ((end = digits_end(i)) == i) return false;
    }
    if (!whole_only && end < arg.size() && (arg[end] == 'e' || arg[end] == 'E')) {
      i = end + 1;
      if (i < arg.size() && (arg[i] == '+' || arg[i] == '-')) ++i;
      if ((end = digits_end(i)) == i) return false;
    }
    return end == arg.size();
  };
  auto whole = [&](int lo, int hi) {
    long v = 0;
    const bool read = is_decimal(true) && std::from_chars(arg.data(), arg.data() + arg.size(), v).ec == std::errc();
    if (!read || v < lo || v > hi) {
      fail(fmt::format("{}: expected a whole number from {} to {}, got {}", kind, lo, hi, quote(arg)));
    }
    return static_cast<int>(v);
  };
  auto amount = [&]() {
    double v = 0;
    const bool read = is_decimal(false) && read_decimal(arg, v);
    if (!read || !std::isfinite(v) || v < 0 || v > 1e9) {
      fail(fmt::format("{}: expected a number ≥ 0, got {}", kind, quote(arg)));
    }
    return v;
  };
  Tolerance t;
  if (kind == "abs")
    t.mode = Tolerance::Mode::Abs, t.amount = amount();
  else if (kind == "rel")
    t.mode = Tolerance::Mode::Rel, t.amount = amount();
  else if (kind == "sigfigs")
    t.mode = Tolerance::Mode::SigFigs, t.digits = whole(1, 15);
  else if (kind == "decimals")
    t.mode = Tolerance::Mode::Decimals, t.digits = whole(0, 10);
  else if (kind == "rounding") {
    t.mode = Tolerance::Mode::Rounding;
    t.digits = colon == std::string::npos ? default_decimals : whole(0, 10);
  } else {
    fail(usage);
  }
  return t;
}

Checking parse_checking(const JsonReader& checking, int decimals) {
  // Tolerances, marks and credit are plain numbers: a marking rule is not an exercise's datum.
  const JsonReader c = checking.plain();
  c.require_object({"tolerance", "required", "weights", "follow_through_credit", "repeated_mistake"});
  Checking out;
  out.given = true;
  if (c.has("tolerance")) {
    const JsonReader t = c.at("tolerance");
    out.tolerance = parse_tolerance(t.string(), decimals, c.file(), t.pointer());
  }
  if (c.has("required")) {
    const JsonReader r = c.at("required");
    const size_t n = r.array_size(1, "an array of step ids");
    if (n > kMaxRequired) r.fail(fmt::format("more than {} steps", kMaxRequired));
    out.required.emplace();
    for (size_t i = 0; i < n; ++i) out.required->push_back({r.at(i).string(), r.at(i).pointer()});
  }
  if (c.has("weights")) {
    const JsonReader w = c.at("weights");
    if (!w.value().is_object()) w.expected("an object of marks by step id");
    out.weights_pointer = w.pointer();
    for (const auto& item : w.value().items()) {
      const JsonReader r = w.at(item.key());
      const double marks = r.number_at_least(0, "a number ≥ 0");
      // Scores are shown to 3 decimals: fewer marks than 0.001 would show as "0 out of 0".
      if (marks != 0 && marks < 0.001) r.expected("0 or at least 0.001 marks (scores are shown to 3 decimals)");
      out.weights.push_back({{item.key(), r.pointer()}, marks});
    }
  }
  if (c.has("follow_through_credit")) {
    out.follow_through_credit = c.at("follow_through_credit").number_between(0, 1, "a number from 0 to 1");
  }
  if (c.has("repeated_mistake")) {
    const JsonReader r = c.at("repeated_mistake");
    const std::string rule = r.string();
    if (rule != "once" && rule != "every") r.expected("\"once\" or \"every\"");
    out.repeated_once = rule == "once";
  }
  return out;
}

}  // namespace shadestep
