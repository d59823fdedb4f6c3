#include "format_number.hpp"

#include "shortest_decimal.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mp {

namespace {

__extension__ using u128 = unsigned __int128;

// Fixed form when the shortest digits written out in full stay this short (with the sign), else
// exponent form, unless the fixed form is no longer than that (see format_number_to).
constexpr int max_fixed = 20;

// "00", "01", .., "99": two digits per division by 100.
constexpr std::array<char, 200> make_digit_pairs() {
    std::array<char, 200> pairs{};
    for (int i = 0; i < 100; ++i) {
        pairs[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
        pairs[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
    }
    return pairs;
}

constexpr std::array<char, 200> digit_pairs = make_digit_pairs();

constexpr std::array<std::uint64_t, 20> make_powers_of_ten() {
    std::array<std::uint64_t, 20> powers{};
    std::uint64_t p = 1;
    for (std::uint64_t& power : powers) {
        power = p;
        p *= 10;
    }
    return powers;
}

constexpr std::array<std::uint64_t, 20> powers_of_ten = make_powers_of_ten();

// Decimal digits of v >= 1: (bit_width * 1233) >> 12 is floor(log10(2^bit_width)) (1233 / 4096
// is just below log10(2), close enough for 64 bits), the digit count or one less; one comparison
// with a power of ten decides.
int digit_count(std::uint64_t v) {
    const int guess = (std::bit_width(v) * 1233) >> 12;
    return guess + (v >= powers_of_ten[static_cast<std::size_t>(guess)] ? 1 : 0);
}

void write_pair(char* p, std::uint32_t v) { // v < 100
    std::memcpy(p, &digit_pairs[2 * v], 2);
}

// Exactly eight digits of v < 10^8 at p (leading zeros too), two at a time from the top, by fixed
// point: with m = ceil(2^57 / 10^6), v * m / 2^57 = v / 10^6 + v * e with 0 <= v * e < 10^8 * 2^-57
// < 7e-10, so the integer part is v's top two digits and each multiplication of the fraction by 100
// (exact: 2^57 * 100 < 2^64) gives the next two; by the last pair the error has grown to below
// 7e-4, still short of the next integer. Four multiplications instead of divisions.
void write8_fixed_point(char* p, std::uint32_t v) {
    constexpr int shift = 57;
    constexpr std::uint64_t mask = (std::uint64_t{1} << shift) - 1;
    constexpr std::uint64_t m = (std::uint64_t{1} << shift) / 1000000 + 1;
    std::uint64_t y = v * m;
    write_pair(p, static_cast<std::uint32_t>(y >> shift));
    y = (y & mask) * 100;
    write_pair(p + 2, static_cast<std::uint32_t>(y >> shift));
    y = (y & mask) * 100;
    write_pair(p + 4, static_cast<std::uint32_t>(y >> shift));
    y = (y & mask) * 100;
    write_pair(p + 6, static_cast<std::uint32_t>(y >> shift));
}

// All 17 digits of v < 10^17, leading zeros included, at p.
void write17(char* p, std::uint64_t v) {
    constexpr std::uint64_t ten8 = 100000000;
    const std::uint64_t high = v / ten8; // below 10^9
    const auto top = static_cast<std::uint32_t>(high / ten8);
    p[0] = static_cast<char>('0' + top);
    write8_fixed_point(p + 1, static_cast<std::uint32_t>(high - top * ten8));
    write8_fixed_point(p + 9, static_cast<std::uint32_t>(v - high * ten8));
}

// The digits of v, all of them, ending just before `end`: eight at a time while v has more,
// then two at a time.
void write_digits(char* end, std::uint64_t v) {
    constexpr std::uint64_t ten8 = 100000000;
    while (v >= ten8) {
        end -= 8;
        write8_fixed_point(end, static_cast<std::uint32_t>(v % ten8));
        v /= ten8;
    }
    auto w = static_cast<std::uint32_t>(v);
    while (w >= 100) {
        end -= 2;
        write_pair(end, w % 100);
        w /= 100;
    }
    if (w >= 10) {
        write_pair(end - 2, w);
    } else {
        end[-1] = static_cast<char>('0' + w);
    }
}

// The exact integer x >= 2^53 (below 10^22 here), `count` digits: std::to_chars writes the fixed
// form of such an integer exactly ("1152921504606846976" for 2^60), not the shortest digits
// padded with zeros ("1152921504606847000"), since both are equally long and it is closer.
char* write_exact_integer(char* out, double x, int count) {
    int exponent = 0;
    const double fraction =
        std::frexp(x, &exponent); // x = fraction * 2^exponent, fraction in [0.5, 1)
    const auto c = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
    const u128 v = u128{c} << (exponent - 53);
    char* const end = out + count;
    constexpr std::uint64_t ten19 = 10000000000000000000u;
    if (v >> 64 == 0) {
        write_digits(end, static_cast<std::uint64_t>(v));
    } else {
        // Below 10^22: the low 19 digits in full, then the rest.
        auto low = static_cast<std::uint64_t>(v % ten19);
        char* p = end;
        for (int i = 0; i < 19; ++i) {
            *--p = static_cast<char>('0' + low % 10);
            low /= 10;
        }
        write_digits(p, static_cast<std::uint64_t>(v / ten19));
    }
    return end;
}

} // namespace

char* format_number_to(char* out, double x) {
    // The text std::to_chars gives, byte for byte: first the fixed form with room for max_fixed
    // characters, and when it does not fit, the plain (shortest of fixed and exponent) form. So:
    // fixed when it fits in max_fixed with the sign, else the shorter of the two, fixed on a tie
    // ("0.00012345678901234567", 22 characters, as long as 1.2345678901234567e-04).
    if (std::signbit(x)) *out++ = '-'; // also "-0", "-inf" and "-nan", as std::to_chars
    if (std::isnan(x)) return std::copy_n("nan", 3, out);
    if (std::isinf(x)) return std::copy_n("inf", 3, out);
    if (x == 0.0) {
        *out++ = '0';
        return out;
    }
    const double magnitude = std::fabs(x);
    const ShortestDecimal d = shortest_decimal(magnitude);
    const int n = digit_count(d.significand);
    const int point = d.exponent + n; // digits before the decimal point; 0 or less for "0.0…"
    const int fixed_chars = point <= 0 ? 2 - point + n : d.exponent >= 0 ? point : n + 1;
    const int exponent = point - 1; // of the exponent form d.ddde+XX
    const int exponent_digits = exponent >= 100 || exponent <= -100 ? 3 : 2;
    const int exponent_chars = n + (n > 1 ? 1 : 0) + 2 + exponent_digits;
    const int sign = std::signbit(x) ? 1 : 0;

    // The digits, then '0's: the copies below are of fixed sizes (single moves, no length to
    // loop on), which may write past the end of the text but stay within format_number_max_chars
    // of the caller's `out`, sign included (so 23 characters from here when there is one).
    // All 17 digits are written, so the significant ones start at digits = buffer + 16.
    char buffer[48];
    std::memset(buffer, '0', sizeof buffer);
    char* const digits = buffer + 16;
    write17(digits + n - 17, d.significand);

    if (sign + fixed_chars <= max_fixed || fixed_chars <= exponent_chars) {
        if (point <= 0) { // "0.000ddd"
            out[0] = '0';
            out[1] = '.';
            if (-point <= 4) { // 2 + 4 + 17 <= 23
                std::memset(out + 2, '0', 8);
                std::memcpy(out + 2 - point, digits, 17);
            } else {
                std::memset(out + 2, '0', static_cast<std::size_t>(-point));
                std::memcpy(out + 2 - point, digits, static_cast<std::size_t>(n));
            }
            return out + 2 - point + n;
        }
        if (d.exponent >= 0) { // "ddd000", exact above 2^53
            if (magnitude >= 0x1p53) return write_exact_integer(out, magnitude, point);
            std::memcpy(out, digits, 16); // below 2^53: at most 16 digits with the zeros
            return out + point;
        }
        // "ddd.ddd"
        if (point <= 6) { // 6 + 1 + 16 <= 23
            std::memcpy(out, digits, 8);
            out[point] = '.';
            std::memcpy(out + point + 1, digits + point, 16);
        } else {
            std::memcpy(out, digits, 16);
            out[point] = '.';
            std::memcpy(out + point + 1, digits + point, static_cast<std::size_t>(n - point));
        }
        return out + 1 + n;
    }
    // "d.ddde-XX" / "de+XXX"
    out[0] = digits[0];
    out[1] = '.';
    std::memcpy(out + 2, digits + 1, 16);
    char* p = n > 1 ? out + 1 + n : out + 1;
    *p++ = 'e';
    *p++ = exponent < 0 ? '-' : '+';
    const int e = exponent < 0 ? -exponent : exponent;
    if (e >= 100) *p++ = static_cast<char>('0' + e / 100);
    std::memcpy(p, &digit_pairs[static_cast<std::size_t>(2 * (e % 100))], 2);
    return p + 2;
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
