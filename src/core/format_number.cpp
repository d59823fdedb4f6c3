#include "format_number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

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

namespace {

// "12.3400" -> "12.34", "4.000" -> "4"; in "1.500e+09" only the mantissa is trimmed.
std::string trim_zeros(std::string text) {
    const std::size_t exponent = text.find('e');
    std::string mantissa = text.substr(0, exponent);
    const std::string tail = exponent == std::string::npos ? "" : text.substr(exponent);
    if (mantissa.find('.') != std::string::npos) {
        mantissa.erase(mantissa.find_last_not_of('0') + 1);
        if (mantissa.back() == '.') mantissa.pop_back();
    }
    if (mantissa == "-0") mantissa = "0";
    return mantissa + tail;
}

} // namespace

std::string format_readable(double x, int significant) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0.0 ? "inf" : "-inf";
    significant = std::clamp(significant, 1, 15);
    const double magnitude = std::fabs(x);
    if (magnitude == 0.0) return "0";
    char buffer[64];
    if (magnitude >= 1e9 || magnitude < 1e-6) {
        const auto r = std::to_chars(buffer, buffer + sizeof buffer, x,
                                     std::chars_format::scientific, significant - 1);
        return trim_zeros(std::string(buffer, r.ptr));
    }
    // Digits after the point that leave `significant` in all (a value that rounds up to the next
    // power of ten, 9.9996 -> "10", just shows one digit more before the zeros are trimmed).
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
    const int decimals = std::max(0, significant - 1 - exponent);
    const auto r =
        std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals);
    return trim_zeros(std::string(buffer, r.ptr));
}

} // namespace mp
