// The compile-time Gauss-Legendre rules behind the exact arc length (and the test reference).
#include "core/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

template <class T, std::size_t Half>
T integrate_monomial(const gauss_legendre::HalfRule<T, Half>& rule, int power) {
    T sum = 0;
    for (std::size_t j = 0; j < Half; ++j) {
        sum += rule.w[j] * (std::pow(rule.x[j], power) + std::pow(-rule.x[j], power));
    }
    return sum;
}

TEST(ArcLengthGaussLegendre, EightPointRuleMatchesTheTabulatedValues) {
    // Abramowitz & Stegun, table 25.4 (n = 8), to one ulp (x[3] lies within 5e-20 of a tie
    // between two doubles, closer than long double can resolve).
    constexpr double ulp = 1.2e-16;
    constexpr auto rule = gauss_legendre::half_rule<double, 8>();
    EXPECT_NEAR(rule.x[0], 0.183434642495649805, ulp);
    EXPECT_NEAR(rule.x[1], 0.525532409916328986, ulp);
    EXPECT_NEAR(rule.x[2], 0.796666477413626740, ulp);
    EXPECT_NEAR(rule.x[3], 0.960289856497536232, ulp);
    EXPECT_NEAR(rule.w[0], 0.362683783378361983, ulp);
    EXPECT_NEAR(rule.w[1], 0.313706645877887287, ulp);
    EXPECT_NEAR(rule.w[2], 0.222381034453374471, ulp);
    EXPECT_NEAR(rule.w[3], 0.101228536290376259, ulp);
}

TEST(ArcLengthGaussLegendre, TwoPointRuleIsOneOverRootThree) {
    constexpr auto rule = gauss_legendre::half_rule<double, 2>();
    // 1 / sqrt(3) = 0.57735026918962576451...; 1.0 / std::sqrt(3.0) rounds twice and is 1 ulp off.
    EXPECT_NEAR(rule.x[0], 0.57735026918962576451, 1e-17);
    EXPECT_NEAR(rule.w[0], 1.0, 2e-16);
}

TEST(ArcLengthGaussLegendre, RulesAreExactUpToDegreeTwoNMinusOne) {
    // integral_{-1}^{1} x^k = 2 / (k + 1) for even k, 0 for odd k (odd powers cancel by symmetry).
    constexpr auto r8 = gauss_legendre::half_rule<double, 8>();
    constexpr auto r20 = gauss_legendre::half_rule<long double, 20>();
    for (int k = 0; k <= 14; k += 2) {
        EXPECT_NEAR(integrate_monomial(r8, k), 2.0 / (k + 1), 4e-16) << "degree " << k;
    }
    for (int k = 0; k <= 38; k += 2) {
        EXPECT_NEAR(static_cast<double>(integrate_monomial(r20, k) - 2.0L / (k + 1)), 0.0, 1e-18)
            << "degree " << k;
    }
    // Degree 2n is no longer exact: the rule really has n points.
    EXPECT_GT(std::abs(integrate_monomial(r8, 16) - 2.0 / 17.0), 1e-6);
}

} // namespace
} // namespace mp
