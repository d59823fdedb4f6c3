// Numbers as text, in two forms and only these two:
//   format_number   for files and error messages: the shortest text that reads back as the same
//                   double ("0.3", not "0.29999999999999999"), so an error shows exactly the value
//                   the user wrote, and a file holds exactly the value computed;
//   format_readable for the editor's read-outs (status bar, panels, plots): a fixed number of
//                   significant digits, so nothing on screen is 17 digits long.
#pragma once

#include <cstddef>
#include <string>

namespace mp {

// Shortest round-trip digits, in full when that takes at most 20 characters ("0.0001",
// "1000000000000"), else with an exponent ("1e-300") unless that is no shorter; "inf", "-inf" and
// "nan" ("-nan" with the sign bit) when not finite, "-0" for negative zero. Byte for byte what
// std::to_chars writes (fixed, else plain), with our own digit generation (shortest_decimal.hpp).
std::string format_number(double x);

// `significant` digits (clamped to [1, 15]) in fixed notation with trailing zeros dropped:
// 23.5213 -> "23.52", 4.0 -> "4", -0.000123456 -> "-0.0001235", 1234567 -> "1234567".
// Magnitudes >= 1e9 or below 1e-6 use an exponent ("1.235e+09", "2.5e-07"); a value that rounds
// to zero reads "0" (never "-0"); "inf", "-inf", "nan" when not finite. Not for files: it does
// not round-trip.
std::string format_readable(double x, int significant = 4);

// The same text written to `out`, which must have room for format_number_max_chars (all of which
// it may overwrite, past the text too); returns the end of the text (no terminating NUL). No
// allocation: for CSV rows (sample_csv.hpp).
inline constexpr std::size_t format_number_max_chars = 24; // "-2.2250738585072014e-308"
char* format_number_to(char* out, double x);

} // namespace mp
