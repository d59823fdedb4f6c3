// The canvas renderer on OSMesa (no display): pixels at positions computed from the core's
// motion through the same ViewTransform the renderer is given. No reference images: every
// expected colour comes from CanvasStyle, every expected place from the core's geometry.
//
// Thresholds (8-bit channels, max over r, g, b):
//   solid  = 2: a pixel fully inside a shape (its colour is round(255 c), +-1 for rasterizer
//               rounding);
//   near   = 6: the best pixel in a small window around a curve sample, which may sit a fraction
//               of a pixel off the line's centre and so be blended at the anti-aliased edge a bit.
#include "render_test_support.hpp"

#include <render/canvas_renderer.hpp>
#include <render/gl_loader.hpp>
#include <render/shader_program.hpp>

#include <core/motion.hpp>

#include <glad/gl.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mp {
namespace {

using test::color_distance;
using test::Image;
using test::to_rgba8;

constexpr int solid = 2;
constexpr int near = 6;
constexpr int canvas_w = 640, canvas_h = 480;

Scene make_scene(CurveKind kind) {
    Scene s;
    s.curve.kind = kind;
    switch (kind) {
    case CurveKind::linear:
    case CurveKind::catmull_rom:
        s.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}, {587, 196}, {689, 251}};
        break;
    case CurveKind::bezier:
        // Two segments and one pending point.
        s.curve.points = {{110, 300}, {160, 420}, {300, 430}, {350, 320},
                          {400, 210}, {560, 190}, {640, 280}, {700, 360}};
        break;
    case CurveKind::hermite:
        s.curve.points = {{120, 250}, {330, 380}, {520, 260}, {690, 330}};
        s.curve.tangents = {{300, 240}, {260, -60}, {180, -220}, {240, 200}};
        break;
    }
    s.motion.spans.front().kind = ProfileKind::sine_constant;
    s.motion.spans.front().sine_constant = {0.2, 0.7};
    s.motion.set_duration(4.0);
    return s;
}

ViewTransform view_for(const Scene& scene, const Motion& motion,
                       glm::dvec2 canvas = {canvas_w, canvas_h}) {
    const SceneBounds b = scene_bounds(scene, motion.curve());
    return ViewTransform::fit(b.lo, b.hi, canvas);
}

class CanvasTest : public ::testing::TestWithParam<CurveKind> {
protected:
    void SetUp() override {
        ctx = test::make_context(canvas_w, canvas_h);
        ASSERT_TRUE(ctx);
        std::string error;
        renderer = CanvasRenderer::create(&error);
        ASSERT_TRUE(renderer) << error;
    }

    Image render(const Scene& scene, const Motion* motion, double t, const ViewTransform& view,
                 const CanvasStyle& style, CanvasFrame frame = {}) {
        frame.scene = &scene;
        frame.motion = motion;
        frame.t = t;
        renderer->draw(frame, view, style);
        return test::read_image(*ctx);
    }

    std::unique_ptr<OffscreenContext> ctx;
    std::unique_ptr<CanvasRenderer> renderer;
};

// Points along the curve with their distance from the start (dense enough for a nearest test).
struct CurveSample {
    glm::dvec2 position;
    double distance;
};
std::vector<CurveSample> dense_samples(const Motion& motion, int per_segment = 400) {
    std::vector<CurveSample> out;
    const Curve& c = motion.curve();
    for (int i = 0; i < c.segment_count(); ++i)
        for (int k = 0; k <= per_segment; ++k) {
            const CurveParam p{i, static_cast<double>(k) / per_segment};
            out.push_back({c.position(p), motion.arc_length().distance_at_param(p)});
        }
    return out;
}

TEST_P(CanvasTest, BallCentrePixelHasTheBallColour) {
    const Scene scene = make_scene(GetParam());
    ASSERT_TRUE(validate(scene));
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    const CanvasStyle style;
    for (const double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        const Image img = render(scene, &motion, t, view, style);
        // P(U(s(t))) from the core, through the same view transform.
        const glm::dvec2 ball = view.to_pixels(motion.at(t).position);
        ASSERT_TRUE(img.contains(int(ball.x), int(ball.y)));
        EXPECT_LE(color_distance(img.at(ball), to_rgba8(style.ball)), solid)
            << "t = " << t << " at pixel (" << ball.x << ", " << ball.y << "): got "
            << test::to_string(img.at(ball));
        // Half a radius away in four directions is still inside the disc.
        for (const glm::dvec2 d :
             {glm::dvec2(4, 0), glm::dvec2(-4, 0), glm::dvec2(0, 4), glm::dvec2(0, -4)})
            EXPECT_LE(color_distance(img.at(ball + d), to_rgba8(style.ball)), solid) << "t = " << t;
    }
}

TEST_P(CanvasTest, PixelsFarFromEverythingAreBackground) {
    const Scene scene = make_scene(GetParam());
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    CanvasStyle style;
    style.show_grid = false;
    style.show_tangents = false;
    const double t = 0.4;
    const Image img = render(scene, &motion, t, view, style);

    // Everything drawn, as pixel positions: curve, polygon and handle lines, points, the ball.
    std::vector<glm::dvec2> drawn;
    for (const CurveSample& s : dense_samples(motion))
        drawn.push_back(view.to_pixels(s.position));
    const auto& pts = scene.curve.points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        for (int k = 0; k <= 200; ++k)
            drawn.push_back(view.to_pixels(glm::mix(pts[i], pts[i + 1], k / 200.0)));
    const glm::dvec2 ball = view.to_pixels(motion.at(t).position);
    const double clearance = 16.0; // > ball radius 9 + outline + feather, > every line half width

    int checked = 0;
    for (int y = 3; y < canvas_h; y += 11)
        for (int x = 5; x < canvas_w; x += 13) {
            const glm::dvec2 c(x + 0.5, y + 0.5);
            double d = glm::distance(c, ball);
            for (const glm::dvec2& p : drawn)
                d = std::min(d, glm::distance(c, p));
            if (d < clearance) continue;
            ++checked;
            ASSERT_LE(color_distance(img.at(x, y), to_rgba8(style.background)), 1)
                << "pixel (" << x << ", " << y << ") is " << d << " px from the drawing, got "
                << test::to_string(img.at(x, y));
        }
    EXPECT_GT(checked, 1000) << "the clearance left too few pixels to check";
}

TEST_P(CanvasTest, SampledCurvePointsAreDrawnInCurveOrTraceColour) {
    const Scene scene = make_scene(GetParam());
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    CanvasStyle style;
    style.show_control_polygon = false;
    style.show_tangents = false;
    style.trace_tick_count = 0;
    const double t = 0.55;
    const Image img = render(scene, &motion, t, view, style);
    const MotionSample ball = motion.at(t);
    const double ball_distance = ball.s * motion.length();

    int checked = 0;
    for (const CurveSample& s : dense_samples(motion, 40)) {
        const glm::dvec2 p = view.to_pixels(s.position);
        // Skip samples under a control point or the ball, and the trace's end right at the ball.
        bool covered = glm::distance(p, view.to_pixels(ball.position)) < style.ball_radius_px + 4.0;
        for (const glm::dvec2 cp : scene.curve.points)
            covered = covered || glm::distance(p, view.to_pixels(cp)) < style.point_radius_px + 4.0;
        if (covered || std::abs(s.distance - ball_distance) < 8.0 / view.pixels_per_unit) continue;
        const bool passed = s.distance < ball_distance;
        const glm::vec4 expected = passed ? style.trace : style.curve;
        ++checked;
        EXPECT_LE(img.nearest_distance(p, to_rgba8(expected), 1), near)
            << (passed ? "trace" : "curve") << " missing near (" << p.x << ", " << p.y << ")";
    }
    EXPECT_GT(checked, 60);
}

INSTANTIATE_TEST_SUITE_P(AllCurveKinds, CanvasTest,
                         ::testing::Values(CurveKind::linear, CurveKind::catmull_rom,
                                           CurveKind::bezier, CurveKind::hermite),
                         [](const auto& info) {
                             std::string name(to_string(info.param));
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

class CanvasPixels : public CanvasTest {};

TEST_F(CanvasPixels, BezierAnchorsHandlesAndPendingPointsDiffer) {
    const Scene scene = make_scene(CurveKind::bezier);
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    CanvasStyle style;
    style.show_control_polygon = false;
    style.show_grid = false;
    CanvasFrame frame;
    frame.selected_point = 4;
    frame.hovered_point = 3;
    frame.show_ball = false; // at t = 0 it would sit on anchor 0
    const Image img = render(scene, &motion, 0.0, view, style, frame);
    auto centre = [&](int i) {
        return view.to_pixels(scene.curve.points[static_cast<std::size_t>(i)]);
    };

    EXPECT_EQ(point_role(scene.curve, 0), PointRole::anchor);
    EXPECT_EQ(point_role(scene.curve, 2), PointRole::handle);
    EXPECT_EQ(point_role(scene.curve, 7), PointRole::pending);
    EXPECT_EQ(point_role(scene.curve, 8), PointRole::point) << "out of range";

    for (const int i : {0, 6})
        EXPECT_LE(color_distance(img.at(centre(i)), to_rgba8(style.point)), solid)
            << "anchor " << i << " got " << test::to_string(img.at(centre(i)));
    for (const int i : {1, 2, 5})
        EXPECT_LE(color_distance(img.at(centre(i)), to_rgba8(style.handle_point)), solid)
            << "handle " << i;
    EXPECT_LE(color_distance(img.at(centre(4)), to_rgba8(style.selected_point)), solid)
        << "selected";
    // Pending: a hollow ring. Its centre shows the background, its rim the pending colour.
    EXPECT_LE(color_distance(img.at(centre(7)), to_rgba8(style.background)), solid);
    EXPECT_LE(img.nearest_distance(centre(7) + glm::dvec2(style.point_radius_px - 0.9, 0.0),
                                   to_rgba8(style.pending_point), 0),
              solid);
    // Hovered anchor 3: a halo ring at radius + 4 (1.5 px wide, 80% opaque), beyond the point.
    const glm::dvec2 halo = centre(3) + glm::dvec2(0.0, -(style.point_radius_px + 3.25));
    const glm::vec4 expected_halo = glm::mix(style.background, style.selected_point, 0.8f);
    EXPECT_LE(img.nearest_distance(halo, to_rgba8(expected_halo), 0), 6)
        << "got " << test::to_string(img.at(halo));
}

TEST_F(CanvasPixels, HermiteTangentHandlesSitAtTheArrowTips) {
    const Scene scene = make_scene(CurveKind::hermite);
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    CanvasStyle style;
    style.show_grid = false;
    const Image img = render(scene, &motion, 0.0, view, style);
    for (std::size_t i = 0; i < scene.curve.points.size(); ++i) {
        const glm::dvec2 p = view.to_pixels(scene.curve.points[i]);
        const glm::dvec2 tip = view.to_pixels(
            scene.curve.points[i] + scene.curve.tangents[i] * double(style.tangent_scale));
        const glm::dvec2 dir = glm::normalize(tip - p);
        // Beyond the tip, on the handle's ring (radius 5, 2 px wide, solid for 3.5 <= d <= 4.5):
        // only the ring is there, and one pixel of the 3 x 3 around d = 4 lies in the solid band.
        const glm::dvec2 rim = tip + dir * (style.point_radius_px - 1.0);
        EXPECT_LE(img.nearest_distance(rim, to_rgba8(style.tangent), 1), solid) << "point " << i;
        // Halfway along the shaft.
        EXPECT_LE(img.nearest_distance(glm::mix(p, tip, 0.5), to_rgba8(style.tangent), 1), near)
            << "point " << i;
    }
}

TEST_F(CanvasPixels, AFreeHermitePointShowsItsInHandleOnlyThen) {
    Scene scene = make_scene(CurveKind::hermite);
    const Motion motion(scene);
    const ViewTransform view = view_for(scene, motion);
    CanvasStyle style;
    style.show_grid = false;
    const std::size_t i = 1;
    const glm::dvec2 in_tangent = scene.curve.tangents[i] * glm::dvec2(0.5, -1.5);
    const auto in_rim = [&](const Scene& s) {
        const glm::dvec2 p = view.to_pixels(s.curve.points[i]);
        const glm::dvec2 q =
            view.to_pixels(s.curve.points[i] - in_tangent * double(style.tangent_scale));
        return q + glm::normalize(q - p) * (style.point_radius_px - 1.0);
    };
    // Mirrored (every point of a file without in tangents): one arrow, no in handle.
    const Image one = render(scene, &motion, 0.0, view, style);
    EXPECT_GT(one.nearest_distance(in_rim(scene), to_rgba8(style.tangent), 1), solid);
    // Free with its own in tangent: a ring at P - T_in * tangent_scale.
    scene.curve.tangents_in = scene.curve.tangents;
    scene.curve.tangents_in[i] = in_tangent;
    scene.curve.handle_types.assign(scene.curve.points.size(), HandleType::mirrored);
    scene.curve.handle_types[i] = HandleType::free;
    const Motion free_motion(scene);
    const Image two = render(scene, &free_motion, 0.0, view, style);
    EXPECT_LE(two.nearest_distance(in_rim(scene), to_rgba8(style.tangent), 1), solid);
}

TEST_F(CanvasPixels, GridSpacingFollowsZoomAndLinesLandOnComputedColumns) {
    // 1-2-5 steps: at 2 px per unit the smallest step >= 24 px is 20 units, majors every 100.
    EXPECT_EQ(grid_spacing(2.0, 24.0).minor, 20.0);
    EXPECT_EQ(grid_spacing(2.0, 24.0).major, 100.0);
    EXPECT_EQ(grid_spacing(0.048, 24.0).minor, 500.0);
    EXPECT_EQ(grid_spacing(0.048, 24.0).major, 1000.0);
    EXPECT_NEAR(grid_spacing(240.0, 24.0).minor, 0.1, 1e-15);

    const Scene empty;
    ViewTransform view;
    view.center = {123.4, 56.7};
    view.pixels_per_unit = 2.0;
    view.canvas_size = {canvas_w, canvas_h};
    const CanvasStyle style;
    const Image img = render(empty, nullptr, 0.0, view, style);
    // A row between the horizontal lines at scene y = 40 and 60.
    const int row = static_cast<int>(std::floor(view.to_pixels({0.0, 50.0}).y));
    auto column = [&](double x) {
        return static_cast<int>(std::floor(view.to_pixels({x, 0.0}).x));
    };
    EXPECT_LE(color_distance(img.at(column(140.0), row), to_rgba8(style.grid)), solid) << "minor";
    EXPECT_LE(color_distance(img.at(column(100.0), row), to_rgba8(style.grid_major)), solid)
        << "major";
    EXPECT_LE(color_distance(img.at(column(0.0), row), to_rgba8(style.grid_axis)), solid) << "axis";
    EXPECT_LE(color_distance(img.at(column(130.0), row), to_rgba8(style.background)), solid)
        << "between";
    // And one pixel beside a line is background: the lines are one pixel wide.
    EXPECT_LE(color_distance(img.at(column(140.0) + 1, row), to_rgba8(style.background)), solid);
}

TEST_F(CanvasPixels, TessellationFollowsPixelsWhenZoomedFarIn) {
    // One Catmull-Rom segment region zoomed so the curve is ~20 000 px long: a constant vertex
    // count per segment would cut chords hundreds of pixels off the curve.
    Scene scene = make_scene(CurveKind::catmull_rom);
    const Motion motion(scene);
    ViewTransform view;
    view.canvas_size = {canvas_w, canvas_h};
    view.pixels_per_unit = 40.0;
    view.center = motion.curve().position(CurveParam{2, 0.4});
    CanvasStyle style;
    style.show_control_polygon = false;
    style.show_grid = false;
    const Image img = render(scene, &motion, 0.0, view, style);
    int checked = 0;
    for (int k = 0; k <= 20000; ++k) {
        const glm::dvec2 p = view.to_pixels(motion.curve().position(CurveParam{2, k / 20000.0}));
        if (p.x < 4 || p.y < 4 || p.x > canvas_w - 4 || p.y > canvas_h - 4) continue;
        ++checked;
        ASSERT_LE(img.nearest_distance(p, to_rgba8(style.curve), 1), near)
            << "curve missing at (" << p.x << ", " << p.y << ")";
    }
    EXPECT_GT(checked, 100);
}

TEST_F(CanvasPixels, DrawsIntoTheViewportRectangleAndRestoresGlState) {
    const Scene scene = make_scene(CurveKind::catmull_rom);
    const Motion motion(scene);
    const glm::ivec2 origin{60, 40};
    const glm::dvec2 canvas{300, 200};
    const ViewTransform view = view_for(scene, motion, canvas);
    CanvasStyle style;

    glDisable(GL_SCISSOR_TEST);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // State an ImGui-like caller might leave behind.
    glViewport(1, 2, 3, 4);
    glScissor(5, 6, 7, 8);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);

    CanvasFrame frame;
    frame.scene = &scene;
    frame.motion = &motion;
    frame.t = 0.35;
    renderer->draw(frame, view, style, origin);

    GLint v[4], s[4], src = 0, dst = 0, bound = 0, program = -1;
    glGetIntegerv(GL_VIEWPORT, v);
    glGetIntegerv(GL_SCISSOR_BOX, s);
    glGetIntegerv(GL_BLEND_SRC_RGB, &src);
    glGetIntegerv(GL_BLEND_DST_RGB, &dst);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &bound);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    GLfloat clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    EXPECT_EQ((std::vector<GLint>(v, v + 4)), (std::vector<GLint>{1, 2, 3, 4}));
    EXPECT_EQ((std::vector<GLint>(s, s + 4)), (std::vector<GLint>{5, 6, 7, 8}));
    EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(src, GL_ONE);
    EXPECT_EQ(dst, GL_ZERO);
    EXPECT_EQ(bound, static_cast<GLint>(vao));
    EXPECT_EQ(program, 0);
    EXPECT_FLOAT_EQ(clear[1], 0.2f);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);

    const Image img = test::read_image(*ctx);
    // GL's origin is bottom-left; the image's top row is row 0.
    const int top = canvas_h - origin.y - static_cast<int>(canvas.y);
    const test::Rgba8 magenta{255, 0, 255, 255};
    EXPECT_LE(color_distance(img.at(origin.x - 1, top + 10), magenta), solid) << "left of the rect";
    EXPECT_LE(color_distance(img.at(origin.x + 300, top + 10), magenta), solid) << "right of it";
    EXPECT_LE(color_distance(img.at(origin.x + 10, top - 1), magenta), solid) << "above it";
    EXPECT_LE(color_distance(img.at(origin.x + 10, top + 200), magenta), solid) << "below it";
    EXPECT_LE(color_distance(img.at(origin.x + 2, top + 2), to_rgba8(style.background)), solid);
    // The ball, offset by the rectangle's corner.
    const glm::dvec2 ball = view.to_pixels(motion.at(0.35).position) + glm::dvec2(origin.x, top);
    EXPECT_LE(color_distance(img.at(ball), to_rgba8(style.ball)), solid);
}

TEST_F(CanvasPixels, DegenerateScenesDrawWithoutBreaking) {
    const CanvasStyle style;
    ViewTransform view;
    view.canvas_size = {canvas_w, canvas_h};
    view.center = {40.0, 30.0};

    Scene one;
    one.curve.points = {{52.0, 21.0}};
    ASSERT_TRUE(validate(one));
    const Motion motion(one);
    const Image img = render(one, &motion, 0.5, view, style);
    // The ball sits on the only point and hides it.
    EXPECT_LE(color_distance(img.at(view.to_pixels({52.0, 21.0})), to_rgba8(style.ball)), solid);

    // Hermite with a missing tangent: points only, no curve, no assertion.
    Scene broken = make_scene(CurveKind::hermite);
    broken.curve.tangents.pop_back();
    const ViewTransform v2 = ViewTransform::fit({100, 200}, {700, 400}, {canvas_w, canvas_h});
    const Image img2 = render(broken, nullptr, 0.0, v2, style);
    EXPECT_LE(color_distance(img2.at(v2.to_pixels(broken.curve.points[1])), to_rgba8(style.point)),
              solid);
    const glm::dvec2 mid =
        v2.to_pixels(glm::mix(broken.curve.points[1], broken.curve.points[2], 0.5));
    EXPECT_GT(img2.nearest_distance(mid, to_rgba8(style.curve), 3), 40) << "no curve expected";

    // No scene: just the background.
    CanvasFrame nothing;
    renderer->draw(nothing, view, style);
    EXPECT_LE(color_distance(test::read_image(*ctx).at(5, 5), to_rgba8(style.background)), solid);
}

TEST_F(CanvasPixels, ShaderErrorsNameTheShader) {
    const std::string_view vert = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    std::string error;
    ShaderProgram bad = ShaderProgram::create(
        "broken", vert, "#version 330 core\nvoid main() { nonsense; }\n", &error);
    EXPECT_FALSE(bad.valid());
    EXPECT_NE(error.find("broken.frag: compile failed"), std::string::npos) << error;

    // Both stages compile, but a program without a fragment main() does not link.
    error.clear();
    ShaderProgram unlinked = ShaderProgram::create(
        "mismatch", vert, "#version 330 core\nout vec4 o;\nvoid helper() { o = vec4(1.0); }\n",
        &error);
    EXPECT_FALSE(unlinked.valid());
    EXPECT_NE(error.find("mismatch: link failed"), std::string::npos) << error;
}

TEST_F(CanvasPixels, LoaderRefusesAMissingProcFunction) {
    const char* why = nullptr;
    EXPECT_FALSE(load_gl(nullptr, &why));
    ASSERT_NE(why, nullptr);
    EXPECT_NE(std::string(why).find("get-proc-address"), std::string::npos);
}

} // namespace
} // namespace mp
