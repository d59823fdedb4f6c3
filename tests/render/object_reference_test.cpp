// The moving object as an arrow or a sprite turned to the heading, and the reference image under
// the path, on OSMesa. Expected places come from the core (motion, heading_at) through the same
// ViewTransform and the renderer's own geometry functions; expected colours from CanvasStyle and
// the test's own pixels, blended by the opacity (straight alpha over the background).
// Thresholds as in canvas_renderer_test.cpp: solid = 2 (+1 for the linear filter's sub-texel
// offset at a pixel centre), near = 6.
#include "render_test_support.hpp"

#include <render/canvas_renderer.hpp>

#include <core/heading.hpp>
#include <core/motion.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace mp {
namespace {

using test::color_distance;
using test::Image;
using test::Rgba8;
using test::to_rgba8;

constexpr int solid = 3;
constexpr int canvas_w = 640, canvas_h = 480;

class ObjectReferenceTest : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = test::make_context(canvas_w, canvas_h);
        ASSERT_TRUE(ctx);
        std::string error;
        renderer = CanvasRenderer::create(&error);
        ASSERT_TRUE(renderer) << error;
        style.show_grid = false; // the expected colours below are over the plain background
    }
    Image render(CanvasFrame frame, const ViewTransform& view) {
        renderer->draw(frame, view, style);
        return test::read_image(*ctx);
    }
    std::unique_ptr<OffscreenContext> ctx;
    std::unique_ptr<CanvasRenderer> renderer;
    CanvasStyle style;
};

Rgba8 over(glm::vec4 background, Rgba8 c, double opacity) {
    Rgba8 out{};
    for (int i = 0; i < 3; ++i)
        out[i] =
            static_cast<int>(std::lround(background[i] * 255.0 * (1.0 - opacity) + c[i] * opacity));
    out[3] = 255;
    return out;
}

TEST_F(ObjectReferenceTest, ArrowPointsAlongTheTangentAtTheBall) {
    Scene scene;
    scene.curve.kind = CurveKind::hermite;
    scene.curve.points = {{120, 250}, {330, 380}, {520, 260}};
    scene.curve.tangents = {{300, 240}, {260, -60}, {180, -220}};
    scene.object.shape = ObjectShape::arrow;
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {});
    const SceneBounds b = scene_bounds(scene, motion.curve());
    const ViewTransform view = ViewTransform::fit(b.lo, b.hi, {canvas_w, canvas_h});
    for (const double t : {0.2, 0.45, 0.8}) {
        const MotionSample m = motion.at(t);
        const HeadingSample h = heading_at(track, motion, m);
        // The heading is the tangent's direction, in pixels too.
        const glm::dvec2 d = motion.curve().derivative(m.param);
        const glm::dvec2 tangent_px =
            glm::normalize(view.to_pixels(m.position + 1e-3 * d) - view.to_pixels(m.position));
        const glm::vec2 dir = heading_direction_px(h.angle);
        ASSERT_NEAR(glm::dot(glm::dvec2(dir), tangent_px), 1.0, 1e-6) << "t = " << t;

        CanvasFrame frame;
        frame.scene = &scene;
        frame.motion = &motion;
        frame.t = t;
        const ObjectDrawing object = object_drawing(scene.object, track, motion, m);
        frame.object = &object;
        const Image img = render(frame, view);
        const glm::vec2 c(view.to_pixels(m.position));
        const ArrowGeometry a =
            arrow_geometry(c, h.angle, arrow_length_per_ball_radius * style.ball_radius_px);
        const Rgba8 ball = to_rgba8(style.ball);
        auto px = [](glm::vec2 p) { return glm::dvec2(p); };
        // On the shaft just behind the tip, and halfway along both barbs: the arrow's colour.
        EXPECT_LE(color_distance(img.at(px(a.tip - 2.0f * dir)), ball), solid) << "t = " << t;
        EXPECT_LE(color_distance(img.at(px(0.5f * (a.tip + a.barb_left))), ball), solid);
        EXPECT_LE(color_distance(img.at(px(0.5f * (a.tip + a.barb_right))), ball), solid);
        // Where the barbs would be if it pointed backwards: not the arrow (so it points forward).
        const glm::vec2 wrong = a.tail + 0.5f * (a.barb_left - a.tip) * -1.0f;
        EXPECT_GT(color_distance(img.at(px(a.tail - 0.5f * (a.barb_left - a.tip))), ball), 60)
            << "t = " << t;
        EXPECT_GT(color_distance(img.at(px(wrong)), ball), 60) << "t = " << t;
        // No ball: beside the shaft, inside the ball's radius, is not the ball's colour.
        const glm::vec2 left{dir.y, -dir.x};
        EXPECT_GT(color_distance(img.at(px(c + 6.0f * left)), ball), 60) << "t = " << t;
    }
}

TEST_F(ObjectReferenceTest, SpriteIsTurnedToTheHeading) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{100, 100}, {300, 260}};
    scene.object.shape = ObjectShape::sprite;
    scene.object.sprite = "test.png";
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {});
    // 8 x 4: the left half blue, the right half (the front) yellow, opaque.
    std::vector<std::uint8_t> rgba;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            for (const int v : x < 4 ? std::array{40, 60, 230, 255} : std::array{240, 220, 30, 255})
                rgba.push_back(static_cast<std::uint8_t>(v));
    const ImagePixels sprite{rgba.data(), 8, 4, 1};
    const ViewTransform view{{200.0, 180.0}, 1.5, {canvas_w, canvas_h}};
    const MotionSample m = motion.at(0.5);
    const ObjectDrawing object = object_drawing(scene.object, track, motion, m, sprite);
    CanvasFrame frame;
    frame.scene = &scene;
    frame.motion = &motion;
    frame.t = 0.5;
    frame.object = &object;
    const Image img = render(frame, view);
    const glm::dvec2 c = view.to_pixels(m.position);
    const glm::dvec2 dir(heading_direction_px(object.heading));
    const double size = sprite_size_per_ball_radius * style.ball_radius_px;
    EXPECT_LE(color_distance(img.at(c + 0.3 * size * dir), Rgba8{240, 220, 30, 255}), solid);
    EXPECT_LE(color_distance(img.at(c - 0.3 * size * dir), Rgba8{40, 60, 230, 255}), solid);
}

// A 2 x 2 reference image (red, green / blue, white) over [0, 200]^2 under a horizontal line
// through its middle: at each quadrant's centre the image's colour at the opacity over the
// background, on the line the curve's colour (the path lies over the image), for two views.
TEST_F(ObjectReferenceTest, ReferenceImageLiesUnderThePathAtItsPlaceAndOpacity) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{-60, 100}, {260, 100}};
    scene.reference_image = ReferenceImageSpec{"ref.png", 0.6, {0.0, 0.0}, 200.0};
    const std::vector<std::uint8_t> rgba = {230, 30, 20,  255, 20,  200, 40,  255,
                                            30,  40, 220, 255, 250, 250, 250, 255};
    const ReferenceLayer layer = reference_layer(*scene.reference_image, {rgba.data(), 2, 2, 7});
    EXPECT_EQ(layer.hi, glm::dvec2(200.0, 200.0));
    const Motion motion(scene);
    for (const ViewTransform& view : {ViewTransform{{100.0, 100.0}, 2.0, {canvas_w, canvas_h}},
                                      ViewTransform{{60.0, 130.0}, 1.3, {canvas_w, canvas_h}}}) {
        CanvasFrame frame;
        frame.scene = &scene;
        frame.motion = &motion;
        frame.show_ball = false;
        frame.reference = &layer;
        const Image img = render(frame, view);
        const struct {
            glm::dvec2 at;
            Rgba8 color;
        } quadrants[] = {{{50, 150}, {230, 30, 20, 255}},
                         {{150, 150}, {20, 200, 40, 255}},
                         {{50, 50}, {30, 40, 220, 255}},
                         {{150, 50}, {250, 250, 250, 255}}};
        for (const auto& q : quadrants) {
            const glm::dvec2 p = view.to_pixels(q.at);
            const Rgba8 expected = over(style.background, q.color, 0.6);
            EXPECT_LE(color_distance(img.at(p), expected), solid)
                << "scene (" << q.at.x << ", " << q.at.y << ") pixel (" << p.x << ", " << p.y
                << "): got " << test::to_string(img.at(p)) << ", expected "
                << test::to_string(expected);
        }
        const glm::dvec2 on_line = view.to_pixels({100.0, 100.0});
        EXPECT_LE(color_distance(img.at(on_line), to_rgba8(style.curve)), solid)
            << test::to_string(img.at(on_line));
        // Outside the image: the background.
        const glm::dvec2 outside = view.to_pixels({230.0, 180.0});
        EXPECT_LE(color_distance(img.at(outside), to_rgba8(style.background)), solid);
    }
}

} // namespace
} // namespace mp
