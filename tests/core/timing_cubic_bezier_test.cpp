// The exact cubic-bezier solver against an independent reference: bisection in long double on
// x(theta) - t (x is monotone for x1, x2 in [0, 1]) and, where x is flat, the closed form.
#include "core/timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using mp::CubicBezierProfile;

long double bezier(long double p1, long double p2, long double th) {
    const long double w = 1.0L - th;
    return 3.0L * w * w * th * p1 + 3.0L * w * th * th * p2 + th * th * th;
}

// Reference: 200 bisection steps in long double (64-bit mantissa), then y at that theta.
long double reference(const CubicBezierProfile& p, double t) {
    long double lo = 0.0L, hi = 1.0L;
    for (int i = 0; i < 200; ++i) {
        const long double mid = 0.5L * (lo + hi);
        (bezier(p.x1, p.x2, mid) < t ? lo : hi) = mid;
    }
    return bezier(p.y1, p.y2, 0.5L * (lo + hi));
}

// A finer reference for nearly flat x: the same bisection in __float128 (113-bit mantissa).
using Quad = __float128;
Quad bezier_q(Quad p1, Quad p2, Quad th) {
    const Quad w = 1 - th;
    return 3 * w * w * th * p1 + 3 * w * th * th * p2 + th * th * th;
}
double reference_quad(const CubicBezierProfile& p, double t) {
    Quad lo = 0, hi = 1;
    for (int i = 0; i < 120; ++i) {
        const Quad mid = (lo + hi) / 2;
        (bezier_q(p.x1, p.x2, mid) < Quad(t) ? lo : hi) = mid;
    }
    return static_cast<double>(bezier_q(p.y1, p.y2, (lo + hi) / 2));
}

TEST(CubicBezier, EndsAreExact) {
    const CubicBezierProfile p{0.3, -0.4, 0.7, 1.6};
    EXPECT_EQ(mp::evaluate(p, 0.0).s, 0.0);
    EXPECT_EQ(mp::evaluate(p, 1.0).s, 1.0);
    EXPECT_DOUBLE_EQ(mp::evaluate(p, 0.0).v, -0.4 / 0.3); // y1 / x1
    EXPECT_DOUBLE_EQ(mp::evaluate(p, 1.0).v, (1.0 - 1.6) / (1.0 - 0.7));
}

TEST(CubicBezier, FlatXAtHalfMatchesTheClosedForm) {
    // (1, 0, 0, 1): x - 1/2 = 4 (theta - 1/2)^3, so theta* = 1/2 + cbrt((t - 1/2) / 4) and
    // y = 3 theta^2 - 2 theta^3.
    const CubicBezierProfile p{1.0, 0.0, 0.0, 1.0};
    for (double t : {0.5, std::nextafter(0.5, 1.0), std::nextafter(0.5, 0.0), 0.5 + 1e-12,
                     0.5 - 1e-9, 0.25, 0.75, 0.01, 0.99}) {
        const long double th = 0.5L + std::cbrt((static_cast<long double>(t) - 0.5L) / 4.0L);
        const long double y = 3.0L * th * th - 2.0L * th * th * th;
        EXPECT_NEAR(mp::evaluate(p, t).s, static_cast<double>(y), 1e-12) << t;
    }
    EXPECT_EQ(mp::evaluate(p, 0.5).s, 0.5);
}

TEST(CubicBezier, FlatYAtHalf) {
    // (0, 1, 1, 0): x = 3 theta^2 - 2 theta^3 is steep at 1/2 and y is flat there.
    const CubicBezierProfile p{0.0, 1.0, 1.0, 0.0};
    EXPECT_NEAR(mp::evaluate(p, 0.5).s, 0.5, 1e-15);
    EXPECT_NEAR(mp::evaluate(p, 0.5).v, 0.0, 1e-12);
    for (double t = 0.01; t < 1.0; t += 0.0137)
        EXPECT_NEAR(mp::evaluate(p, t).s, static_cast<double>(reference(p, t)), 1e-12) << t;
}

TEST(CubicBezier, RandomControlPointsAgainstBisection) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> unit(0.0, 1.0), y(-2.0, 3.0);
    for (int i = 0; i < 2000; ++i) {
        const CubicBezierProfile p{unit(rng), y(rng), unit(rng), y(rng)};
        const double t = unit(rng);
        EXPECT_NEAR(mp::evaluate(p, t).s, static_cast<double>(reference(p, t)), 1e-12)
            << p.x1 << " " << p.y1 << " " << p.x2 << " " << p.y2 << " t = " << t;
    }
}

TEST(CubicBezier, NearlyFlatXAndLargeYAgainstQuadBisection) {
    // x1 near 1 and x2 near 0 make x' nearly 0 at its inflection; y up to +-100 magnifies any
    // error in theta. The bound of timing.hpp: 1e-12.
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> unit(0.0, 1.0), y(-100.0, 100.0);
    for (int i = 0; i < 1000; ++i) {
        const double e1 = std::pow(10.0, -1.0 - 7.0 * unit(rng));
        const double e2 = std::pow(10.0, -1.0 - 7.0 * unit(rng));
        const CubicBezierProfile p{1.0 - e1, y(rng), e2, y(rng)};
        // t near x at the flattest point and anywhere.
        for (double t :
             {0.5 + (unit(rng) - 0.5) * 1e-6, 0.5 + (unit(rng) - 0.5) * 1e-12, unit(rng)}) {
            EXPECT_NEAR(mp::evaluate(p, t).s, reference_quad(p, t), 1e-12)
                << p.x1 << " " << p.y1 << " " << p.x2 << " " << p.y2 << " t = " << t;
        }
    }
}

TEST(CubicBezier, VelocityIsTheDerivative) {
    const CubicBezierProfile p{0.25, 0.1, 0.25, 1.0}; // CSS ease
    for (double t = 0.05; t < 0.96; t += 0.05) {
        const double h = 1e-6;
        const double numeric = (mp::evaluate(p, t + h).s - mp::evaluate(p, t - h).s) / (2 * h);
        EXPECT_NEAR(mp::evaluate(p, t).v, numeric, 1e-6) << t;
    }
}

TEST(CubicBezier, ValidateNamesTheHandle) {
    EXPECT_EQ(mp::validate(CubicBezierProfile{1.5, 0, 0.5, 1}).error().field, "x1");
    EXPECT_EQ(mp::validate(CubicBezierProfile{0.5, 0, -0.1, 1}).error().field, "x2");
    EXPECT_EQ(mp::validate(CubicBezierProfile{0.5, 1e3, 0.5, 1}).error().field, "y1");
    EXPECT_TRUE(mp::validate(CubicBezierProfile{0.5, -3, 0.5, 4}));
}

} // namespace
