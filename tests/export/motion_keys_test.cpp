// The key fit: exact where the timing is a cubic on each key (linear, trapezoid phases), within
// tolerance elsewhere, key paths on the curve, holds and reversals from a given timing source.
#include "export_test_support.hpp"

#include <export/export_framing.hpp>
#include <export/motion_keys.hpp>

#include <core/motion.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mp::test {
namespace {

using namespace mp::exporting;

struct Fixture {
    Scene scene;
    Motion motion;
    ExportFraming framing;
    explicit Fixture(Scene s)
        : scene(std::move(s)), motion(scene), framing(frame_export(scene, motion, 800, 600, 60)) {}
};

// s of the keys at normalized time t, and the key's position there (by arc length on its piece).
double keyed_s(const MotionKeys& k, double t) {
    for (const MotionKey& key : k.keys)
        if (t >= key.t0 && t <= key.t1)
            return key.s0 + (key.s1 - key.s0) * key.progress((t - key.t0) / (key.t1 - key.t0));
    return NAN;
}

TEST(MotionKeys, TrapezoidIsExactWithKeysAtItsPhaseBoundaries) {
    Scene s = asset_scene("linear"); // 4 straight segments
    s.motion.spans.front().kind = ProfileKind::trapezoid;
    s.motion.spans.front().trapezoid = {0.25, 0.7, 2.0 / (1.0 + 0.7 - 0.25)};
    Fixture f(s);
    const auto breaks = timing_breakpoints(s.motion.spans.front());
    ASSERT_EQ(breaks, (std::vector<double>{0.25, 0.7}));
    const MotionKeys k = fit_motion_keys(f.motion, f.framing, breaks, {});
    // Quadratic, linear, quadratic phases (eq. 13-17) are cubics: no subdivision beyond the
    // phase boundaries and the 3 joints crossed, and the fit equals s(t) to rounding.
    EXPECT_LE(k.keys.size(), 3u + 3u);
    EXPECT_LT(k.max_fit_error, 1e-12);
    bool has_t1 = false, has_t2 = false;
    for (const MotionKey& key : k.keys) {
        has_t1 = has_t1 || key.t0 == 0.25;
        has_t2 = has_t2 || key.t0 == 0.7;
    }
    EXPECT_TRUE(has_t1 && has_t2);
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        EXPECT_NEAR(keyed_s(k, t), f.motion.at(t).s, 1e-12) << "t = " << t;
    }
}

TEST(MotionKeys, SineIsWithinToleranceAndKeysAreBackToBack) {
    for (const double tol : {1e-3, 1e-5, 1e-7}) {
        Scene s = asset_scene("catmull-rom");
        s.motion.spans.front().kind = ProfileKind::sine;
        Fixture f(s);
        KeyFitOptions o;
        o.tolerance = tol;
        const MotionKeys k = fit_motion_keys(f.motion, f.framing, {}, o);
        EXPECT_LE(k.max_fit_error, tol);
        ASSERT_FALSE(k.keys.empty());
        EXPECT_EQ(k.keys.front().t0, 0.0);
        EXPECT_EQ(k.keys.back().t1, 1.0);
        for (std::size_t i = 1; i < k.keys.size(); ++i)
            EXPECT_EQ(k.keys[i].t0, k.keys[i - 1].t1);
        // Dense check between the fit's own check points.
        double worst = 0.0;
        for (int i = 0; i <= 2000; ++i)
            worst = std::max(worst, std::abs(keyed_s(k, i / 2000.0) - f.motion.at(i / 2000.0).s));
        EXPECT_LE(worst, 1.5 * tol) << "tolerance " << tol;
    }
}

TEST(MotionKeys, EachKeyPathIsThePieceOfOneSegmentItCovers) {
    Scene s = asset_scene("hermite");
    s.motion.spans.front().kind = ProfileKind::sine_constant;
    // The asset uses the paper's chord table; keys move by true arc length, which only the exact
    // method matches inside a key (docs/export.md, "arc-length method").
    s.motion.arc_length.method = ArcLengthMethod::exact;
    Fixture f(s);
    const MotionKeys k =
        fit_motion_keys(f.motion, f.framing, timing_breakpoints(s.motion.spans.front()), {});
    for (const MotionKey& key : k.keys) {
        // Its ends are the core's positions at s0 and s1, and its middle lies on that segment.
        const auto at_s = [&](double sv) {
            const CurveParam p = f.motion.arc_length().param_at_distance(sv * f.motion.length());
            return f.framing.to_pixels(f.motion.curve().position(p));
        };
        EXPECT_LT(glm::length(key.path.p0 - at_s(key.s0)), 1e-9);
        EXPECT_LT(glm::length(key.path.p3 - at_s(key.s1)), 1e-9);
        const double mid_fraction = 0.5;
        const glm::dvec2 mid = key.path.position(param_at_length_fraction(key.path, mid_fraction));
        EXPECT_LT(glm::length(mid - at_s(0.5 * (key.s0 + key.s1))), 1e-7);
        EXPECT_GE(key.ease_y1(), 0.0);
        EXPECT_LE(key.ease_y2(), 1.0);
    }
}

TEST(MotionKeys, LottiePiecesAreSplitToTheirMaximumLength) {
    Scene s = asset_scene("bezier");
    s.motion.spans.front().kind = ProfileKind::linear;
    Fixture f(s);
    KeyFitOptions o;
    o.max_piece_px = 16.0;
    const MotionKeys k = fit_motion_keys(f.motion, f.framing, {}, o);
    const double length_px = f.framing.length_to_pixels(f.motion.length());
    EXPECT_GE(static_cast<double>(k.keys.size()), length_px / 16.0);
    for (const MotionKey& key : k.keys)
        EXPECT_LE(arc_length(key.path), 16.0 + 1e-9);
}

TEST(MotionKeys, HoldsAndReversalsFromATimingSource) {
    Scene s = asset_scene("catmull-rom");
    Fixture f(s);
    // Forward to s = 0.6 by t = 0.4 (cubic ease), hold to 0.6, back to 0.2 by t = 1 (sine).
    const TimingSource timing = [](double t) {
        if (t < 0.4) {
            const double x = t / 0.4;
            return TimingSample{0.6 * (3 * x * x - 2 * x * x * x), 0.6 * (6 * x - 6 * x * x) / 0.4,
                                0};
        }
        if (t < 0.6) return TimingSample{0.6, 0.0, 0.0};
        const double x = (t - 0.6) / 0.4;
        const double pi = std::numbers::pi;
        return TimingSample{0.6 - 0.4 * (1 - std::cos(pi * x)) / 2,
                            -0.4 * pi / 2 * std::sin(pi * x) / 0.4, 0};
    };
    const MotionKeys k = fit_motion_keys(f.motion, timing, f.framing, std::vector{0.4, 0.6}, {});
    EXPECT_LE(k.max_fit_error, 1e-5);
    bool hold = false, backward = false;
    for (const MotionKey& key : k.keys) {
        if (key.hold) {
            hold = true;
            EXPECT_GE(key.t0, 0.4 - 1e-12);
            EXPECT_LE(key.t1, 0.6 + 1e-12);
            EXPECT_EQ(key.s0, key.s1);
        }
        if (key.s1 < key.s0) backward = true;
        EXPECT_GE(key.slope0, 0.0);
        EXPECT_GE(key.slope1, 0.0);
    }
    EXPECT_TRUE(hold);
    EXPECT_TRUE(backward);
    for (int i = 0; i <= 500; ++i)
        EXPECT_NEAR(keyed_s(k, i / 500.0), timing(i / 500.0).s, 1.5e-5) << i;
}

} // namespace
} // namespace mp::test
