// Arc length s -> (segment, u): analytic lengths, inversion error against a long double
// reference, monotonicity, exact end points, incremental updates, and the paper's table method.
#include "core/arc_length.hpp"

#include "arc_length_reference.hpp"
#include "curve_fixtures.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace mp {
namespace {

// The issue's goals, relative to the total length L.
constexpr double smooth_tolerance = 2e-15;
constexpr double length_tolerance = 1e-15;

struct InversionError {
    double max_error = 0.0; // max |L_ref(U(s)) - s| / L
    double at_s = 0.0;
};

// Max over `count` seeded uniform s in [0, L] of |L_ref(U(s)) - s| / L, with L_ref in long double.
InversionError inversion_error(const Curve& curve, const ArcLengthTable& table, int count,
                               std::uint64_t seed) {
    const std::vector<long double> starts = test::reference_segment_starts(curve);
    const long double length = starts.back();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    InversionError out;
    for (int i = 0; i < count; ++i) {
        const double s = unit(rng) * table.total_length();
        const CurveParam p = table.param_at_distance(s);
        const long double reached = test::reference_distance(curve, starts, p);
        const double error = static_cast<double>(std::fabs(reached - s) / length);
        if (!(error <= out.max_error)) {
            out.max_error = error;
            out.at_s = s;
        }
    }
    return out;
}

double relative_length_error(const Curve& curve, const ArcLengthTable& table) {
    const long double reference = test::reference_segment_starts(curve).back();
    return static_cast<double>(std::fabs(table.total_length() - reference) / reference);
}

// (segment, u) in lexicographic order, the order of U.
bool not_after(CurveParam a, CurveParam b) {
    return a.segment < b.segment || (a.segment == b.segment && a.u <= b.u);
}

// ---------------------------------------------------------------------------------------------
// Analytic lengths

TEST(ArcLength, StraightBezierWithUnevenControlPointsHasTheChordLength) {
    // Collinear control points at 0, 25, 175 and 250 units along (0.6, 0.8) from (100, 50): the
    // speed varies a lot, the length is exactly 250 and the point at distance s is P0 + s dir.
    const glm::dvec2 p0{100.0, 50.0};
    const glm::dvec2 dir{0.6, 0.8};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {p0, p0 + 25.0 * dir, p0 + 175.0 * dir, p0 + 250.0 * dir};
    const Curve curve(spec);
    const ArcLengthTable table(curve, {});
    EXPECT_NEAR(table.total_length(), 250.0, 250.0 * length_tolerance);
    for (int i = 0; i <= 1000; ++i) {
        const double s = 250.0 * i / 1000.0;
        const glm::dvec2 p = curve.position(table.param_at_distance(s));
        const double along = glm::dot(p - p0, dir);
        EXPECT_NEAR(along, s, 250.0 * smooth_tolerance) << "s = " << s;
    }
}

// x(u) of a 1-D cubic Bezier, in long double.
long double bezier_1d(long double x0, long double x1, long double x2, long double x3,
                      long double u) {
    const long double v = 1.0L - u;
    return v * v * v * x0 + 3.0L * u * v * v * x1 + 3.0L * u * u * v * x2 + u * u * u * x3;
}

TEST(ArcLength, BackTrackingCollinearBezierHasTheTotalTravel) {
    // Collinear control points at 0, 300, -100 and 200 units: the point runs forward, back and
    // forward again, with two cusps (speed 0) where x'(u) = 3 (300 - 1400 u + 1400 u^2) = 0.
    // Length = |x(r1) - x(0)| + |x(r2) - x(r1)| + |x(1) - x(r2)|, the roots in closed form.
    const glm::dvec2 p0{40.0, 310.0};
    const glm::dvec2 dir{0.8, -0.6};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {p0, p0 + 300.0 * dir, p0 - 100.0 * dir, p0 + 200.0 * dir};
    const Curve curve(spec);
    const ArcLengthTable table(curve, {});
    const long double root = std::sqrt(1400.0L * 1400.0L - 4.0L * 1400.0L * 300.0L);
    const long double r1 = (1400.0L - root) / 2800.0L;
    const long double r2 = (1400.0L + root) / 2800.0L;
    const auto x = [](long double u) { return bezier_1d(0, 300, -100, 200, u); };
    const long double length =
        std::fabs(x(r1) - x(0)) + std::fabs(x(r2) - x(r1)) + std::fabs(x(1) - x(r2));
    EXPECT_NEAR(table.total_length(), static_cast<double>(length),
                static_cast<double>(length) * length_tolerance);
    // Inversion through the cusps: the degenerate goal, 1e-13 L, measured against the closed form:
    // the travelled distance at u is the total variation of x on [0, u].
    const auto travelled = [&](long double u) {
        if (u <= r1) return std::fabs(x(u) - x(0));
        if (u <= r2) return std::fabs(x(r1) - x(0)) + std::fabs(x(u) - x(r1));
        return std::fabs(x(r1) - x(0)) + std::fabs(x(r2) - x(r1)) + std::fabs(x(u) - x(r2));
    };
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i) {
        const double s = table.total_length() * i / 4000.0;
        const CurveParam p = table.param_at_distance(s);
        ASSERT_TRUE(std::isfinite(p.u));
        worst = std::max(worst, static_cast<double>(std::fabs(travelled(p.u) - s) / length));
    }
    EXPECT_LE(worst, 1e-13);
}

TEST(ArcLength, PolylineLengthsAndLookupsAreExact) {
    CurveSpec spec;
    spec.kind = CurveKind::linear;
    spec.points = {{120.0, 40.0}, {180.0, 120.0}, {300.0, 90.0}, {310.0, 250.0}, {290.0, 250.0}};
    const Curve curve(spec);
    const ArcLengthTable table(curve, {});
    // Chords: 100, sqrt(120^2 + 30^2), sqrt(10^2 + 160^2), 20.
    const double c1 = std::sqrt(120.0 * 120.0 + 30.0 * 30.0);
    const double c2 = std::sqrt(10.0 * 10.0 + 160.0 * 160.0);
    EXPECT_EQ(table.segment_start(0), 0.0);
    EXPECT_EQ(table.segment_start(1), 100.0);
    EXPECT_NEAR(table.segment_start(2), 100.0 + c1, 1e-13);
    EXPECT_NEAR(table.segment_start(3), 100.0 + c1 + c2, 1e-13);
    EXPECT_NEAR(table.total_length(), 120.0 + c1 + c2, 1e-13);
    // s = 40 on the first chord: u = 0.4, the point (144, 72).
    const CurveParam p = table.param_at_distance(40.0);
    EXPECT_EQ(p.segment, 0);
    EXPECT_NEAR(p.u, 0.4, 1e-16);
    EXPECT_NEAR(curve.position(p).x, 144.0, 1e-13);
    EXPECT_NEAR(curve.position(p).y, 72.0, 1e-13);
    // s = L - 5 on the last chord: (295, 250).
    const glm::dvec2 q = curve.position(table.param_at_distance(table.total_length() - 5.0));
    EXPECT_NEAR(q.x, 295.0, 1e-12);
    EXPECT_NEAR(q.y, 250.0, 1e-12);
}

// The usual cubic approximation of a quarter circle: handles of k R with k = 4/3 (sqrt 2 - 1).
CurveSpec quarter_circles(int quarters, glm::dvec2 center, double radius) {
    const double k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0);
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    for (int q = 0; q < quarters; ++q) {
        const double a0 = q * std::acos(-1.0) / 2.0;
        const double a1 = a0 + std::acos(-1.0) / 2.0;
        const glm::dvec2 e0{std::cos(a0), std::sin(a0)};
        const glm::dvec2 e1{std::cos(a1), std::sin(a1)};
        const glm::dvec2 t0{-e0.y, e0.x};
        const glm::dvec2 t1{-e1.y, e1.x};
        if (q == 0) spec.points.push_back(center + radius * e0);
        spec.points.push_back(center + radius * (e0 + k * t0));
        spec.points.push_back(center + radius * (e1 - k * t1));
        spec.points.push_back(center + radius * e1);
    }
    return spec;
}

TEST(ArcLength, CircleArcBezierAgainstTheReferenceAndTheKnownBound) {
    const double radius = 150.0;
    const Curve curve(quarter_circles(4, {320.0, 240.0}, radius));
    const ArcLengthTable table(curve, {});
    EXPECT_LE(relative_length_error(curve, table), length_tolerance);
    // The approximation stays within 2.8e-4 R outside the circle (its known radial error), so
    // its length lies between the circle's and that of a circle 2.8e-4 larger.
    const double circumference = 2.0 * std::acos(-1.0) * radius;
    EXPECT_GT(table.total_length(), circumference);
    EXPECT_LT(table.total_length(), circumference * (1.0 + 2.8e-4));
    // Every quarter has the same length (up to rounding of the control points).
    for (int q = 1; q < 4; ++q) {
        EXPECT_NEAR(table.segment_start(q), q * table.total_length() / 4.0, 1e-12 * radius);
    }
    const InversionError e = inversion_error(curve, table, 2000, 17);
    EXPECT_LE(e.max_error, smooth_tolerance) << "at s = " << e.at_s;
}

// ---------------------------------------------------------------------------------------------
// Inversion error and total length, every kind, seeded random curves

TEST(ArcLength, InversionErrorOnRandomCurvesOfEveryKind) {
    for (CurveKind kind : test::all_kinds) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const Curve curve(test::random_walk(kind, 24, seed));
            const ArcLengthTable table(curve, {});
            EXPECT_LE(relative_length_error(curve, table), length_tolerance)
                << to_string(kind) << " seed " << seed;
            const InversionError e = inversion_error(curve, table, 2000, seed + 100);
            EXPECT_LE(e.max_error, smooth_tolerance)
                << to_string(kind) << " seed " << seed << " at s = " << e.at_s;
        }
    }
}

// Issue 13's two benchmark curves (bench/arc_length_bench.cpp), exactly as benchmarked.
CurveSpec s_shaped_bezier() {
    CurveSpec bezier;
    bezier.kind = CurveKind::bezier;
    bezier.points = {{0.0, 0.0}, {0.1, 1.0}, {0.9, -1.0}, {1.0, 0.0}};
    return bezier;
}

CurveSpec uniform_catmull_rom_through_six_points() {
    CurveSpec catmull_rom;
    catmull_rom.kind = CurveKind::catmull_rom;
    catmull_rom.alpha = 0.0;
    catmull_rom.points = {{0.0, 0.0}, {1.0, 2.0}, {2.0, -1.0}, {3.0, 1.5}, {4.0, -0.5}, {5.0, 0.0}};
    return catmull_rom;
}

// The accuracy the speed figures are quoted at, and the end point bitwise.
TEST(ArcLength, IssueThirteenBenchmarkCurves) {
    for (const CurveSpec& spec : {s_shaped_bezier(), uniform_catmull_rom_through_six_points()}) {
        SCOPED_TRACE(to_string(spec.kind));
        const Curve curve(spec);
        const ArcLengthTable table(curve, {});
        EXPECT_LE(relative_length_error(curve, table), length_tolerance);
        const InversionError e = inversion_error(curve, table, 4000, 13);
        EXPECT_LE(e.max_error, smooth_tolerance) << "at s = " << e.at_s;
        EXPECT_EQ(curve.position(table.param_at_distance(table.total_length())),
                  curve.last_point());
    }
}

TEST(ArcLength, InversionErrorForEveryCatmullRomAlpha) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        const Curve curve(test::random_walk(CurveKind::catmull_rom, 24, 8, alpha));
        const ArcLengthTable table(curve, {});
        EXPECT_LE(relative_length_error(curve, table), length_tolerance) << "alpha " << alpha;
        const InversionError e = inversion_error(curve, table, 2000, 31);
        EXPECT_LE(e.max_error, smooth_tolerance) << "alpha " << alpha << " at s = " << e.at_s;
    }
}

TEST(ArcLength, WildCurvesThroughUniformRandomPoints) {
    // Points anywhere in a 1000 x 600 box: loops, sharp turns, near-cusps; still smooth cubics.
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (CurveKind kind : test::all_kinds) {
        CurveSpec spec;
        spec.kind = kind;
        const int points = kind == CurveKind::bezier ? 31 : 21;
        for (int i = 0; i < points; ++i) {
            spec.points.push_back({100.0 + 1000.0 * unit(rng), 50.0 + 600.0 * unit(rng)});
            spec.tangents.push_back({800.0 * (unit(rng) - 0.5), 800.0 * (unit(rng) - 0.5)});
        }
        const Curve curve(spec);
        const ArcLengthTable table(curve, {});
        EXPECT_LE(relative_length_error(curve, table), length_tolerance) << to_string(kind);
        const InversionError e = inversion_error(curve, table, 2000, 5);
        EXPECT_LE(e.max_error, smooth_tolerance) << to_string(kind) << " at s = " << e.at_s;
    }
}

TEST(ArcLength, DistanceAtParamMatchesTheReferenceAndInvertsTheLookup) {
    const Curve curve(test::random_walk(CurveKind::hermite, 10, 4));
    const ArcLengthTable table(curve, {});
    const std::vector<long double> starts = test::reference_segment_starts(curve);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 500; ++i) {
        const CurveParam p = curve.param_from_global(10.0 * unit(rng));
        const double d = table.distance_at_param(p);
        EXPECT_NEAR(d, static_cast<double>(test::reference_distance(curve, starts, p)),
                    smooth_tolerance * table.total_length());
        const CurveParam back = table.param_at_distance(d);
        EXPECT_NEAR(back.global(), p.global(), 1e-12);
    }
    EXPECT_EQ(table.distance_at_param({0, 0.0}), 0.0);
    EXPECT_EQ(table.distance_at_param({9, 1.0}), table.total_length());
    EXPECT_EQ(table.distance_at_param({3, 1.0}), table.segment_start(4));
}

// The direct interpolant (no quadrature) against the polished lookup, on the curves of the tests
// above: where an interval has one, its answer lands within the polish's own rounding (a few
// ulps of u), the reached distance matches the reference as tightly, and it is taken on most
// of the length of smooth curves.
TEST(ArcLength, DirectInterpolantMatchesThePolishedLookup) {
    std::vector<CurveSpec> specs;
    for (CurveKind kind : test::all_kinds) {
        for (std::uint64_t seed : {1u, 2u, 3u})
            specs.push_back(test::random_walk(kind, 24, seed));
    }
    specs.push_back(s_shaped_bezier());
    specs.push_back(uniform_catmull_rom_through_six_points());
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t c = 0; c < specs.size(); ++c) {
        const Curve curve(specs[c]);
        const ArcLengthTable table(curve, {});
        const std::vector<long double> starts = test::reference_segment_starts(curve);
        const double length = table.total_length();
        int differing = 0; // lookups where the direct path's u differs from the polish's
        double worst_ulps = 0.0;
        double worst_error = 0.0;
        double worst_polished = 0.0;
        constexpr int count = 20000;
        for (int i = 0; i < count; ++i) {
            const double s = unit(rng) * length;
            const CurveParam p = table.param_at_distance(s);
            const CurveParam q = table.param_at_distance_polished(s);
            ASSERT_EQ(p.segment, q.segment) << "curve " << c << " s = " << s;
            if (p.u != q.u) ++differing;
            const double ulp = std::nextafter(std::max(p.u, q.u), 2.0) - std::max(p.u, q.u);
            worst_ulps = std::max(worst_ulps, std::abs(p.u - q.u) / ulp);
            const auto error = [&](CurveParam x) {
                return static_cast<double>(
                    std::fabs(test::reference_distance(curve, starts, x) - s) / starts.back());
            };
            worst_error = std::max(worst_error, error(p));
            worst_polished = std::max(worst_polished, error(q));
        }
        // Measured: 91-100 % of the length of these curves has an interpolant, its answers
        // within 7 ulps of the polish's, the reached distance within 1.7e-16 L of the reference
        // (polish: 2e-16 L).
        EXPECT_GE(table.direct_fraction(), 0.9) << "curve " << c;
        if (specs[c].kind != CurveKind::linear) {
            EXPECT_GT(differing, count / 10) << "curve " << c;
        }
        EXPECT_LE(worst_ulps, 32.0) << "curve " << c;
        EXPECT_LE(worst_error, 2.5e-16) << "curve " << c << " (polished " << worst_polished << ")";
    }
}

// Interpolants are built on an interval's first lookup and cached: the answers must not depend on
// that. Four threads look up the same distances, each in its own order, on one fresh table (so
// they race to build and publish the same slots), a copy answers too, and everything equals a
// second table's answers given one at a time.
TEST(ArcLength, LookupsAgreeWhateverTheCacheHolds) {
    const Curve curve(test::random_walk(CurveKind::catmull_rom, 40, 7));
    const ArcLengthTable shared(curve, {});
    const ArcLengthTable alone(curve, {});
    const double length = alone.total_length();
    constexpr int count = 4000;
    std::vector<double> s(count);
    for (int j = 0; j < count; ++j)
        s[static_cast<std::size_t>(j)] = length * (j + 0.5) / count;
    std::vector<std::vector<double>> found(4, std::vector<double>(count));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            std::vector<int> order(count);
            for (int j = 0; j < count; ++j)
                order[static_cast<std::size_t>(j)] = j;
            std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(t)));
            for (int j : order) {
                const CurveParam p = shared.param_at_distance(s[static_cast<std::size_t>(j)]);
                found[static_cast<std::size_t>(t)][static_cast<std::size_t>(j)] = p.segment + p.u;
            }
        });
    }
    for (std::thread& thread : threads)
        thread.join();
    const ArcLengthTable copy = shared; // starts with an empty cache
    for (int j = 0; j < count; ++j) {
        const auto k = static_cast<std::size_t>(j);
        const CurveParam p = alone.param_at_distance(s[k]);
        const double expected = p.segment + p.u;
        for (int t = 0; t < 4; ++t)
            ASSERT_EQ(found[static_cast<std::size_t>(t)][k], expected) << "thread " << t;
        const CurveParam c = copy.param_at_distance(s[k]);
        ASSERT_EQ(c.segment + c.u, expected);
        const CurveParam again = shared.param_at_distance(s[k]);
        ASSERT_EQ(again.segment + again.u, expected);
    }
    EXPECT_GE(alone.direct_fraction(), 0.9);
}

// ---------------------------------------------------------------------------------------------
// Monotonicity and the end points

TEST(ArcLength, LookupIsMonotone) {
    for (CurveKind kind : test::all_kinds) {
        const Curve curve(test::random_walk(kind, 16, 6));
        for (ArcLengthMethod method : {ArcLengthMethod::exact, ArcLengthMethod::table}) {
            const ArcLengthTable table(curve, {method, 0.05});
            const double length = table.total_length();
            std::vector<double> s;
            std::mt19937_64 rng(3);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            for (int i = 0; i < 20000; ++i)
                s.push_back(unit(rng) * length);
            // Runs of consecutive doubles around every segment start and a few inner points.
            for (int i = 0; i < table.segment_count(); ++i) {
                for (double centre : {table.segment_start(i), table.segment_start(i) + 0.37}) {
                    double v = centre;
                    for (int j = 0; j < 64; ++j)
                        v = std::nextafter(v, -1.0);
                    for (int j = 0; j < 128; ++j, v = std::nextafter(v, length))
                        s.push_back(v);
                }
            }
            std::sort(s.begin(), s.end());
            CurveParam previous = table.param_at_distance(0.0);
            for (double v : s) {
                const CurveParam p = table.param_at_distance(v);
                ASSERT_TRUE(not_after(previous, p))
                    << to_string(kind) << " " << to_string(method) << " at s = " << v;
                previous = p;
            }
        }
    }
}

TEST(ArcLength, EndsAreReachedBitwise) {
    for (CurveKind kind : test::all_kinds) {
        const CurveSpec spec = test::random_walk(kind, 9, 12);
        const Curve curve(spec);
        for (ArcLengthMethod method : {ArcLengthMethod::exact, ArcLengthMethod::table}) {
            const ArcLengthTable table(curve, {method, 0.05});
            const double length = table.total_length();
            for (double s : {length, length * 2.0, std::numeric_limits<double>::infinity()}) {
                const CurveParam p = table.param_at_distance(s);
                EXPECT_EQ(p.segment, 8);
                EXPECT_EQ(p.u, 1.0);
                EXPECT_EQ(curve.position(p), spec.points.back()) << to_string(kind);
            }
            for (double s : {0.0, -1.0, -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()}) {
                const CurveParam p = table.param_at_distance(s);
                EXPECT_EQ(p.segment, 0);
                EXPECT_EQ(p.u, 0.0);
                EXPECT_EQ(curve.position(p), spec.points.front()) << to_string(kind);
            }
            // Just below L: the last segment, short of the end.
            const CurveParam near_end = table.param_at_distance(std::nextafter(length, 0.0));
            EXPECT_EQ(near_end.segment, 8);
            EXPECT_LE(near_end.u, 1.0);
            EXPECT_GT(near_end.u, 0.999);
        }
    }
}

TEST(ArcLength, EmptyAndSinglePointCurves) {
    const ArcLengthTable none;
    EXPECT_EQ(none.total_length(), 0.0);
    EXPECT_EQ(none.segment_count(), 0);
    EXPECT_EQ(none.param_at_distance(5.0).segment, 0);
    EXPECT_EQ(none.param_at_distance(5.0).u, 0.0);

    CurveSpec one;
    one.kind = CurveKind::catmull_rom;
    one.points = {{3.0, 4.0}};
    const Curve curve(one);
    const ArcLengthTable table(curve, {});
    EXPECT_EQ(table.total_length(), 0.0);
    EXPECT_EQ(curve.position(table.param_at_distance(1.0)), glm::dvec2(3.0, 4.0));
    EXPECT_EQ(table.distance_at_param({0, 0.5}), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Incremental updates

TEST(ArcLength, UpdateAfterMovingAPointEqualsAFullRebuild) {
    for (CurveKind kind : test::all_kinds) {
        for (ArcLengthMethod method : {ArcLengthMethod::exact, ArcLengthMethod::table}) {
            const CurveSpec spec = test::random_walk(kind, 8, 14);
            Curve curve(spec);
            ArcLengthTable table(curve, {method, 0.05});
            CurveSpec moved = spec;
            // Several edits in a row, growing and shrinking segments (the knot runs move).
            for (int k = 0; k < static_cast<int>(spec.points.size()); ++k) {
                const double sign = k % 2 == 0 ? 1.0 : -1.0;
                moved.points[static_cast<std::size_t>(k)] += sign * glm::dvec2(35.0, -20.0);
                const SegmentRange range = segments_touched_by_point(moved, k);
                curve.update_segments(moved, range);
                table.update_segments(curve, range);
                const Curve full_curve(moved);
                const ArcLengthTable full(full_curve, {method, 0.05});
                ASSERT_EQ(table.total_length(), full.total_length())
                    << to_string(kind) << " " << to_string(method) << " point " << k;
                for (int i = 0; i < full.segment_count(); ++i) {
                    ASSERT_EQ(table.segment_start(i), full.segment_start(i));
                }
                for (int j = 0; j <= 200; ++j) {
                    const double s = full.total_length() * j / 200.0;
                    const CurveParam a = table.param_at_distance(s);
                    const CurveParam b = full.param_at_distance(s);
                    ASSERT_EQ(a.segment, b.segment);
                    ASSERT_EQ(a.u, b.u) << to_string(kind) << " point " << k << " s = " << s;
                }
            }
        }
    }
}

TEST(ArcLength, LongCurvesAcrossPrefixBlocks) {
    // 200 segments: distances at segment starts are kept per block of 64; updates recompute one
    // block and the block starts. Lookups across block boundaries stay monotone and exact, and an
    // update still equals a full rebuild bitwise.
    const CurveSpec spec = test::random_walk(CurveKind::catmull_rom, 200, 23);
    Curve curve(spec);
    ArcLengthTable table(curve, {});
    EXPECT_LE(relative_length_error(curve, table), length_tolerance);
    const InversionError e = inversion_error(curve, table, 1000, 8);
    EXPECT_LE(e.max_error, smooth_tolerance) << "at s = " << e.at_s;
    CurveParam previous{0, 0.0};
    for (int i = 1; i < table.segment_count(); ++i) {
        EXPECT_LT(table.segment_start(i - 1), table.segment_start(i));
        double v = table.segment_start(i);
        for (int j = 0; j < 8; ++j)
            v = std::nextafter(v, 0.0);
        for (int j = 0; j < 16; ++j, v = std::nextafter(v, table.total_length())) {
            const CurveParam p = table.param_at_distance(v);
            ASSERT_TRUE(not_after(previous, p)) << "s = " << v;
            previous = p;
        }
    }
    CurveSpec moved = spec;
    for (int k : {3, 63, 64, 65, 130, 200}) {
        moved.points[static_cast<std::size_t>(k)] += glm::dvec2(12.0, 9.5);
        const SegmentRange range = segments_touched_by_point(moved, k);
        curve.update_segments(moved, range);
        table.update_segments(curve, range);
        const ArcLengthTable full(Curve(moved), {});
        ASSERT_EQ(table.total_length(), full.total_length()) << "point " << k;
        for (int i = 0; i < full.segment_count(); ++i) {
            ASSERT_EQ(table.segment_start(i), full.segment_start(i)) << "point " << k;
        }
        for (int j = 0; j <= 500; ++j) {
            const double s = full.total_length() * j / 500.0;
            ASSERT_EQ(table.param_at_distance(s).u, full.param_at_distance(s).u) << "point " << k;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The paper's table method

TEST(ArcLength, TableMethodErrorShrinksWithResolution) {
    const Curve curve(test::random_walk(CurveKind::catmull_rom, 12, 10));
    const ArcLengthTable exact(curve, {});
    double previous_error = 1.0;
    for (double resolution : {0.25, 0.1, 0.05, 0.01, 0.002}) {
        const ArcLengthTable table(curve, {ArcLengthMethod::table, resolution});
        // Chords are shorter than arcs: the table's length is always short, by O(resolution^2).
        EXPECT_LT(table.total_length(), exact.total_length());
        const double error = inversion_error(curve, table, 300, 2).max_error;
        EXPECT_LT(error, previous_error) << "resolution " << resolution;
        previous_error = error;
    }
    // At the paper's 0.05 the error is visible (why the ball stopped short), at 0.002 it is small.
    const ArcLengthTable paper(curve, {ArcLengthMethod::table, 0.05});
    EXPECT_GT(inversion_error(curve, paper, 300, 2).max_error, 1e-6);
    EXPECT_LT(previous_error, 1e-6);
}

TEST(ArcLength, TableMethodSamplesAtTheResolution) {
    // One straight segment: chords are exact, so the table is exact too and s = 30 of 100 is at
    // u = 0.3 whatever the resolution.
    CurveSpec spec;
    spec.kind = CurveKind::linear;
    spec.points = {{200.0, 100.0}, {260.0, 180.0}};
    const Curve curve(spec);
    for (double resolution : {1.0, 0.3, 0.05}) {
        const ArcLengthTable table(curve, {ArcLengthMethod::table, resolution});
        EXPECT_NEAR(table.total_length(), 100.0, 1e-13);
        EXPECT_NEAR(table.param_at_distance(30.0).u, 0.3, 1e-15);
        EXPECT_NEAR(table.distance_at_param({0, 0.3}), 30.0, 1e-13);
    }
    // A curved segment: distance_at_param is the table's own piecewise-linear L(u), which
    // param_at_distance inverts.
    const Curve bent(test::random_walk(CurveKind::bezier, 1, 3));
    const ArcLengthTable table(bent, {ArcLengthMethod::table, 0.1});
    for (int j = 0; j <= 50; ++j) {
        const double u = j / 50.0;
        EXPECT_NEAR(table.param_at_distance(table.distance_at_param({0, u})).u, u, 1e-12);
    }
}

TEST(ArcLength, MethodNames) {
    EXPECT_EQ(to_string(ArcLengthMethod::exact), "exact");
    EXPECT_EQ(to_string(ArcLengthMethod::table), "table");
    EXPECT_EQ(arc_length_method_from_string("exact"), ArcLengthMethod::exact);
    EXPECT_EQ(arc_length_method_from_string("table"), ArcLengthMethod::table);
    EXPECT_FALSE(arc_length_method_from_string("Exact").has_value());
    EXPECT_EQ(ArcLengthOptions{}.method, ArcLengthMethod::exact);
    EXPECT_EQ(ArcLengthOptions{}.resolution, 0.05);
}

} // namespace
} // namespace mp
