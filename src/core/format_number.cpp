#include "format_number.hpp"

#include <charconv>

namespace mp {

std::string format_number(double x) {
    // The shortest digits that read back as the same double, written out in full when that stays
    // short ("0.0001", "1000000") and in exponent form otherwise ("1e-300", "1e+308"), so messages
    // show numbers the way a person types them.
    constexpr std::ptrdiff_t max_fixed = 20;
    char buffer[400]; // fixed form of the largest double needs 309 digits
    const auto fixed = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed);
    if (fixed.ec == std::errc() && fixed.ptr - buffer <= max_fixed)
        return std::string(buffer, fixed.ptr);
    const auto shortest = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, shortest.ptr);
}

} // namespace mp
