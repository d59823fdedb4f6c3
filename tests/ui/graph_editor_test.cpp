// The graphs in the whole editor, driven headlessly (ImGui frames with synthetic input): a drag on
// the velocity graph's trapezoid corner edits t1 as one undo step, the wheel zooms the time axis
// about the pointer and F over a graph fits it again (ui/velocity_plot.cpp routing the input to
// ui/graph_edit.hpp and ui/graph_view.hpp).
#include "ui/editor.hpp"

#include "ui_test_support.hpp"

#include <gtest/gtest.h>

#include <imgui.h>

#include <glm/common.hpp>

namespace mp {
namespace {

constexpr const char* trapezoid_scene = R"({
  "version": 1,
  "curve": { "kind": "linear", "points": [[100.0, 300.0], [700.0, 300.0]] },
  "motion": { "profile": "trapezoid", "t1": 0.2, "t2": 0.8, "derived": "v", "duration": 4.0,
              "arc_length": { "method": "exact", "resolution": 0.05 } }
})";

class GraphEditorTest : public ::testing::Test {
protected:
    test::TempDir dir;
    test::ImGuiHarness ui;

    // Window pixel of graph point g on `kind`'s graph as drawn in the last frame.
    static glm::dvec2 screen(const Editor& e, GraphKind kind, glm::dvec2 g) {
        const GraphRect& r = e.graphs().rects[static_cast<std::size_t>(kind)];
        EXPECT_TRUE(r.drawn);
        return glm::floor(r.to_screen(e.graphs().view, g) + 0.5);
    }
    const TrapezoidProfile& trapezoid(const Editor& e) {
        return e.document().scene().motion.spans[0].trapezoid;
    }
};

TEST_F(GraphEditorTest, DraggingATrapezoidCornerIsOneUndoStep) {
    test::write_text(dir / "trap.json", trapezoid_scene);
    Editor e(test::test_options(dir.path() / "state", dir / "trap.json"));
    ui.frames(e, 3);
    ASSERT_EQ(e.document().scene().motion.spans[0].kind, ProfileKind::trapezoid);
    // One span over the whole motion from place 0 to 1: the corner is at (t1, v).
    const glm::dvec2 from = screen(e, GraphKind::velocity, {0.2, 1.25});
    const glm::dvec2 to = screen(e, GraphKind::velocity, {0.35, 1.25});
    const double per_pixel = 1.0 / (e.graphs().rects[0].hi.x - e.graphs().rects[0].lo.x);
    ui.drag(e, from, to);
    ui.frames(e, 2);
    EXPECT_NEAR(trapezoid(e).t1, 0.35, 2.0 * per_pixel);
    EXPECT_EQ(trapezoid(e).t2, 0.8);
    EXPECT_NEAR(trapezoid(e).v * (1.0 + trapezoid(e).t2 - trapezoid(e).t1) / 2.0, 1.0, 1e-12);
    EXPECT_EQ(e.document().undo_label(), "Drag t1 of span 0 on the graph");
    // Ctrl+Z once: the corner is back, and there is nothing older to undo.
    ui.tap(e, 'Z', true);
    ui.frames(e, 1);
    EXPECT_EQ(trapezoid(e).t1, 0.2);
    EXPECT_FALSE(e.document().can_undo());
}

TEST_F(GraphEditorTest, ADragPastTheOtherCornerSaysWhyInTheStatusBar) {
    test::write_text(dir / "trap.json", trapezoid_scene);
    Editor e(test::test_options(dir.path() / "state", dir / "trap.json"));
    ui.frames(e, 3);
    ui.drag(e, screen(e, GraphKind::velocity, {0.2, 1.25}),
            screen(e, GraphKind::velocity, {0.95, 1.25}));
    EXPECT_EQ(trapezoid(e).t1, 0.8); // stopped at t2: a triangle
    EXPECT_NE(e.status().message().text.find("Clamped: t1 stays in [0, 0.8]"), std::string::npos)
        << e.status().message().text;
}

TEST_F(GraphEditorTest, TheWheelZoomsTimeAboutThePointerAndFFits) {
    test::write_text(dir / "trap.json", trapezoid_scene);
    Editor e(test::test_options(dir.path() / "state", dir / "trap.json"));
    ui.frames(e, 3);
    // Zoom the canvas first, so that a refit of it would show.
    ui.move(glm::floor(e.canvas_origin() + 0.5 * e.canvas_size()));
    ui.frames(e, 2);
    const double fitted_zoom = e.view().pixels_per_unit;
    ImGui::GetIO().MouseWheel = 1.0f;
    ui.frames(e, 1);
    ASSERT_NE(e.view().pixels_per_unit, fitted_zoom);
    EXPECT_TRUE(e.graphs().view.fitted()) << "the canvas wheel is not the graphs'";
    const glm::dvec2 at = screen(e, GraphKind::velocity, {0.5, 0.3});
    ui.move(at);
    ui.frames(e, 2);
    ImGui::GetIO().MouseWheel = 2.0f; // two notches in, read by the next frame
    ui.frames(e, 1);
    const GraphView& v = e.graphs().view;
    EXPECT_NEAR(v.width(), 1.0 / (1.25 * 1.25), 1e-9);
    EXPECT_NEAR(v.t0() + 0.5 * v.width(), 0.5, 0.01); // the pointer was in the middle
    const double canvas_zoom = e.view().pixels_per_unit;
    ui.tap(e, 'F');
    ui.frames(e, 1);
    EXPECT_TRUE(e.graphs().view.fitted());
    EXPECT_EQ(e.view().pixels_per_unit, canvas_zoom) << "F over a graph leaves the canvas alone";
}

} // namespace
} // namespace mp
