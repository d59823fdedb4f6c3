// Degenerate geometry (issue 5): zero points, one point, coincident points, zero-length segments
// and paths, collinear and zero-length Bezier handles, back-tracking collinear control points,
// cusps, zero tangents, coordinates at the limit and far below 1. For EVERY curve kind x profile x
// arc-length method the motion must be defined (the ball stays put or passes through), every
// sample and plot series finite, and the continuity report the right size; where the answer is
// known (polylines, a zero-length Bezier handle) the report must say it.
#include "core/motion.hpp"
#include "core/motion_plot.hpp"
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using glm::dvec2;

struct DegenerateCase {
    const char* name;
    std::vector<dvec2> points;
    std::vector<dvec2> tangents; // hermite; empty: an asymmetric default set
};

const std::vector<DegenerateCase>& degenerate_cases() {
    static const std::vector<DegenerateCase> cases = {
        {"no_points", {}, {}},
        {"one_point", {{2.5, -1.25}}, {}},
        {"two_coincident", {{2.5, -1.25}, {2.5, -1.25}}, {}},
        // A zero-length path: every kind gets segments, all of length 0.
        {"all_coincident", std::vector<dvec2>(7, dvec2(3.75, 1.5)), {}},
        {"repeated_point", {{1, 2}, {4, 3}, {4, 3}, {7, -1}, {9, 2}, {10, 4}, {12, 3}}, {}},
        // Ten points: for bezier the middle segment is four equal points (zero length).
        {"zero_length_bezier_segment",
         {{1, 2}, {2, 4}, {5, 4}, {6, 2}, {6, 2}, {6, 2}, {6, 2}, {8, 0}, {9, 1}, {11, -1}},
         {}},
        // On the line y = x / 2 + 1 / 2, unevenly spaced.
        {"collinear_handles", {{1, 1}, {2, 1.5}, {5, 3}, {7, 4}}, {}},
        {"zero_length_handles", {{1, 1}, {1, 1}, {6, 3}, {6, 3}}, {}},
        // On the same line, but running forward, back past the start, and forward again.
        {"backtracking_collinear", {{1, 1}, {9, 5}, {-3, -1}, {5, 3}}, {}},
        // P0 + P3 = P1 + P2: the Bezier has a cusp (P' = 0) at u = 1/2.
        {"cusp", {{1, 1}, {5, 5}, {1, 5}, {5, 1}}, {}},
        {"zero_tangents", {{1, 2}, {4, 3}, {7, -1}, {9, 2}}, std::vector<dvec2>(4, dvec2(0.0))},
        {"huge_coordinates", {{1e12, -1e12}, {-1e12, 1e12}, {1e12, 1e12}, {-1e12, -1e12}}, {}},
        // Steps of about eight ulps of the coordinates.
        {"huge_offset_tiny_steps",
         {{-1e12, 1e12}, {-1e12 + 1e-3, 1e12}, {-1e12 + 2e-3, 1e12 - 1e-3}, {-1e12 + 3e-3, 1e12}},
         {}},
        // Chords whose squares underflow: lengths must not collapse to 0 (or to NaN).
        {"tiny_coordinates", {{0, 0}, {1e-300, 0}, {1e-300, 1e-300}, {2e-300, 1e-300}}, {}},
    };
    return cases;
}

std::vector<dvec2> default_tangents(std::size_t count) {
    std::vector<dvec2> t;
    for (std::size_t i = 0; i < count; ++i)
        t.emplace_back(1.5 - 0.25 * i, 0.75 + 0.5 * i);
    return t;
}

mp::CurveSpec spec_of(const DegenerateCase& c, mp::CurveKind kind, double alpha = 0.5) {
    mp::CurveSpec spec;
    spec.kind = kind;
    spec.points = c.points;
    spec.tangents = c.tangents.empty() ? default_tangents(c.points.size()) : c.tangents;
    spec.alpha = alpha;
    return spec;
}

std::vector<mp::TimingFunction> every_profile() {
    std::vector<mp::TimingFunction> out;
    mp::TimingFunction f;
    f.kind = mp::ProfileKind::linear;
    out.push_back(f);
    f.kind = mp::ProfileKind::sine;
    out.push_back(f);
    f.kind = mp::ProfileKind::sine_constant;
    for (auto [k1, k2] : {std::pair{0.2, 0.8}, {0.0, 1.0}, {0.5, 0.5}, {0.0, 0.0}, {1.0, 1.0}}) {
        f.sine_constant = {k1, k2};
        out.push_back(f);
    }
    f.sine_constant = {};
    f.kind = mp::ProfileKind::trapezoid;
    for (auto [t1, t2, v] :
         {std::tuple{0.2, 0.8, 1.25}, {0.0, 1.0, 1.0}, {0.5, 0.5, 2.0}, {0.0, 0.5, 2.0 / 1.5}}) {
        f.trapezoid = {t1, t2, v};
        out.push_back(f);
    }
    return out;
}

std::vector<mp::ArcLengthOptions> every_method() {
    return {{mp::ArcLengthMethod::exact, 0.05},
            {mp::ArcLengthMethod::table, 0.05},
            {mp::ArcLengthMethod::table, 1.0},
            {mp::ArcLengthMethod::table, mp::min_resolution}};
}

std::string describe(const mp::Scene& scene) {
    const mp::TimingFunction& f = scene.motion.spans.front();
    std::ostringstream out;
    out << mp::to_string(scene.curve.kind) << " " << mp::to_string(f.kind);
    if (f.kind == mp::ProfileKind::sine_constant)
        out << " k1=" << f.sine_constant.k1 << " k2=" << f.sine_constant.k2;
    if (f.kind == mp::ProfileKind::trapezoid)
        out << " t1=" << f.trapezoid.t1 << " t2=" << f.trapezoid.t2 << " v=" << f.trapezoid.v;
    out << " " << mp::to_string(scene.motion.arc_length.method)
        << " res=" << scene.motion.arc_length.resolution;
    return out.str();
}

bool finite(dvec2 p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

// The box a curve of this kind can not leave, from its control data alone (the derivation is in
// tests/fuzz/scene_fuzzer.cpp): the points' box for linear and bezier, widened by 8/27 of the
// largest tangent for hermite and by 1.5 times the longest chord for catmull-rom.
bool inside_bound(const mp::CurveSpec& spec, dvec2 p) {
    std::size_t used = spec.points.size();
    if (spec.kind == mp::CurveKind::bezier && mp::segment_count(spec) > 0)
        used = static_cast<std::size_t>(3 * mp::segment_count(spec) + 1);
    if (used == 0) return p == dvec2(0.0);
    dvec2 lo = spec.points[0], hi = spec.points[0];
    double scale = 0.0, chord = 0.0;
    for (std::size_t i = 0; i < used; ++i) {
        lo = glm::min(lo, spec.points[i]);
        hi = glm::max(hi, spec.points[i]);
        scale = std::max({scale, std::abs(spec.points[i].x), std::abs(spec.points[i].y)});
        // hypot: the squares of chords of 1e-300 underflow, and the bound would collapse.
        const dvec2 d = i > 0 ? spec.points[i] - spec.points[i - 1] : dvec2(0.0);
        chord = std::max(chord, std::hypot(d.x, d.y));
    }
    dvec2 margin{0.0};
    if (spec.kind == mp::CurveKind::hermite) {
        dvec2 largest{0.0};
        for (std::size_t i = 0; i < used; ++i)
            largest = glm::max(largest, glm::abs(spec.tangents[i]));
        margin = largest * (8.0 / 27.0);
        scale = std::max({scale, largest.x, largest.y});
    } else if (spec.kind == mp::CurveKind::catmull_rom) {
        margin = dvec2(1.5 * chord);
    }
    margin += dvec2(1e-9 * (scale + chord));
    return p.x >= lo.x - margin.x && p.x <= hi.x + margin.x && p.y >= lo.y - margin.y &&
           p.y <= hi.y + margin.y;
}

dvec2 expected_first(const mp::CurveSpec& spec) {
    return spec.points.empty() ? dvec2(0.0) : spec.points.front();
}

dvec2 expected_last(const mp::CurveSpec& spec) {
    const int n = mp::segment_count(spec);
    if (spec.points.empty()) return dvec2(0.0);
    if (n == 0) return spec.points.front();
    if (spec.kind == mp::CurveKind::bezier) return spec.points[static_cast<std::size_t>(3 * n)];
    return spec.points.back();
}

void expect_motion_defined(const mp::Scene& scene) {
    SCOPED_TRACE(describe(scene));
    ASSERT_TRUE(mp::validate(scene).is_ok()) << mp::validate(scene).error().describe();
    const mp::Motion motion(scene);
    const mp::Curve& curve = motion.curve();
    const int n = curve.segment_count();
    const double length = motion.length();
    const bool exact = scene.motion.arc_length.method == mp::ArcLengthMethod::exact;
    double scale = 0.0;
    for (const dvec2& p : scene.curve.points)
        scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
    ASSERT_EQ(n, mp::segment_count(scene.curve));
    ASSERT_TRUE(std::isfinite(length) && length >= 0.0) << length;
    EXPECT_EQ(curve.joint_continuity().size(), static_cast<std::size_t>(std::max(n - 1, 0)));

    // Bitwise ends: the ball starts on the first point and arrives on the last.
    const dvec2 first = expected_first(scene.curve), last = expected_last(scene.curve);
    EXPECT_EQ(motion.at(0.0).position, first);
    EXPECT_EQ(motion.at(1.0).position, last);
    EXPECT_EQ(motion.at(-3.0).position, first);
    EXPECT_EQ(motion.at(7.0).position, last);

    constexpr int steps = 200;
    mp::MotionSample previous = motion.at(0.0);
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const mp::MotionSample m = motion.at(t);
        ASSERT_TRUE(finite(m.position)) << "t = " << t;
        ASSERT_TRUE(std::isfinite(m.v) && m.v >= -1e-12) << "t = " << t << " v = " << m.v;
        ASSERT_TRUE(m.s >= 0.0 && m.s <= 1.0 && m.s >= previous.s - 1e-12) << "t = " << t;
        ASSERT_TRUE(m.param.u >= 0.0 && m.param.u <= 1.0) << "t = " << t;
        ASSERT_TRUE(inside_bound(scene.curve, m.position))
            << "t = " << t << " at (" << m.position.x << ", " << m.position.y << ")";
        if (n == 0) {
            ASSERT_EQ(m.position, first) << "a curve without segments keeps the ball still";
        } else {
            ASSERT_TRUE(m.param.segment >= 0 && m.param.segment < n) << "t = " << t;
            ASSERT_EQ(m.position, curve.position(m.param)) << "t = " << t;
            // The ball never jumps: a chord is no longer than the arc it spans (exact lengths),
            // up to the rounding of positions, a few ulps of the coordinates.
            if (exact && i > 0) {
                const double chord = glm::length(m.position - previous.position);
                ASSERT_LE(chord, (m.s - previous.s) * length * (1 + 1e-9) + 1e-12 * length +
                                     16 * std::numeric_limits<double>::epsilon() * scale)
                    << "t = " << t;
            }
        }
        if (length == 0.0 && last == first) {
            ASSERT_EQ(m.position, first) << "t = " << t;
        }
        previous = m;
    }

    const auto velocity = mp::profile_velocity_series(motion.timing(), 100);
    const auto distance = mp::profile_distance_series(motion.timing(), 100);
    const auto measured = mp::measured_velocity_series(motion, 100);
    EXPECT_EQ(velocity.size(), 101u);
    EXPECT_EQ(distance.size(), 101u);
    EXPECT_EQ(measured.size(), 100u);
    for (const auto* series : {&velocity, &distance, &measured})
        for (const dvec2& p : *series)
            ASSERT_TRUE(finite(p)) << p.x << ", " << p.y;
    if (length == 0.0) {
        for (const dvec2& p : measured)
            EXPECT_EQ(p.y, 0.0) << "a zero-length path has v = 0";
    }
    EXPECT_TRUE(std::isfinite(mp::max_velocity_deviation(motion, 100)));

    for (int stepper_steps : {1, 3, 1000}) {
        mp::MotionStepper stepper(motion, stepper_steps);
        mp::MotionSample sample;
        int count = 0;
        while (!stepper.done()) {
            sample = stepper.next();
            ASSERT_TRUE(finite(sample.position));
            ++count;
        }
        EXPECT_EQ(count, stepper_steps + 1);
        EXPECT_EQ(sample.position, last) << stepper_steps << " steps";
    }
    EXPECT_EQ(motion.at_time(scene.motion.duration(), mp::Motion::Playback::once).position, last);
    EXPECT_EQ(motion.at_time(-1.0, mp::Motion::Playback::once).position, first);
}

class DegenerateCurve : public ::testing::TestWithParam<std::tuple<mp::CurveKind, int>> {};

TEST_P(DegenerateCurve, MotionDefinedForEveryProfileAndMethod) {
    const auto [kind, index] = GetParam();
    const DegenerateCase& c = degenerate_cases()[static_cast<std::size_t>(index)];
    // Catmull-Rom is tried with all three knot exponents: coincident points give zero knot
    // intervals for alpha > 0.
    const std::vector<double> alphas =
        kind == mp::CurveKind::catmull_rom ? std::vector<double>{0.0, 0.5, 1.0} : std::vector{0.5};
    for (double alpha : alphas) {
        SCOPED_TRACE("alpha = " + std::to_string(alpha));
        for (const mp::TimingFunction& timing : every_profile()) {
            for (const mp::ArcLengthOptions& options : every_method()) {
                mp::Scene scene;
                scene.curve = spec_of(c, kind, alpha);
                scene.motion.spans.front() = timing;
                scene.motion.arc_length = options;
                scene.motion.set_duration(2.5);
                expect_motion_defined(scene);
                if (HasFatalFailure()) return;
            }
        }
    }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<mp::CurveKind, int>>& info) {
    std::string kind(mp::to_string(std::get<0>(info.param)));
    std::replace(kind.begin(), kind.end(), '-', '_');
    return kind + "_" + degenerate_cases()[static_cast<std::size_t>(std::get<1>(info.param))].name;
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, DegenerateCurve,
    ::testing::Combine(::testing::Values(mp::CurveKind::linear, mp::CurveKind::catmull_rom,
                                         mp::CurveKind::bezier, mp::CurveKind::hermite),
                       ::testing::Range(0, static_cast<int>(degenerate_cases().size()))),
    case_name);

// A polyline's length is the sum of its chords, for either method, also when chords are zero,
// back-track, or are so small or so large that squaring them would underflow or lose digits.
class DegeneratePolyline : public ::testing::TestWithParam<int> {};

TEST_P(DegeneratePolyline, LengthIsTheSumOfItsChords) {
    const mp::CurveKind kind = mp::CurveKind::linear;
    const DegenerateCase& c = degenerate_cases()[static_cast<std::size_t>(GetParam())];
    long double chords = 0.0L;
    for (std::size_t i = 1; i < c.points.size(); ++i)
        chords += std::hypot(static_cast<long double>(c.points[i].x - c.points[i - 1].x),
                             static_cast<long double>(c.points[i].y - c.points[i - 1].y));
    double scale = 0.0;
    for (const dvec2& p : c.points)
        scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
    const int segments = std::max(static_cast<int>(c.points.size()) - 1, 0);
    for (const mp::ArcLengthOptions& options : every_method()) {
        mp::Scene scene;
        scene.curve = spec_of(c, kind);
        scene.motion.arc_length = options;
        const mp::Motion motion(scene);
        // The exact method integrates the derivative, which is the chord exactly. The table sums
        // chords between evaluated positions, each rounded to the coordinates' ulp: at 1e12 that
        // is 1e-4, the size of the whole path in the huge-offset case, so it gets that allowance.
        const double samples = options.method == mp::ArcLengthMethod::exact
                                   ? 0.0
                                   : segments * std::ceil(1.0 / options.resolution);
        const double rounding = samples * 4 * std::numeric_limits<double>::epsilon() * scale;
        EXPECT_NEAR(motion.length(), static_cast<double>(chords),
                    1e-13 * static_cast<double>(chords) + rounding)
            << mp::to_string(options.method) << " res=" << options.resolution;
    }
}

INSTANTIATE_TEST_SUITE_P(EveryCase, DegeneratePolyline,
                         ::testing::Range(0, static_cast<int>(degenerate_cases().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                             return std::string(
                                 degenerate_cases()[static_cast<std::size_t>(info.param)].name);
                         });

// What the continuity report can say about degenerate joints, with derivatives known by hand.
std::vector<mp::Continuity> continuity_of(mp::CurveKind kind, std::vector<dvec2> points) {
    mp::CurveSpec spec;
    spec.kind = kind;
    spec.points = std::move(points);
    return mp::Curve(spec).joint_continuity();
}

TEST(DegenerateContinuity, PolylineJoints) {
    using C = mp::Continuity;
    // Straight, evenly spaced: equal first derivatives, zero second derivatives.
    EXPECT_EQ(continuity_of(mp::CurveKind::linear, {{1, 1}, {3, 2}, {5, 3}, {7, 4}}),
              (std::vector{C::C2, C::C2}));
    // Straight, uneven: same direction, different speed.
    EXPECT_EQ(continuity_of(mp::CurveKind::linear, {{1, 1}, {2, 1.5}, {5, 3}, {7, 4}}),
              (std::vector{C::G1, C::G1}));
    // Collinear but reversing: parallel tangents pointing opposite ways are not G1.
    EXPECT_EQ(continuity_of(mp::CurveKind::linear, {{1, 1}, {9, 5}, {-3, -1}, {5, 3}}),
              (std::vector{C::C0, C::C0}));
    // A repeated point: the zero-length segment has no direction to agree with.
    EXPECT_EQ(continuity_of(mp::CurveKind::linear, {{1, 2}, {4, 3}, {4, 3}, {7, -1}}),
              (std::vector{C::C0, C::C0}));
}

TEST(DegenerateContinuity, BezierJointWithZeroLengthHandle) {
    using C = mp::Continuity;
    // The second segment's first handle sits on the joint: its derivative there is 0.
    EXPECT_EQ(continuity_of(mp::CurveKind::bezier,
                            {{1, 1}, {2, 3}, {4, 3}, {5, 1}, {5, 1}, {7, 0}, {9, 2}}),
              (std::vector{C::C0}));
    // Handles collinear through the joint, lengths 1:2: G1.
    EXPECT_EQ(continuity_of(mp::CurveKind::bezier,
                            {{1, 1}, {2, 3}, {4, 3}, {5, 2}, {7, 0}, {8, 2}, {9, 2}}),
              (std::vector{C::G1}));
    // Handles on the same side of the joint (the path folds back on itself): C0.
    EXPECT_EQ(continuity_of(mp::CurveKind::bezier,
                            {{1, 1}, {2, 3}, {4, 3}, {5, 2}, {4, 3}, {8, 2}, {9, 2}}),
              (std::vector{C::C0}));
}

} // namespace
