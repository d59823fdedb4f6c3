// Numbers in messages and files: the shortest text that reads back as the same double ("0.3",
// not "0.29999999999999999"), so an error shows exactly the value the user wrote and a file
// holds exactly the value computed.
#pragma once

#include <cstddef>
#include <string>

namespace mp {

// Shortest round-trip digits, in full when that takes at most 20 characters ("0.0001",
// "1000000000000"), else with an exponent ("1e-300"); "inf", "-inf" and "nan" when not finite.
std::string format_number(double x);

// The same text written to `out`, which must have room for format_number_max_chars; returns the
// end of what was written (no terminating NUL). No allocation: for CSV rows (sample_csv.hpp).
inline constexpr std::size_t format_number_max_chars = 24; // "-2.2250738585072014e-308"
char* format_number_to(char* out, double x);

} // namespace mp
