// The spacing display and the onion skin on OSMesa: the frame dots and the ghosts are where the
// core puts the ball at those frames (Motion::at_frame through the ViewTransform the renderer is
// given), in the overlay's colours; the trace's fixed ticks are gone when the dots are on.
//
// Thresholds (8-bit channels, max over r, g, b): solid = 2 for a pixel well inside a disc;
// blend = 3 for a ghost's centre against alpha * ghost + (1 - alpha) * the pixel without it.
#include "render_test_support.hpp"

#include <render/canvas_renderer.hpp>
#include <render/gl_loader.hpp>

#include <core/frame_spacing.hpp>
#include <core/motion.hpp>

#include <glm/geometric.hpp>

#include <cmath>

namespace mp {
namespace {

using test::color_distance;
using test::Image;
using test::to_rgba8;

constexpr int solid = 2;
constexpr int blend = 3;
constexpr int canvas_w = 640, canvas_h = 480;

Scene make_scene() {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}, {587, 196}, {689, 251}};
    s.motion.spans.front().kind = ProfileKind::sine_constant;
    s.motion.spans.front().sine_constant = {0.2, 0.7};
    s.motion.set_duration(2.0); // 48 frames at 24 fps
    return s;
}

class SpacingRender : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = test::make_context(canvas_w, canvas_h);
        ASSERT_TRUE(ctx);
        std::string error;
        renderer = CanvasRenderer::create(&error);
        ASSERT_TRUE(renderer) << error;
        motion.emplace(scene);
        const SceneBounds b = scene_bounds(scene, motion->curve());
        view = ViewTransform::fit(b.lo, b.hi, {canvas_w, canvas_h});
    }
    Image render(double t, const SpacingOverlay* spacing, const OnionSkin* onion,
                 bool show_ball = true) {
        CanvasFrame frame;
        frame.scene = &scene;
        frame.motion = &*motion;
        frame.t = t;
        frame.show_ball = show_ball;
        frame.spacing = spacing;
        frame.onion = onion;
        renderer->draw(frame, view, style);
        return test::read_image(*ctx);
    }
    // True when p is at least `gap` pixels from every control point and from the ball at t.
    bool clear_of_others(glm::dvec2 p, double t, double gap) const {
        for (const glm::dvec2& q : scene.curve.points)
            if (glm::distance(view.to_pixels(q), p) < gap) return false;
        return glm::distance(view.to_pixels(motion->at(t).position), p) >= gap;
    }

    Scene scene = make_scene();
    std::optional<Motion> motion;
    ViewTransform view;
    CanvasStyle style;
    std::unique_ptr<OffscreenContext> ctx;
    std::unique_ptr<CanvasRenderer> renderer;
};

TEST_F(SpacingRender, EveryShownFrameHasADotWhereTheBallIsAtThatFrame) {
    for (const int step : {1, 2, 3}) {
        SpacingOverlay overlay;
        const FrameSpacing spacing = frame_spacing(*motion, scene.motion.fps, step);
        set_ticks(overlay, spacing, 0);
        ASSERT_EQ(overlay.ticks.size(), static_cast<std::size_t>(48 / step + 1));
        const double t = 0.5;
        const Image img = render(t, &overlay, nullptr);
        int checked = 0;
        for (const FrameMark& m : spacing.marks) {
            const glm::dvec2 p =
                view.to_pixels(motion->at_frame(m.frame, scene.motion.fps).position);
            if (!clear_of_others(p, t, style.ball_radius_px + 8.0) || m.key) continue;
            ++checked;
            EXPECT_LE(color_distance(img.at(p), to_rgba8(overlay.dot)), solid)
                << "step " << step << " frame " << m.frame << " at (" << p.x << ", " << p.y
                << "): got " << test::to_string(img.at(p));
        }
        EXPECT_GT(checked, 48 / step / 2) << "most dots were checked";
    }
}

TEST_F(SpacingRender, KeyFramesAreRingedAndSpeedColoursRunSlowToFast) {
    SpacingOverlay overlay;
    overlay.colour_by_speed = true;
    const FrameSpacing spacing = frame_spacing(*motion, scene.motion.fps);
    set_ticks(overlay, spacing, 0);
    const Image img = render(0.0, &overlay, nullptr, false);
    // The last frame is a key: its 2 px ring is centred key_ring_radius_px - 1 px from the dot.
    const glm::dvec2 end = view.to_pixels(spacing.marks.back().sample.position);
    ASSERT_TRUE(spacing.marks.back().key);
    const double r = overlay.key_ring_radius_px - 1.0;
    int ring_hits = 0;
    for (const glm::dvec2 d :
         {glm::dvec2(r, 0), glm::dvec2(-r, 0), glm::dvec2(0, r), glm::dvec2(0, -r)})
        ring_hits += color_distance(img.at(end + d), to_rgba8(overlay.key_ring)) <= solid + 4;
    EXPECT_EQ(ring_hits, 4);
    // Frame 0 is at rest (slow colour), the fastest mark is the fast colour.
    std::size_t fastest = 0;
    for (std::size_t i = 0; i < spacing.marks.size(); ++i)
        if (std::abs(spacing.marks[i].speed) == spacing.max_speed) fastest = i;
    const glm::dvec2 fast = view.to_pixels(spacing.marks[fastest].sample.position);
    ASSERT_TRUE(clear_of_others(fast, 0.0, 8.0));
    EXPECT_LE(color_distance(img.at(fast), to_rgba8(overlay.fast)), solid);
    const SpacingTick& mid = overlay.ticks[6];
    const glm::dvec2 p6 = view.to_pixels(mid.position);
    ASSERT_TRUE(clear_of_others(p6, 0.0, 8.0));
    EXPECT_LE(color_distance(img.at(p6), to_rgba8(tick_colour(overlay, mid))), solid);
    EXPECT_GT(mid.speed, 0.0f);
    EXPECT_LT(mid.speed, 1.0f);
}

TEST_F(SpacingRender, TheTraceTicksAreReplacedByTheDots) {
    // Without the overlay the trace has a tick at t = 0.25; with an empty overlay it has none.
    const double t = 0.9;
    const glm::dvec2 tick = view.to_pixels(motion->at(0.25).position);
    ASSERT_TRUE(clear_of_others(tick, t, 12.0));
    const Image with_ticks = render(t, nullptr, nullptr);
    EXPECT_LE(color_distance(with_ticks.at(tick), to_rgba8(style.trace_tick)), solid);
    SpacingOverlay none;
    const Image without = render(t, &none, nullptr);
    EXPECT_LE(color_distance(without.at(tick), to_rgba8(style.trace)), solid);
}

TEST_F(SpacingRender, GhostsAreAtTheirFramesFadingWithDistance) {
    const double fps = scene.motion.fps;
    const long current = 20;
    OnionSkin skin;
    set_ghosts(skin, *motion, fps, current, 2, 5); // frames 10, 15, 25, 30
    ASSERT_EQ(skin.ghosts.size(), 4u);
    const double t = frame_time(current, fps) / motion->duration();
    const Image plain = render(t, nullptr, nullptr);
    const Image ghosts = render(t, nullptr, &skin);
    for (const OnionGhost& g : skin.ghosts) {
        const long frame = current + 5 * g.distance;
        const glm::dvec2 p = view.to_pixels(motion->at_frame(frame, fps).position);
        EXPECT_EQ(g.position, motion->at_frame(frame, fps).position);
        for (const OnionGhost& other : skin.ghosts)
            if (&other != &g) {
                ASSERT_GT(glm::distance(view.to_pixels(other.position), p),
                          2.0 * skin.radius_px + 2.0);
            }
        ASSERT_TRUE(clear_of_others(p, t, 2.0 * skin.radius_px + 2.0));
        const float a = ghost_alpha(skin, g.distance);
        const glm::vec4 c = g.distance < 0 ? skin.before : skin.after;
        const test::Rgba8 under = plain.at(p);
        test::Rgba8 want{};
        for (int i = 0; i < 3; ++i)
            want[static_cast<std::size_t>(i)] = static_cast<int>(std::lround(
                a * 255.0f * c[i] + (1.0f - a) * float(under[static_cast<std::size_t>(i)])));
        want[3] = 255;
        EXPECT_LE(color_distance(ghosts.at(p), want), blend)
            << "ghost " << g.distance << ": got " << test::to_string(ghosts.at(p)) << " want "
            << test::to_string(want);
    }
    EXPECT_FLOAT_EQ(ghost_alpha(skin, 1), skin.nearest_alpha);
    EXPECT_FLOAT_EQ(ghost_alpha(skin, -2), skin.nearest_alpha / 2.0f);
}

} // namespace
} // namespace mp
