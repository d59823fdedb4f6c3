// The shortest decimal that reads back as a given double, by the Schubfach method (R. Giulietti,
// "The Schubfach way to render doubles", 2020-2021): the digits format_number writes.
#pragma once

#include <cstdint>

namespace mp {

// x = significand * 10^exponent, with significand not divisible by 10 (at most 17 digits).
struct ShortestDecimal {
    std::uint64_t significand = 0;
    int exponent = 0;
};

// The decimal with the fewest significant digits that reads back (round to nearest, ties to even)
// as x; when more than one has that many digits, the one closest to x, and of two equally close
// the one with the even last digit. These are the digits libstdc++'s shortest std::to_chars
// writes for x. x must be finite and > 0 (asserted; the sign, zero, inf and nan are the caller's).
// Cost: three 64x128-bit multiplications and a table look-up, no loop over digits except
// dropping trailing zeros.
ShortestDecimal shortest_decimal(double x);

} // namespace mp
