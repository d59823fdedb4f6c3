// Gauss-Legendre nodes and weights on [-1, 1], computed at compile time in long double by Newton
// iteration on the Legendre polynomial P_n, then rounded once to the requested type. An n-point
// rule integrates polynomials of degree 2n - 1 exactly; for a function analytic inside the
// Bernstein ellipse E_rho of the interval its error falls like rho^(-2n).
#pragma once

#include <array>
#include <cstddef>

namespace mp::gauss_legendre {

// The positive half of a symmetric rule: nodes x_j in (0, 1] with weights w_j; the rule is
//   integral_{-1}^{1} f ~= sum_j w_j (f(x_j) + f(-x_j)) (+ w_0 f(0) when n is odd, not used here).
template <class T, std::size_t Half>
struct HalfRule {
    std::array<T, Half> x{};
    std::array<T, Half> w{};
};

namespace detail {

// cos on [0, pi] by its Taylor series: only a starting guess for Newton, so a few ulps are fine.
constexpr long double cos_guess(long double a) {
    long double term = 1.0L;
    long double sum = 1.0L;
    for (int k = 1; k < 40; ++k) {
        term *= -a * a / static_cast<long double>((2 * k - 1) * (2 * k));
        sum += term;
    }
    return sum;
}

// P_n(x) and P_n'(x) by the three-term recurrence.
constexpr void legendre(int n, long double x, long double& p, long double& dp) {
    long double p0 = 1.0L;
    long double p1 = x;
    for (int k = 2; k <= n; ++k) {
        const long double pk = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = pk;
    }
    p = p1;
    dp = n * (x * p1 - p0) / (x * x - 1.0L);
}

} // namespace detail

// Even n only (every rule used here is even), computed in long double.
template <class T, int N>
constexpr HalfRule<T, N / 2> half_rule() {
    static_assert(N >= 2 && N % 2 == 0, "even rules only");
    constexpr long double pi = 3.141592653589793238462643383279502884L;
    HalfRule<T, N / 2> rule;
    for (int j = 0; j < N / 2; ++j) {
        // Tricomi's first guess for the (j+1)-th largest root, then Newton to convergence.
        long double x = detail::cos_guess(pi * (j + 0.75L) / (N + 0.5L));
        long double p = 0.0L;
        long double dp = 0.0L;
        for (int it = 0; it < 100; ++it) {
            detail::legendre(N, x, p, dp);
            const long double step = p / dp;
            x -= step;
            if (step == 0.0L) break;
        }
        detail::legendre(N, x, p, dp);
        rule.x[static_cast<std::size_t>(N / 2 - 1 - j)] = static_cast<T>(x);
        rule.w[static_cast<std::size_t>(N / 2 - 1 - j)] =
            static_cast<T>(2.0L / ((1.0L - x * x) * dp * dp));
    }
    return rule;
}

} // namespace mp::gauss_legendre
