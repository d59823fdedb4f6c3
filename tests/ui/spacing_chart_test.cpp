// The spacing chart's drag on a Document: the dragged frame lands where dropped (to 1e-12, in the
// motion rebuilt from the document), one undo step per drag, undo restores the span, Escape
// (cancel) leaves nothing; the spacing view's dots and ghosts are the core's frames.
#include "ui/spacing_chart.hpp"
#include "ui/spacing_view.hpp"

#include "ui/editor_model.hpp"

#include "core/frame_spacing.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

Scene chart_scene() {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}, {587, 196}};
    s.motion.keys = {{0.0, KeyPlace::at_fraction(0.0), false},
                     {1.5, KeyPlace::at_fraction(0.4), false},
                     {4.0, KeyPlace::at_fraction(1.0), false}};
    s.motion.spans.assign(2, TimingFunction{});
    return s;
}

TEST(SpacingChartDrag, OneDragIsOneUndoStepAndTheFrameLandsWhereDropped) {
    EditorModel model;
    model.document().reset(chart_scene(), {});
    model.rebuild();
    const TimingFunction before = model.scene().motion.spans[1];
    SpacingChartDrag drag;
    ASSERT_FALSE(drag.begin(model.document(), *model.motion(), 1, 60));
    EXPECT_TRUE(drag.dragging());
    for (const double local : {0.3, 0.45, 0.52, 0.61}) { // a hand's path; the last one counts
        const StatusMessage m = drag.drag_to(local);
        EXPECT_EQ(m.severity, Severity::info) << m.text;
    }
    EXPECT_TRUE(drag.end());
    EXPECT_FALSE(drag.dragging());
    model.rebuild();
    const double want = 0.4 + 0.61 * 0.6;
    EXPECT_NEAR(model.motion()->at_frame(60, 24.0).s, want, 1e-12);
    const SpanChart chart = span_chart(*model.motion(), 1, 24.0);
    bool found = false;
    for (const ChartTick& tick : chart.ticks)
        if (tick.frame == 60) {
            found = true;
            EXPECT_NEAR(tick.local, 0.61, 1e-12) << "the chart shows the profile it re-fitted";
        }
    EXPECT_TRUE(found);
    EXPECT_EQ(model.scene().motion.spans[1].kind, ProfileKind::cubic_bezier);
    EXPECT_EQ(model.document().undo_label(), "Drag in-between 60");
    ASSERT_TRUE(model.document().undo());
    EXPECT_EQ(model.scene().motion.spans[1], before);
    EXPECT_FALSE(model.document().can_undo()) << "one step for the whole drag";
}

TEST(SpacingChartDrag, CancelRestoresAndARestSpanIsRefused) {
    EditorModel model;
    Scene s = chart_scene();
    model.document().reset(s, {});
    model.rebuild();
    SpacingChartDrag drag;
    ASSERT_FALSE(drag.begin(model.document(), *model.motion(), 0, 10));
    drag.drag_to(0.9);
    drag.cancel();
    EXPECT_EQ(model.scene(), s);
    EXPECT_FALSE(model.document().can_undo());

    s.motion.keys[1].place = KeyPlace::at_fraction(0.0);
    model.document().reset(s, {});
    model.rebuild();
    const std::optional<StatusMessage> refused =
        drag.begin(model.document(), *model.motion(), 0, 10);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->text.find("rest"), std::string::npos) << refused->text;
    EXPECT_FALSE(drag.dragging());
}

TEST(SpacingView, DotsAndGhostsAreTheCoresFrames) {
    const Scene scene = chart_scene();
    const Motion motion(scene);
    SpacingSettings settings;
    SpacingView view;
    view.update(settings, &motion, 1, 0, 1.0, 9.0f, 1.0f);
    EXPECT_EQ(view.overlay(), nullptr) << "off by default";
    EXPECT_EQ(view.onion(), nullptr);
    settings.show_dots = true;
    settings.onion = true;
    settings.onion_count = 2;
    settings.onion_step = 3;
    view.update(settings, &motion, 1, 2, 1.0, 9.0f, 1.0f); // on twos, at 1 s = frame 24
    ASSERT_NE(view.overlay(), nullptr);
    ASSERT_EQ(view.overlay()->ticks.size(), 49u); // frames 0, 2, .., 96
    EXPECT_EQ(view.overlay()->ticks[5].position, motion.at_frame(10, 24.0).position);
    EXPECT_TRUE(view.overlay()->ticks[0].label);
    EXPECT_FALSE(view.overlay()->ticks[1].label);
    EXPECT_EQ(view.current_frame(), 24);
    ASSERT_NE(view.onion(), nullptr);
    ASSERT_EQ(view.onion()->ghosts.size(), 4u); // 21, 27, 18, 30
    EXPECT_EQ(view.onion()->ghosts[0].position, motion.at_frame(21, 24.0).position);
    EXPECT_EQ(view.onion()->ghosts[3].position, motion.at_frame(30, 24.0).position);
    // Smooth playback: the nearest frame.
    EXPECT_EQ(shown_frame(1.0 + 0.6 / 24.0, 24.0, 4.0, 0), 25);
    EXPECT_EQ(shown_frame(9.0, 24.0, 4.0, 0), 96);
    EXPECT_EQ(shown_frame(1.0 + 0.6 / 24.0, 24.0, 4.0, 3), 24);
}

} // namespace
} // namespace mp
