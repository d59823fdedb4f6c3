// The --plot panels on OSMesa: the cursor, the profile dot and the series land where
// plot_layout() says, computed from the core's timing function. Thresholds as in
// canvas_renderer_test.cpp (solid 2, near 6 on 8-bit channels).
#include "render_test_support.hpp"

#include <render/plot_renderer.hpp>

#include <core/motion.hpp>

#include <cmath>

namespace mp {
namespace {

using test::color_distance;
using test::to_rgba8;

constexpr int solid = 2;
constexpr int near = 6;

Scene trapezoid_scene() {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{-310, 45}, {-120, 260}, {75, 130}, {240, 310}};
    s.motion.spans.front().kind = ProfileKind::trapezoid;
    const auto solved = solve_trapezoid(0.25, 0.7, 0.0, TrapezoidParameter::v);
    EXPECT_TRUE(solved.has_value());
    s.motion.spans.front().trapezoid = solved.value();
    s.motion.set_duration(2.5);
    return s;
}

TEST(PlotSeries, MeasuredDistanceRisesFromZeroToOne) {
    const Scene scene = trapezoid_scene();
    const Motion motion(scene);
    const PlotSeries series = PlotSeries::compute(motion, 240);
    ASSERT_EQ(series.measured_distance.size(), 241u);
    EXPECT_EQ(series.measured_distance.front().y, 0.0);
    // Chords fall short of the arc by O(dt^2); 240 samples on this curve: well under 1e-3.
    EXPECT_NEAR(series.measured_distance.back().y, 1.0, 1e-3);
    for (std::size_t i = 1; i < series.measured_distance.size(); ++i)
        EXPECT_GE(series.measured_distance[i].y, series.measured_distance[i - 1].y);
    // v_max is the trapezoid's peak, v = 2 / (1 + t2 - t1) (eq. 14).
    EXPECT_NEAR(series.v_max, 2.0 / 1.45, 1e-3);
}

TEST(PlotRenderer, CursorDotAndSeriesLandWhereTheLayoutSays) {
    const glm::ivec2 size{360, 560};
    auto ctx = test::make_context(size.x, size.y);
    ASSERT_TRUE(ctx);
    std::string error;
    auto plots = PlotRenderer::create(&error);
    ASSERT_TRUE(plots) << error;
    const Scene scene = trapezoid_scene();
    const Motion motion(scene);
    const PlotSeries series = PlotSeries::compute(motion);
    const PlotStyle style;
    const double t = 0.42;
    plots->draw(series, t, {0, 0}, size, style);
    const test::Image img = test::read_image(*ctx);
    const TimingSample now = evaluate(scene.motion.spans.front(), t);

    for (const PlotKind kind : {PlotKind::velocity, PlotKind::distance}) {
        const PlotLayout l = plot_layout(kind, size, series);
        const bool velocity = kind == PlotKind::velocity;
        const char* name = velocity ? "velocity" : "distance";
        ASSERT_GT(l.hi.y - l.lo.y, 50.0) << name;
        // The cursor column, a quarter down the data area (away from the dot on the profile).
        const int column = static_cast<int>(std::floor(l.to_pixels(t, 0.0).x));
        const int row = static_cast<int>(l.lo.y + 0.25 * (l.hi.y - l.lo.y));
        EXPECT_LE(color_distance(img.at(column, row), to_rgba8(style.cursor)), solid) << name;
        EXPECT_LE(color_distance(img.at(column + 2, row), to_rgba8(style.background)), solid)
            << name;
        // The dot on the profile at (t, v(t)) or (t, s(t)).
        const glm::dvec2 dot = l.to_pixels(t, velocity ? now.v : now.s);
        EXPECT_LE(color_distance(img.at(dot), to_rgba8(style.cursor)), solid) << name;
        // The profile on the ease-in ramp (the measured series is drawn over it and agrees with
        // it there, so either colour counts).
        const TimingSample early = evaluate(scene.motion.spans.front(), 0.1);
        const glm::dvec2 p = l.to_pixels(0.1, velocity ? early.v : early.s);
        const int d = std::min(img.nearest_distance(p, to_rgba8(style.profile), 1),
                               img.nearest_distance(p, to_rgba8(style.measured), 1));
        EXPECT_LE(d, near) << name << " series missing near (" << p.x << ", " << p.y << ")";
        // Empty data area away from grid lines (t = 0.9 between the 0.75 and 1 lines, value
        // 1.25 between the 1 and 1.5 lines for v; 0.25 between 0 and 0.5 for s).
        const glm::dvec2 empty = l.to_pixels(0.9, velocity ? 1.25 : 0.25);
        EXPECT_LE(color_distance(img.at(empty), to_rgba8(style.background)), solid) << name;
    }
}

} // namespace
} // namespace mp
