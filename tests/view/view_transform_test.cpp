// ViewTransform: the one scene <-> pixel mapping. Fixtures are asymmetric and away from the
// origin (STYLE), so a swapped axis or a lost sign shows.
#include <view/view_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

constexpr double tol = 1e-9;

ViewTransform asymmetric_view() {
    ViewTransform v;
    v.center = {137.5, -42.25};
    v.pixels_per_unit = 3.7;
    v.canvas_size = {640, 360};
    return v;
}

TEST(ViewTransform, CentreMapsToCanvasCentreAndYPointsDown) {
    const ViewTransform v = asymmetric_view();
    const glm::dvec2 c = v.to_pixels(v.center);
    EXPECT_NEAR(c.x, 320.0, tol);
    EXPECT_NEAR(c.y, 180.0, tol);
    // One unit right and one unit up in the scene: pixels_per_unit right and up (y decreases).
    const glm::dvec2 p = v.to_pixels(v.center + glm::dvec2(1.0, 1.0));
    EXPECT_NEAR(p.x, 320.0 + 3.7, tol);
    EXPECT_NEAR(p.y, 180.0 - 3.7, tol);
}

TEST(ViewTransform, RoundTripsBothWays) {
    const ViewTransform v = asymmetric_view();
    for (const glm::dvec2 s :
         {glm::dvec2(-1250.0, 3.5), glm::dvec2(0.0, 0.0), glm::dvec2(911.0, -77.0)}) {
        const glm::dvec2 back = v.to_scene(v.to_pixels(s));
        EXPECT_NEAR(back.x, s.x, 1e-9 * (1.0 + std::abs(s.x)));
        EXPECT_NEAR(back.y, s.y, 1e-9 * (1.0 + std::abs(s.y)));
    }
    const glm::dvec2 px{17.25, 301.5};
    const glm::dvec2 again = v.to_pixels(v.to_scene(px));
    EXPECT_NEAR(again.x, px.x, tol);
    EXPECT_NEAR(again.y, px.y, tol);
}

TEST(ViewTransform, ZoomKeepsTheScenePointUnderTheCursor) {
    const ViewTransform v = asymmetric_view();
    const glm::dvec2 cursor{97.0, 251.0};
    const glm::dvec2 under = v.to_scene(cursor);
    const ViewTransform z = v.zoomed_at(cursor, 2.5);
    EXPECT_NEAR(z.pixels_per_unit, 3.7 * 2.5, tol);
    const glm::dvec2 still = z.to_pixels(under);
    EXPECT_NEAR(still.x, cursor.x, 1e-9);
    EXPECT_NEAR(still.y, cursor.y, 1e-9);
    // Zooming back restores the view.
    const ViewTransform back = z.zoomed_at(cursor, 1.0 / 2.5);
    EXPECT_NEAR(back.center.x, v.center.x, 1e-9);
    EXPECT_NEAR(back.center.y, v.center.y, 1e-9);
}

TEST(ViewTransform, ZoomIsClampedToTheLimits) {
    const ViewTransform v = asymmetric_view();
    EXPECT_EQ(v.zoomed_at({10, 10}, 1e30).pixels_per_unit, max_pixels_per_unit);
    EXPECT_EQ(v.zoomed_at({10, 10}, 1e-30).pixels_per_unit, min_pixels_per_unit);
    EXPECT_EQ(v.zoomed_at({10, 10}, 0.0).pixels_per_unit, 1.0) << "a zero factor is refused";
}

TEST(ViewTransform, PanMovesTheSceneWithTheMouse) {
    const ViewTransform v = asymmetric_view();
    const glm::dvec2 s{150.0, -40.0};
    const glm::dvec2 before = v.to_pixels(s);
    const ViewTransform p = v.panned({12.0, -7.0});
    const glm::dvec2 after = p.to_pixels(s);
    EXPECT_NEAR(after.x - before.x, 12.0, 1e-9);
    EXPECT_NEAR(after.y - before.y, -7.0, 1e-9);
}

TEST(ViewTransform, FitPutsTheBoxInsideTheMarginsAndTouchesOneOfThem) {
    const glm::dvec2 lo{310.0, -20.0}, hi{410.0, 180.0}; // 100 x 200, taller than wide
    const glm::dvec2 canvas{800.0, 500.0};
    const double margin = 40.0;
    const ViewTransform v = ViewTransform::fit(lo, hi, canvas, margin);
    const glm::dvec2 a = v.to_pixels(lo), b = v.to_pixels(hi);
    // y is the tight axis: (500 - 80) / 200 = 2.1 px per unit.
    EXPECT_NEAR(v.pixels_per_unit, 2.1, 1e-12);
    EXPECT_NEAR(std::min(a.y, b.y), margin, 1e-9);
    EXPECT_NEAR(std::max(a.y, b.y), canvas.y - margin, 1e-9);
    EXPECT_GT(std::min(a.x, b.x), margin);
    EXPECT_LT(std::max(a.x, b.x), canvas.x - margin);
    // Scene y up: the box's top (hi.y) is at the smaller pixel y.
    EXPECT_LT(b.y, a.y);
}

TEST(ViewTransform, FitOfDegenerateBoxes) {
    const glm::dvec2 canvas{640.0, 480.0};
    // One point: centred at the default zoom.
    const ViewTransform one = ViewTransform::fit({55.0, -12.0}, {55.0, -12.0}, canvas);
    EXPECT_EQ(one.pixels_per_unit, 1.0);
    EXPECT_NEAR(one.to_pixels({55.0, -12.0}).x, 320.0, tol);
    EXPECT_NEAR(one.to_pixels({55.0, -12.0}).y, 240.0, tol);
    // A horizontal segment: fitted along x only.
    const ViewTransform flat = ViewTransform::fit({100.0, 7.0}, {300.0, 7.0}, canvas, 20.0);
    EXPECT_NEAR(flat.pixels_per_unit, 600.0 / 200.0, 1e-12);
    // Empty and non-finite boxes: the default view.
    const ViewTransform empty = ViewTransform::fit({1.0, 1.0}, {0.0, 0.0}, canvas);
    EXPECT_EQ(empty.center, glm::dvec2(0.0));
    EXPECT_EQ(empty.pixels_per_unit, 1.0);
    const ViewTransform nan = ViewTransform::fit({NAN, 0.0}, {1.0, 1.0}, canvas);
    EXPECT_EQ(nan.pixels_per_unit, 1.0);
    // A canvas smaller than two margins still shows the box (margins capped at a quarter).
    const ViewTransform tiny = ViewTransform::fit({0.0, 0.0}, {10.0, 10.0}, {60.0, 60.0}, 40.0);
    EXPECT_NEAR(tiny.pixels_per_unit, 3.0, 1e-12);
}

} // namespace
} // namespace mp
