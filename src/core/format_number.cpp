#include "format_number.hpp"

#include <charconv>

namespace mp {

namespace {

// Fixed form when the shortest digits written out in full stay this short, else exponent form.
constexpr std::ptrdiff_t max_fixed = 20;

} // namespace

char* format_number_to(char* out, double x) {
    // The shortest digits that read back as the same double, written out in full when that stays
    // short ("0.0001", "1000000") and in exponent form otherwise ("1e-300", "1e+308"), so numbers
    // read the way a person types them. The fixed attempt is bounded by max_fixed: a longer fixed
    // form fails with value_too_large and the exponent form (at most 24 characters) is used.
    const auto fixed = std::to_chars(out, out + max_fixed, x, std::chars_format::fixed);
    if (fixed.ec == std::errc()) return fixed.ptr;
    return std::to_chars(out, out + format_number_max_chars, x).ptr;
}

std::string format_number(double x) {
    char buffer[format_number_max_chars];
    return std::string(buffer, format_number_to(buffer, x));
}

} // namespace mp
