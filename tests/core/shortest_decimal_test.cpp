// Our shortest round-trip formatter (shortest_decimal + format_number_to) against the code it
// replaced, std::to_chars in the fixed form with 20 characters of room and else the plain form,
// byte for byte: the special values, every binary exponent, powers of ten, integers, the
// 20-character boundary between the two forms, millions of random bit patterns (fixed seed) and
// random short decimals; and every text reads back as the same double, bitwise.
#include "core/format_number.hpp"
#include "core/shortest_decimal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace mp {
namespace {

// The old format_number_to, kept here as the reference.
std::string reference_text(double x) {
    char buffer[format_number_max_chars];
    const auto fixed = std::to_chars(buffer, buffer + 20, x, std::chars_format::fixed);
    if (fixed.ec == std::errc()) return std::string(buffer, fixed.ptr);
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

std::string text(double x) {
    char buffer[format_number_max_chars];
    return std::string(buffer, format_number_to(buffer, x));
}

std::string hex(double x) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%a", x);
    return buffer;
}

// Compares one value; after a few failures the rest of a loop is only counted, so a broken
// formatter does not print millions of lines.
class Checker {
public:
    void operator()(double x) {
        ++m_checked;
        const std::string ours = text(x);
        const std::string theirs = reference_text(x);
        bool ok = ours == theirs;
        if (ok && std::isfinite(x)) {
            double back = 0.0;
            const auto r = std::from_chars(ours.data(), ours.data() + ours.size(), back);
            ok = r.ec == std::errc() && r.ptr == ours.data() + ours.size() &&
                 std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(x);
        }
        if (ok) return;
        if (++m_failed <= 10)
            ADD_FAILURE() << hex(x) << ": ours \"" << ours << "\", std::to_chars \"" << theirs
                          << "\"";
    }
    ~Checker() { EXPECT_EQ(m_failed, 0) << "of " << m_checked << " values"; }

private:
    long m_checked = 0;
    long m_failed = 0;
};

double from_bits(std::uint64_t bits) {
    return std::bit_cast<double>(bits);
}

TEST(ShortestDecimal, SpecialValuesReadAsBefore) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(text(0.0), "0");
    EXPECT_EQ(text(-0.0), "-0");
    EXPECT_EQ(text(inf), "inf");
    EXPECT_EQ(text(-inf), "-inf");
    EXPECT_EQ(text(nan), "nan");
    EXPECT_EQ(text(std::copysign(nan, -1.0)), "-nan");
    EXPECT_EQ(text(std::numeric_limits<double>::denorm_min()), "5e-324");
    EXPECT_EQ(text(-std::numeric_limits<double>::denorm_min()), "-5e-324");
    EXPECT_EQ(text(from_bits(0x000fffffffffffff)), "2.225073858507201e-308");
    EXPECT_EQ(text(DBL_MIN), "2.2250738585072014e-308");
    EXPECT_EQ(text(DBL_MAX), "1.7976931348623157e+308");
    EXPECT_EQ(text(-DBL_MAX), "-1.7976931348623157e+308");
    EXPECT_EQ(text(1.0), "1");
    EXPECT_EQ(text(0.3), "0.3");
    EXPECT_EQ(text(1.5e-7), "0.00000015");
    EXPECT_EQ(text(0x1p-20), "9.5367431640625e-07"); // 19 characters against 22 in full
    Checker check;
    for (const double x : {0.0, -0.0, inf, -inf, nan, std::copysign(nan, -1.0), DBL_MIN, DBL_MAX,
                           DBL_EPSILON, std::numeric_limits<double>::denorm_min(),
                           from_bits(0x000fffffffffffff), from_bits(0x0010000000000001)}) {
        check(x);
        check(-x);
    }
}

TEST(ShortestDecimal, EveryBinaryExponent) {
    // Every exponent with the smallest, the largest and a few other significands, both signs:
    // fraction 0 is the case where the binade below is twice as dense.
    Checker check;
    for (std::uint64_t biased = 0; biased < 2047; ++biased)
        for (const std::uint64_t fraction :
             {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{3},
              std::uint64_t{0x8000000000000}, std::uint64_t{0xfffffffffffff},
              std::uint64_t{0xffffffffffffe}, std::uint64_t{0x5555555555555}}) {
            const double x = from_bits(biased << 52 | fraction);
            check(x);
            check(-x);
        }
}

TEST(ShortestDecimal, PowersOfTenAndTheirNeighbours) {
    Checker check;
    char buffer[16];
    for (int e = -323; e <= 308; ++e) {
        std::snprintf(buffer, sizeof buffer, "1e%d", e);
        double p = 0.0;
        std::from_chars(buffer, buffer + sizeof buffer, p);
        for (const double x : {p, std::nextafter(p, 0.0), std::nextafter(p, DBL_MAX)}) {
            check(x);
            check(-x);
        }
    }
    EXPECT_EQ(text(1e19), "10000000000000000000");
    EXPECT_EQ(text(-1e19), "-1e+19");
    EXPECT_EQ(text(1e20), "1e+20");
    EXPECT_EQ(text(1e-5), "0.00001");
    EXPECT_EQ(text(1e-18), "0.000000000000000001");
    EXPECT_EQ(text(1e-19), "1e-19");
}

TEST(ShortestDecimal, SmallSubnormalsOneByOne) {
    // Where the significand has only a few digits, so the multiple of 10^(k+1) is decided on
    // one- and two-digit numbers ("1e-323" rather than "9.9e-324"), every one up to 2^17.
    Checker check;
    for (std::uint64_t c = 1; c <= (1u << 17); ++c)
        check(from_bits(c));
}

TEST(ShortestDecimal, Integers) {
    // All up to 2^20, then random ones up to 2^53 and every 2^k and its neighbours, and beyond
    // 2^53 where the fixed form is the exact integer ("1152921504606846976" for 2^60).
    Checker check;
    for (int i = 0; i <= (1 << 20); ++i)
        check(static_cast<double>(i));
    std::mt19937_64 random(13);
    for (int i = 0; i < 200000; ++i)
        check(static_cast<double>(random() >> (11 + random() % 40)));
    for (int k = 0; k <= 80; ++k)
        for (const double d : {-1.0, 0.0, 1.0}) {
            check(std::ldexp(1.0, k) + d);
            check(-(std::ldexp(1.0, k) + d));
        }
    EXPECT_EQ(text(9007199254740992.0), "9007199254740992");
    EXPECT_EQ(text(0x1p60), "1152921504606846976");
    EXPECT_EQ(text(-0x1p60), "-1152921504606846976");
    EXPECT_EQ(text(0x1p66), "73786976294838206464");
    EXPECT_EQ(text(0x1p70), "1180591620717411303424"); // 22 characters, as long as 1.18...e+21
}

TEST(ShortestDecimal, AMidpointBelongsToTheEvenNeighbourOnly) {
    // Decimals that lie exactly half-way between two doubles, D = m * 5^e * 2^j with m * 5^e odd
    // and 54 bits long, like 10^23: the neighbour with the even significand reads D back, so
    // "1e+23" is its shortest text; the odd one does not ("1.0000000000000001e+23").
    Checker check;
    std::mt19937_64 random(23);
    std::uint64_t p5 = 1;
    for (int e = 0; e <= 23; ++e, p5 *= 5) {
        const std::uint64_t m_min = ((std::uint64_t{1} << 53) + p5 - 1) / p5;
        const std::uint64_t m_max = ((std::uint64_t{1} << 54) - 1) / p5;
        for (int i = 0; i < 200; ++i) {
            const std::uint64_t m = (m_min + random() % (m_max - m_min + 1)) | 1;
            const std::uint64_t odd = m * p5;
            if (odd >> 53 != 1) continue;
            for (int j = 0; j <= 40; ++j) {
                check(std::ldexp(static_cast<double>(odd - 1), j));
                check(std::ldexp(static_cast<double>(odd + 1), j));
            }
        }
    }
    EXPECT_EQ(text(1e23), "1e+23");
    EXPECT_EQ(text(std::nextafter(1e23, DBL_MAX)), "1.0000000000000001e+23");
}

TEST(ShortestDecimal, TheBoundaryBetweenFixedAndExponentForm) {
    // Values whose fixed form is near 20 characters: large integers with few and many digits,
    // small fractions with up to 17 digits, both signs.
    Checker check;
    std::mt19937_64 random(20);
    std::uniform_int_distribution<int> digits(1, 17);
    std::uniform_int_distribution<int> exponent(-24, 23);
    char buffer[48];
    for (int i = 0; i < 300000; ++i) {
        const int n = digits(random);
        const int e = exponent(random);
        std::uint64_t significand = 1 + random() % 9;
        for (int j = 1; j < n; ++j)
            significand = significand * 10 + random() % 10;
        const int length = std::snprintf(buffer, sizeof buffer, "%llue%d",
                                         static_cast<unsigned long long>(significand), e - n + 1);
        double x = 0.0;
        std::from_chars(buffer, buffer + length, x);
        check(x);
        check(-x);
        check(std::nextafter(x, 0.0));
    }
    EXPECT_EQ(text(0.00012345678901234567), "0.00012345678901234567"); // tie: the fixed form
    EXPECT_EQ(text(1.2345678901234568e21), "1234567890123456774144");
    EXPECT_EQ(text(1.2345678901234568e22), "1.2345678901234568e+22");
    EXPECT_EQ(text(12345678901234567890.0), "12345678901234567168");
    // 21 characters with the sign, but no longer than 1.2345678901234567e+19: still fixed.
    EXPECT_EQ(text(-12345678901234567890.0), "-12345678901234567168");
}

TEST(ShortestDecimal, RandomBitPatterns) {
    Checker check;
    std::mt19937_64 random(42);
    for (int i = 0; i < 3000000; ++i)
        check(from_bits(random()));
}

TEST(ShortestDecimal, RandomShortDecimalsComeBackAsWritten) {
    // "0.3", "1.5e-7": a decimal of at most 15 digits reads as a double whose shortest form has
    // no more digits, and here they are the same digits (15 digits always survive a double).
    Checker check;
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int> digits(1, 15);
    std::uniform_int_distribution<int> exponent(-307, 307); // normal doubles, 15 digits kept
    char buffer[48];
    int wrong_digits = 0;
    for (int i = 0; i < 1000000; ++i) {
        const int n = digits(random);
        std::uint64_t significand = 1 + random() % 9;
        for (int j = 1; j < n; ++j)
            significand = significand * 10 + random() % 10;
        while (significand % 10 == 0)
            significand /= 10;
        const int e = exponent(random) - n + 1;
        const int length = std::snprintf(buffer, sizeof buffer, "%llue%d",
                                         static_cast<unsigned long long>(significand), e);
        double x = 0.0;
        ASSERT_EQ(std::from_chars(buffer, buffer + length, x).ec, std::errc()) << buffer;
        check(x);
        const ShortestDecimal d = shortest_decimal(x);
        if ((d.significand != significand || d.exponent != e) && ++wrong_digits <= 10)
            ADD_FAILURE() << buffer << " came back as " << d.significand << "e" << d.exponent;
    }
    EXPECT_EQ(wrong_digits, 0);
}

TEST(ShortestDecimal, SignificandHasNoTrailingZerosAndAtMost17Digits) {
    std::mt19937_64 random(5);
    int bad = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = std::fabs(from_bits(random()));
        if (!std::isfinite(x) || x == 0.0) continue;
        const ShortestDecimal d = shortest_decimal(x);
        if ((d.significand % 10 == 0 || d.significand >= 100000000000000000u) && ++bad <= 10)
            ADD_FAILURE() << hex(x) << ": " << d.significand << "e" << d.exponent;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(shortest_decimal(1000.0).significand, 1u);
    EXPECT_EQ(shortest_decimal(1000.0).exponent, 3);
    EXPECT_EQ(shortest_decimal(0.3).significand, 3u);
    EXPECT_EQ(shortest_decimal(0.3).exponent, -1);
    EXPECT_EQ(shortest_decimal(5e-324).significand, 5u);
    EXPECT_EQ(shortest_decimal(5e-324).exponent, -324);
}

} // namespace
} // namespace mp
