// The key gestures through the whole editor, headless: , and . step frames, K adds a key at the
// ball, a marker drag retimes it (one undo step, clamped with the reason), Delete removes the
// selected key and refuses the first and last.
#include "ui/editor.hpp"
#include "ui/timeline_view.hpp"

#include "ui_test_support.hpp"

#include "core/scene_json.hpp"

#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <cmath>
#include <string>

namespace mp {
namespace {

using test::ImGuiHarness;

constexpr int key_k = 'K';
constexpr int key_period = '.';
constexpr int key_comma = ',';

class EditorKeysTest : public ::testing::Test {
protected:
    test::TempDir dir;
    ImGuiHarness ui;

    std::filesystem::path demo() const {
        const std::filesystem::path p = dir / "demo.json";
        std::filesystem::copy_file(std::filesystem::path(MOTIONPATH_SOURCE_DIR) /
                                       "assets/scenes/demo.json",
                                   p, std::filesystem::copy_options::overwrite_existing);
        return p;
    }
    // The track's frame scale as timeline_view.cpp lays it out (window padding, then fs * 0.8).
    static TimelineScale scale(const Editor& e) {
        const float fs = ImGui::GetFontSize();
        const ImVec2 pad = ImGui::GetStyle().WindowPadding;
        TimelineScale s;
        s.x0 = e.timeline_origin().x + pad.x + fs * 0.8;
        s.x1 = e.timeline_origin().x + e.timeline_size().x - pad.x - fs * 0.8;
        s.last_frame = e.document().scene().motion.last_frame();
        return s;
    }
    static glm::dvec2 marker(const Editor& e, double frame) {
        const float fs = ImGui::GetFontSize();
        const ImVec2 pad = ImGui::GetStyle().WindowPadding;
        const double top = e.timeline_origin().y + pad.y + fs * 1.3;
        const double bottom = e.timeline_origin().y + e.timeline_size().y - pad.y - fs * 0.3;
        return glm::floor(glm::dvec2(scale(e).x_of(frame), 0.5 * (top + bottom)));
    }
    long frame_of(const Editor& e) const {
        return KeyTimeline::current_frame(e.document().scene().motion, e.model().shown_time());
    }
};

TEST_F(EditorKeysTest, StepAddRetimeUndoDelete) {
    Editor e(test::test_options(dir.path(), demo()));
    ui.frames(e, 3);
    ASSERT_EQ(e.document().scene().motion.keys.size(), 2u);
    ASSERT_EQ(e.document().scene().motion.last_frame(), 96); // 4 s at 24 fps

    for (int i = 0; i < 12; ++i)
        ui.tap(e, key_period);
    EXPECT_FALSE(e.model().playback().playing());
    EXPECT_EQ(frame_of(e), 12);
    ui.tap(e, key_comma);
    EXPECT_EQ(frame_of(e), 11);
    ui.tap(e, key_period);
    const double place_before = e.model().sample().s;

    ui.tap(e, key_k);
    ui.frames(e, 1);
    const MotionSpec& m = e.document().scene().motion;
    ASSERT_EQ(m.keys.size(), 3u);
    EXPECT_EQ(m.keys[1].time, 0.5);
    ASSERT_FALSE(m.keys[1].place.point);
    EXPECT_NEAR(m.keys[1].place.fraction, place_before, 1e-12);
    EXPECT_EQ(e.timeline().selected_key(), 1);
    EXPECT_NE(e.status().message().text.find("added at frame 12"), std::string::npos)
        << e.status().message().text;
    // K again on the same frame: refused with the reason.
    ui.tap(e, key_k);
    EXPECT_EQ(e.document().scene().motion.keys.size(), 3u);
    EXPECT_NE(e.status().message().text.find("already at frame 12"), std::string::npos);

    // Drag the marker to frame 30: one undo step.
    ui.drag(e, marker(e, 12), marker(e, 30));
    ui.frames(e, 2);
    EXPECT_EQ(e.document().scene().motion.keys[1].time, 30.0 / 24.0);
    EXPECT_FALSE(e.document().editing());
    // Past the last key: clamped to frame 95, and the status says why.
    ui.drag(e, marker(e, 30), marker(e, 99) + glm::dvec2(40.0, 0.0));
    ui.frames(e, 1);
    EXPECT_EQ(e.document().scene().motion.keys[1].time, 95.0 / 24.0);
    EXPECT_NE(e.status().message().text.find("must stay before key 2"), std::string::npos)
        << e.status().message().text;
    ui.tap(e, 'Z', true);
    ui.frames(e, 1);
    EXPECT_EQ(e.document().scene().motion.keys[1].time, 30.0 / 24.0) << "one undo per drag";

    // Delete with key 1 selected removes it; the first key cannot be deleted.
    ui.click(e, marker(e, 30));
    ASSERT_EQ(e.timeline().selected_key(), 1);
    ui.tap(e, test::key_delete);
    ui.frames(e, 1);
    EXPECT_EQ(e.document().scene().motion.keys.size(), 2u);
    ui.click(e, marker(e, 0));
    ASSERT_EQ(e.timeline().selected_key(), 0);
    ui.tap(e, test::key_delete);
    EXPECT_EQ(e.document().scene().motion.keys.size(), 2u);
    EXPECT_NE(e.status().message().text.find("first key cannot be deleted"), std::string::npos)
        << e.status().message().text;
    EXPECT_EQ(e.document().scene().curve.points.size(), 6u) << "no point was deleted instead";
}

TEST_F(EditorKeysTest, ScrubbingTheTrackMovesThePlayheadAndPauses) {
    Editor e(test::test_options(dir.path(), demo()));
    ui.frames(e, 3);
    e.playback().play(ui.now());
    ui.drag(e, marker(e, 20), marker(e, 48));
    ui.frames(e, 1);
    EXPECT_FALSE(e.model().playback().playing());
    EXPECT_EQ(frame_of(e), 48);
    EXPECT_EQ(e.document().scene().motion.keys.size(), 2u) << "scrubbing edits nothing";
    EXPECT_FALSE(e.document().dirty());
}

} // namespace
} // namespace mp
