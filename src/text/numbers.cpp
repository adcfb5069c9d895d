#include "text/numbers.h"

#include <fast_float/fast_float.h>
#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace shadestep {

namespace {

// The exponent of a number written in scientific notation, from its 'e' at e: a sign
// and two or three digits.
int exponent_at(const char* e, const char* end) {
  int n = 0;
  for (const char* p = e + 2; p < end; ++p) n = n * 10 + (*p - '0');
  return e[1] == '-' ? -n : n;
}

// a·b exactly, as hi + lo (Dekker's product, or one fused multiply-add where it is fast).
void two_product(double a, double b, double& hi, double& lo) {
  hi = a * b;
#ifdef FP_FAST_FMA
  lo = std::fma(a, b, -hi);
#else
  const double split = 134217729.0;  // 2^27 + 1
  const double ca = split * a, a_hi = ca - (ca - a), a_lo = a - a_hi;
  const double cb = split * b, b_hi = cb - (cb - b), b_lo = b - b_hi;
  lo = ((a_hi * b_hi - hi) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo;
#endif
}

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr unsigned long long kPow10Int[] = {1ULL,
                                            10ULL,
                                            100ULL,
                                            1000ULL,
                                            10000ULL,
                                            100000ULL,
                                            1000000ULL,
                                            10000000ULL,
                                            100000000ULL,
                                            1000000000ULL,
                                            10000000000ULL,
                                            100000000000ULL,
                                            1000000000000ULL,
                                            10000000000000ULL,
                                            100000000000000ULL,
                                            1000000000000000ULL};

// round(|x|·10^decimals) as format_fixed rounds it, without a string where that is exact:
// the 15 significant digits format_fixed starts from are M = |x|·10^p rounded to the
// nearest integer (p = 14 − the exponent of x), found exactly from the product's rounding
// error. A tie at the 15th digit, digits that round up into a 16th, and values outside the
// range where 10^p and the result are exact doubles are left to the string (false).
bool round_fast(double x, int decimals, unsigned long long& n) {
  const double a = std::fabs(x);
  if (!(a >= 1e-8 && a < 1e14) || decimals < 0 || decimals > 22) return false;
  // The decimal exponent from the binary one: a = f·2^e with 1 ≤ f < 2, so floor(log10 a) is
  // floor(e·log10 2) or one more (log10 2 ≈ 1233/4096); the loop below puts a guess one off right.
  const int binary = std::ilogb(a);
  int exponent = binary >= 0 ? (binary * 1233) / 4096 : -((-binary * 1233 + 4095) / 4096);
  for (int tries = 0; tries < 3; ++tries) {
    const int p = 14 - exponent;
    if (p > 22) {  // a ≥ 1e-8 puts the exponent at −8 or more: the guess was one low
      ++exponent;
      continue;
    }
    if (p < 0) return false;
    double hi, lo;
    two_product(a, kPow10[p], hi, lo);
    if (hi < 1e14 || (hi == 1e14 && lo < 0)) {  // a < 10^exponent: the exponent is one less
      --exponent;
      continue;
    }
    double m = std::nearbyint(hi);
    const double rest = (hi - m) + lo;  // hi − m is exact: m is the integer nearest hi (hi itself from 2^52)
    if (rest == 0.5 || rest == -0.5) return false;  // a tie, or too close to tell
    if (rest > 0.5) m += 1;
    if (rest < -0.5) m -= 1;
    if (m >= 1e15) {  // the exponent is one more, or the digits carry into a 16th: left to the string
      ++exponent;
      continue;
    }
    // m holds the 15 digits; keep those down to 10^-decimals, rounding half up.
    const auto digits = static_cast<unsigned long long>(m);
    const int drop = p - decimals;
    if (drop > 15) {
      n = 0;
    } else if (drop > 0) {
      n = (digits + 5 * kPow10Int[drop - 1]) / kPow10Int[drop];
    } else {
      if (-drop > 3) return false;  // n past 2^53
      n = digits * kPow10Int[-drop];
    }
    return n < (1ULL << 53);
  }
  return false;
}

// Writes the integer round(|x|·10^decimals), the digits then `zeros` zeros, with the
// decimal point put in: a 0 before it where the integer has no more digits than decimals,
// and a minus sign where x is negative and the number printed is not 0.
void place_point(std::string& out, bool negative, std::string_view digits, int zeros, int decimals) {
  const bool zero = std::all_of(digits.begin(), digits.end(), [](char c) { return c == '0'; });
  const int length = static_cast<int>(digits.size()) + zeros;
  if (zeros == 0 && decimals >= 0 && decimals < 24 && digits.size() < 24) {
    // The usual number, a few digits: written in a buffer, appended once. The digits, after
    // the zeros that give a short integer a digit before the point, and the point put in
    // before the last `decimals` of them.
    char body[48];
    const int pad = length <= decimals ? decimals + 1 - length : 0;
    std::memset(body, '0', static_cast<size_t>(pad));
    std::memcpy(body + pad, digits.data(), digits.size());
    const int size = pad + length, whole = size - decimals;
    char text[56];
    char* p = text;
    if (negative && !zero) *p++ = '-';
    std::memcpy(p, body, static_cast<size_t>(whole));
    p += whole;
    if (decimals > 0) {
      *p++ = '.';
      std::memcpy(p, body + whole, static_cast<size_t>(decimals));
      p += decimals;
    }
    out.append(text, static_cast<size_t>(p - text));
    return;
  }
  if (negative && !zero) out += '-';
  if (length <= decimals) out.append(static_cast<size_t>(decimals + 1 - length), '0');
  out += digits;
  out.append(static_cast<size_t>(zeros), '0');
  if (decimals > 0) out.insert(out.end() - decimals, '.');
}

// format_fixed through the decimal digits of x, for any finite x and places.
void append_fixed_digits(std::string& out, double x, int decimals) {
  // 15 significant digits, correctly rounded: d.dddddddddddddde±XX. fmt writes the C
  // locale's point whatever the process's locale, allocates nothing, and is the same on
  // every build (emscripten's libc++ has no floating-point to_chars).
  char sci[32];
  const char* end = fmt::format_to_n(sci, sizeof sci, FMT_COMPILE("{:.14e}"), std::fabs(x)).out;
  char digits[15];
  digits[0] = sci[0];
  std::memcpy(digits + 1, sci + 2, 14);
  const int exponent = exponent_at(sci + 16, end);
  // digits[i] has place value 10^(exponent - i); keep places down to 10^-decimals.
  const int keep = exponent + 1 + decimals;  // how many leading digits survive
  // The integer round(|x|·10^decimals) is the n digits from `first`, then `zeros` zeros.
  char kept[16];
  char* first = kept + 1;  // kept[0] is room for a carry into a new digit
  int n = 1, zeros = 0;
  if (keep <= 0) {
    // Everything is below the last kept place; only a leading digit ≥ 5 at exactly the
    // next place can round up.
    *first = (keep == 0 && digits[0] >= '5') ? '1' : '0';
  } else {
    n = std::min(keep, 15);
    zeros = keep - n;
    std::memcpy(first, digits, static_cast<size_t>(n));
    if (keep < 15 && digits[keep] >= '5') {
      int i = n - 1;
      while (i >= 0 && first[i] == '9') first[i--] = '0';
      if (i >= 0) {
        ++first[i];
      } else {
        *--first = '1';
        ++n;
      }
    }
  }
  place_point(out, x < 0, std::string_view(first, static_cast<size_t>(n)), zeros, decimals);
}

}  // namespace

void append_fixed(std::string& out, double x, int decimals) {
  if (!std::isfinite(x)) {
    out += x != x ? "nan" : (x > 0 ? "\\infty" : "-\\infty");
    return;
  }
  unsigned long long n;
  if (!round_fast(x, decimals, n)) return append_fixed_digits(out, x, decimals);
  char digits[24];
  const char* end = std::to_chars(digits, digits + sizeof digits, n).ptr;
  place_point(out, x < 0, std::string_view(digits, static_cast<size_t>(end - digits)), 0, decimals);
}

std::string format_fixed(double x, int decimals) {
  std::string out;
  append_fixed(out, x, decimals);
  return out;
}

double round_to(double x, int decimals) {
  if (!std::isfinite(x)) return x;
  unsigned long long n;
  if (round_fast(x, decimals, n)) {
    if (n == 0) return 0;                                        // never −0, as format_fixed prints none
    const double v = static_cast<double>(n) / kPow10[decimals];  // exact operands: correctly rounded
    return x < 0 ? -v : v;
  }
  // Otherwise through the string, read in the C locale (strtod would read "4,25" under de_DE
  // and stop at the ".").
  std::string text;
  append_fixed_digits(text, x, decimals);
  double value = 0;
  // Rounded up past the largest double (only DBL_MAX itself can be): it stays as it was.
  if (!read_decimal(text, value)) return x;
  return value;
}

void append_given(std::string& out, double x) {
  if (x == 0) {
    out += '0';  // never "-0"
    return;
  }
  // A whole number below 10^15 (the 2 of 2(N·L)N) is its digits: any decimal with fewer
  // significant digits is at least 1 away, and doubles there are at most 1 apart.
  if (std::fabs(x) < 1e15 && x == std::trunc(x)) {
    char digits[24];
    const char* end = std::to_chars(digits, digits + sizeof digits, static_cast<long long>(x)).ptr;
    out.append(digits, static_cast<size_t>(end - digits));
    return;
  }
  // A decimal of a few places, as problems give them (0.15, -36.5, 1.732): m/10^k for the
  // least k at which m = round(|x|·10^k) reads back as |x| (m and 10^k are exact doubles, so
  // the quotient is the double nearest m/10^k). While |x|·10^k < 2^48, a decimal of fewer
  // places that read back as x would have been found at its own k, and no other of k or k + 1
  // places is within the half-spacing of doubles around x: m is the shortest.
  const double a = std::fabs(x);
  for (int k = 1; k <= 9 && a * kPow10[k] < 0x1p48; ++k) {
    const double m = std::nearbyint(a * kPow10[k]);
    if (m / kPow10[k] != a) continue;
    char digits[24];
    const int n =
        static_cast<int>(std::to_chars(digits, digits + sizeof digits, static_cast<long long>(m)).ptr - digits);
    if (x < 0) out += '-';
    if (n <= k) {
      out += "0.";
      out.append(static_cast<size_t>(k - n), '0');
      out.append(digits, static_cast<size_t>(n));
    } else {
      out.append(digits, static_cast<size_t>(n - k));
      out += '.';
      out.append(digits + (n - k), static_cast<size_t>(k));
    }
    return;
  }
  // Otherwise the shortest decimal that reads back as x (fmt's, which writes it as digits
  // with a point, or with an exponent: 1.5e-07), its point placed here, as a problem sheet
  // writes 0.00001, not 1e-05.
  char shortest[32];
  const char* end = fmt::format_to_n(shortest, sizeof shortest, FMT_COMPILE("{}"), x).out;
  const char* p = shortest;
  if (*p == '-') out += *p++;
  if (*p == 'i' || *p == 'n') {  // inf or nan
    out.append(p, end);
    return;
  }
  char digits[24];  // the significant digits, without the point or leading zeros (17 at most)
  int n = 0, integer_digits = 0;
  bool after_point = false;
  for (; p < end && *p != 'e'; ++p) {
    if (*p == '.') {
      after_point = true;
    } else if (n == 0 && *p == '0') {
      if (after_point) --integer_digits;
    } else {
      digits[n++] = *p;
      if (!after_point) ++integer_digits;
    }
  }
  if (p < end) integer_digits += exponent_at(p, end);
  while (n > 1 && digits[n - 1] == '0') --n;  // 1e+20 may be written 100000000000000000000
  if (integer_digits <= 0) {
    out += "0.";
    out.append(static_cast<size_t>(-integer_digits), '0');
    out.append(digits, static_cast<size_t>(n));
  } else if (integer_digits >= n) {
    out.append(digits, static_cast<size_t>(n));
    out.append(static_cast<size_t>(integer_digits - n), '0');
  } else {
    out.append(digits, static_cast<size_t>(integer_digits));
    out += '.';
    out.append(digits + integer_digits, static_cast<size_t>(n - integer_digits));
  }
}

bool read_decimal(std::string_view text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  double x = 0;
  const auto [end, error] = fast_float::from_chars(first, last, x);
  if (error != std::errc() || end != last) return false;
  // fast_float 3.9 reads a number beyond the doubles as infinity or 0 and does not say so.
  if (std::isinf(x) && std::none_of(first, last, [](char c) { return c == 'i' || c == 'I'; })) return false;
  if (x == 0) {
    const char* e = std::find_if(first, last, [](char c) { return c == 'e' || c == 'E'; });
    if (std::any_of(first, e, [](char c) { return c >= '1' && c <= '9'; })) return false;
  }
  value = x;
  return true;
}

int decimals_written(std::string_view text) {
  size_t e = text.find_first_of("eE");
  const std::string_view mantissa = text.substr(0, e);
  long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view x = text.substr(e + 1);
    bool negative = false;
    if (!x.empty() && (x[0] == '+' || x[0] == '-')) negative = x[0] == '-', x.remove_prefix(1);
    for (char c : x) exponent = std::min(exponent * 10 + (c - '0'), 400L);
    if (negative) exponent = -exponent;
  }
  const size_t point = mantissa.find('.');
  const long after = point == std::string_view::npos ? 0 : static_cast<long>(mantissa.size() - point - 1);
  return static_cast<int>(std::clamp(after - exponent, 0L, 400L));
}

double half_unit(int places) { return 0.5 * std::pow(10.0, -places); }

std::string format_given(double x) {
  std::string out;
  append_given(out, x);
  return out;
}

}  // namespace shadestep
