// The exact cubic-bezier solver against an independent reference: bisection in long double on
// x(theta) - t (x is monotone for x1, x2 in [0, 1]) and, where x is flat, the closed form.
#include "core/timing.hpp"
#include "core/timing_cubic_bezier.hpp"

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

// s of (1, 0, 0, 1) in closed form: x - 1/2 = 4 (theta - 1/2)^3, so theta* = 1/2 + cbrt((t - 1/2)
// / 4), and y = 3 theta^2 - 2 theta^3.
double flat_at_half(double t) {
    const long double th = 0.5L + std::cbrt((static_cast<long double>(t) - 0.5L) / 4.0L);
    return static_cast<double>(3.0L * th * th - 2.0L * th * th * th);
}

TEST(CubicBezier, EndsAreExact) {
    const CubicBezierProfile p{0.3, -0.4, 0.7, 1.6};
    EXPECT_EQ(mp::evaluate(p, 0.0).s, 0.0);
    EXPECT_EQ(mp::evaluate(p, 1.0).s, 1.0);
    EXPECT_DOUBLE_EQ(mp::evaluate(p, 0.0).v, -0.4 / 0.3); // y1 / x1
    EXPECT_DOUBLE_EQ(mp::evaluate(p, 1.0).v, (1.0 - 1.6) / (1.0 - 0.7));
}

TEST(CubicBezier, FlatXAtHalfMatchesTheClosedForm) {
    // (1, 0, 0, 1), x flat at 1/2, against its closed form (flat_at_half).
    const CubicBezierProfile p{1.0, 0.0, 0.0, 1.0};
    for (double t : {0.5, std::nextafter(0.5, 1.0), std::nextafter(0.5, 0.0), 0.5 + 1e-12,
                     0.5 - 1e-9, 0.25, 0.75, 0.01, 0.99}) {
        EXPECT_NEAR(mp::evaluate(p, t).s, flat_at_half(t), 1e-12) << t;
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

// The prepared solver (timing_cubic_bezier.hpp) keeps evaluate()'s accuracy: against the
// long-double reference, and within a few ulps of evaluate() itself, on its cells' ends and
// inside them, for ordinary eases, handles at the ends (x' = 0 at theta = 0 or 1) and random ones.
TEST(CubicBezierSolver, AgreesWithEvaluateAndTheReference) {
    std::mt19937_64 rng(33);
    std::uniform_real_distribution<double> unit(0.0, 1.0), y(-2.0, 3.0);
    for (int i = 0; i < 300; ++i) {
        double x1 = unit(rng), x2 = unit(rng);
        if (i % 5 == 0) x1 = 0.0;
        if (i % 5 == 1) x2 = 1.0;
        if (i % 5 == 2) x1 = 0.42, x2 = 0.58;
        const CubicBezierProfile p{x1, y(rng), x2, y(rng)};
        const mp::CubicBezierSolver solver(x1, x2);
        for (int j = 1; j < 72; ++j) {
            // An inner cell end (j / 64; t = 0 and 1 are evaluate()'s, below), just beside
            // one, or anywhere.
            const double t = j < 64   ? j / 64.0
                             : j < 67 ? std::nextafter(unit(rng) < 0.5 ? 0.25 : 0.75, 1.0)
                                      : unit(rng);
            const mp::TimingSample mine = solver.evaluate(p, t);
            const mp::TimingSample theirs = mp::evaluate(p, t);
            EXPECT_NEAR(mine.s, static_cast<double>(reference(p, t)), 1e-12)
                << x1 << " " << p.y1 << " " << x2 << " " << p.y2 << " t = " << t;
            EXPECT_NEAR(mine.s, theirs.s, 1e-14) << x1 << " " << x2 << " t = " << t;
            if (std::isfinite(theirs.v))
                EXPECT_NEAR(mine.v, theirs.v, 1e-9 * (1.0 + std::fabs(theirs.v))) << t;
            else
                EXPECT_EQ(mine.v, theirs.v) << t;
        }
    }
}

TEST(CubicBezierSolver, EndsAndFlatPointsAreEvaluates) {
    // t = 0 and 1 are evaluate()'s exactly (one-sided slopes); so is (1, 0, 0, 1) at its flat
    // point, where the solver hands over to evaluate()'s double-double search.
    const CubicBezierProfile p{1.0, 0.0, 0.0, 1.0};
    const mp::CubicBezierSolver solver(1.0, 0.0);
    for (double t : {0.0, 1.0, 0.5, 0.5 + 1e-12, std::nextafter(0.5, 0.0)}) {
        EXPECT_EQ(solver.evaluate(p, t).s, mp::evaluate(p, t).s) << t;
        EXPECT_EQ(solver.evaluate(p, t).v, mp::evaluate(p, t).v) << t;
    }
    for (double t : {0.25, 0.75, 0.01, 0.99, 0.5 - 1e-9}) {
        EXPECT_NEAR(solver.evaluate(p, t).s, flat_at_half(t), 1e-12) << t;
    }
}

TEST(CubicBezierSolverSet, SharesSolversAndComparesByHandles) {
    mp::CubicBezierSolverSet a, b;
    a.reset(3);
    b.reset(3);
    a.assign(0, {0.42, 0.0, 0.58, 1.0});
    a.assign(1, {0.25, 0.0, 0.25, 1.0});
    a.assign(2, {0.42, 0.0, 0.58, 1.0});
    EXPECT_EQ(a.solver_count(), 2) << "spans 0 and 2 share one";
    EXPECT_EQ(&a.of(0), &a.of(2));
    // The same handles per span made in another order: equal.
    b.assign(1, {0.25, 0.0, 0.25, 1.0});
    b.assign(2, {0.42, 0.0, 0.58, 1.0});
    b.assign(0, {0.42, 0.0, 0.58, 1.0});
    EXPECT_TRUE(a == b);
    // Other heights on the same time handles: the same solver, another profile.
    b.assign(2, {0.42, 0.3, 0.58, 0.9});
    EXPECT_EQ(b.solver_count(), 2);
    EXPECT_FALSE(a == b);
    const CubicBezierProfile lifted{0.42, 0.3, 0.58, 0.9};
    EXPECT_EQ(b.evaluate(2, 0.3).s, b.of(2).evaluate(lifted, 0.3).s);
    EXPECT_NEAR(b.evaluate(2, 0.3).s, mp::evaluate(lifted, 0.3).s, 1e-14);
    EXPECT_NE(b.evaluate(2, 0.3).s, a.evaluate(2, 0.3).s);
    b.assign(2, {0.42, 0.0, 0.58, 1.0});
    EXPECT_TRUE(a == b);
    b.clear(1);
    EXPECT_FALSE(a == b);
    b.assign(1, {0.25, 0.0, 0.26, 1.0});
    EXPECT_FALSE(a == b);
}

TEST(CubicBezierSolverSet, ADraggedHandleDoesNotPileUpSolvers) {
    // A drag of span 1's handle makes a new solver each frame; the unused ones are dropped.
    mp::CubicBezierSolverSet set;
    set.reset(3);
    set.assign(0, {0.42, 0.0, 0.58, 1.0});
    set.assign(2, {0.1, 0.0, 0.9, 1.0});
    for (int frame = 0; frame < 100; ++frame) {
        const double x1 = 0.2 + 0.005 * frame;
        set.assign(1, {x1, 0.0, 0.7, 1.0});
        EXPECT_LE(set.solver_count(), 2 * 3 + 8 + 1);
        EXPECT_EQ(set.of(1).x1(), x1);
    }
    EXPECT_EQ(set.of(0).x1(), 0.42);
    EXPECT_EQ(set.of(2).x2(), 0.9);
}

// evaluate() and the solver for p both within the bound (1e-12) of the 113-bit bisection at t.
void expect_both_near_quad_reference(const CubicBezierProfile& p,
                                     const mp::CubicBezierSolver& solver, double t) {
    const double expected = reference_quad(p, t);
    EXPECT_NEAR(mp::evaluate(p, t).s, expected, 1e-12)
        << p.x1 << " " << p.y1 << " " << p.x2 << " " << p.y2 << " t = " << t;
    EXPECT_NEAR(solver.evaluate(p, t).s, expected, 1e-12)
        << p.x1 << " " << p.y1 << " " << p.x2 << " " << p.y2 << " t = " << t;
}

// t within 1e-16 .. 1e-4 of an end, with theta0 at the other end (x' larger there): the double
// iteration once stopped a step of 1e-12 short of the root there (that step left the bracket, which
// the rounding of x(theta) - t decides near the root), and s was up to 4e-11 off. Both evaluate()
// and the solver now stay within the bound.
TEST(CubicBezier, NextToTheEndsAgainstQuadBisection) {
    std::mt19937_64 rng(78);
    std::uniform_real_distribution<double> unit(0.0, 1.0), handle(0.05, 0.95), y(-3.0, 3.0);
    for (int i = 0; i < 400; ++i) {
        const CubicBezierProfile p{handle(rng), y(rng), handle(rng), y(rng)};
        const mp::CubicBezierSolver solver(p.x1, p.x2);
        for (int j = 0; j < 10; ++j) {
            const double near = std::pow(10.0, -4.0 - 12.0 * unit(rng));
            expect_both_near_quad_reference(p, solver, j % 2 == 0 ? near : 1.0 - near);
        }
    }
}

// Handles at or within 1e-9 of the ends (x' = 0 or nearly at theta = 0 or 1) with t next to an
// end: the signs of x(theta) - t in doubles are rounding there, and once narrowed the bracket past
// the root, so that the double-double search could not reach it (x = 3 theta^2 - 2 theta^3 at
// t = 1 - 6e-16 gave s 2e-7 off). |y| up to 100, the bound's range.
TEST(CubicBezier, FlatEndsNextToTheEndsAgainstQuadBisection) {
    std::mt19937_64 rng(79);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double near_zero[] = {0.0, 1e-9, 3e-8, 0.2};
    for (int i = 0; i < 320; ++i) {
        const double x1 = near_zero[i % 4];
        const double x2 = 1.0 - near_zero[(i / 4) % 4];
        const double scale = i % 5 == 0 ? 100.0 : 3.0;
        const CubicBezierProfile p{x1, scale * (2.0 * unit(rng) - 1.0), x2,
                                   scale * (2.0 * unit(rng) - 1.0)};
        const mp::CubicBezierSolver solver(p.x1, p.x2);
        for (int j = 0; j < 8; ++j) {
            const double near = std::pow(10.0, -6.0 - 10.0 * unit(rng));
            expect_both_near_quad_reference(p, solver, j % 2 == 0 ? near : 1.0 - near);
        }
    }
}
