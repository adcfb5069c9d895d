// The one way numbers are rounded and printed, so every renderer agrees to the digit.
#pragma once

#include <string>
#include <string_view>

namespace shadestep {

// x rounded to `decimals` places, half away from zero, as a decimal string ("-0.21", "4.20").
// Rounding is done on the decimal digits of x (to 15 significant figures), so a value a
// person computes as 4.525 rounds to 4.53 even though the double nearest to it is 4.52499….
std::string format_fixed(double x, int decimals);
// The same, appended to out: formulas and tables are written into one buffer.
void append_fixed(std::string& out, double x, int decimals);

// The value of format_fixed(x, decimals): what a person who writes the rounded number carries.
double round_to(double x, int decimals);

// A given number as the problem wrote it: the shortest decimal that reads back as x,
// in fixed notation (0.00001, never 1e-05).
std::string format_given(double x);
void append_given(std::string& out, double x);

// The decimal places a number is written with: "2.46" 2, "86.00" 2, "86" 0, "1.5e-3" 4,
// "12e2" 0 (a whole number). The text is a decimal number read_decimal reads.
int decimals_written(std::string_view text);

// Half a unit of the last place a number written with `places` decimals holds: 0.005 for 2.
// What a student's written number stands for is every number within that of it, since every
// such number rounds to it.
double half_unit(int places);

// Reads the whole of text as a decimal number ("4.25", "-1e-3"; the C locale's point whatever
// the process's locale, as std::from_chars): false when it is not one, or is beyond the range
// of doubles (a non-zero number that reads as 0 or infinity). Through fast_float, the same
// on every build (emscripten's libc++ has no floating-point from_chars).
bool read_decimal(std::string_view text, double& value);

}  // namespace shadestep
