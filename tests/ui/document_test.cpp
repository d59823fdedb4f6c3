// The Document: edits, one undo step per gesture, dirty tracking through undo, saving.
#include "ui/document.hpp"

#include "ui_test_support.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

MotionSpec five_seconds() {
    MotionSpec m;
    m.set_duration(5.0);
    return m;
}

Scene two_points() {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{3.0, -7.0}, {41.0, 12.5}};
    return s;
}

TEST(Document, ApplyIsOneUndoStepAndRedoReappliesIt) {
    Document doc(two_points(), {});
    EXPECT_TRUE(*doc.apply("Add point", AppendPoint{{90.0, 4.0}}));
    EXPECT_EQ(doc.scene().curve.points.size(), 3u);
    EXPECT_EQ(doc.undo_label(), "Add point");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene(), two_points());
    EXPECT_EQ(doc.redo_label(), "Add point");
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.scene().curve.points.back(), glm::dvec2(90.0, 4.0));
    EXPECT_FALSE(doc.can_redo());
}

TEST(Document, AnEditThatChangesNothingRecordsNothing) {
    Document doc(two_points(), {});
    EXPECT_FALSE(*doc.apply("Nothing", MovePoints{0, {{3.0, -7.0}}}));
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
}

TEST(Document, AContinuousEditIsOneStepHoweverManyFramesItTakes) {
    Document doc(two_points(), {});
    doc.begin_edit("Move point 1");
    for (int i = 0; i < 30; ++i)
        ASSERT_TRUE(doc.apply_in_edit(MovePoints{1, {{41.0 + i, 12.5}}}));
    doc.begin_edit("ignored while an edit is open");
    EXPECT_TRUE(doc.end_edit());
    EXPECT_EQ(doc.undo_label(), "Move point 1");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene(), two_points());
    EXPECT_FALSE(doc.can_undo());
}

TEST(Document, UndoIsRefusedWhileAnEditIsOpen) {
    Document doc(two_points(), {});
    (void)doc.apply("a", SetAlpha{0.1});
    doc.begin_edit("drag");
    ASSERT_TRUE(doc.apply_in_edit(MovePoints{0, {{0.0, 0.0}}}));
    EXPECT_FALSE(doc.undo());
    doc.cancel_edit();
    EXPECT_EQ(doc.scene().curve.points[0], glm::dvec2(3.0, -7.0)) << "cancel restores";
    EXPECT_TRUE(doc.undo());
}

TEST(Document, DirtyFollowsTheContentThroughUndoAndRedo) {
    test::TempDir dir;
    Document doc(two_points(), {});
    EXPECT_FALSE(doc.dirty());
    (void)doc.apply("edit", SetMotion{five_seconds()});
    EXPECT_TRUE(doc.dirty());
    ASSERT_TRUE(doc.save(dir / "a.json"));
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.path(), dir / "a.json");
    EXPECT_EQ(doc.display_name(), "a.json");
    doc.undo();
    EXPECT_TRUE(doc.dirty()) << "the saved file has duration 5";
    doc.redo();
    EXPECT_FALSE(doc.dirty()) << "back to exactly what was saved";
    doc.mark_dirty();
    EXPECT_TRUE(doc.dirty());
}

TEST(Document, SaveWritesWhatReadsBack) {
    test::TempDir dir;
    Scene s = two_points();
    s.curve.kind = CurveKind::hermite;
    s.curve.tangents = {{1.5, 0.25}, {-2.0, 8.0}};
    Document doc(s, dir / "scene.json");
    ASSERT_TRUE(doc.save());
    const Expected<Scene> back = read_scene_file(dir / "scene.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(*back, s);
}

TEST(Document, SaveWithoutAPathIsAnErrorAndChangesNothing) {
    Document doc(two_points(), {});
    (void)doc.apply("edit", SetMotion{five_seconds()});
    const Status st = doc.save();
    EXPECT_FALSE(st);
    EXPECT_TRUE(doc.dirty());
}

TEST(Document, RevisionsIdentifyContent) {
    Document doc(two_points(), {});
    const auto r0 = doc.revision();
    (void)doc.apply("edit", SetAlpha{0.9});
    const auto r1 = doc.revision();
    EXPECT_NE(r1, r0);
    doc.undo();
    EXPECT_EQ(doc.revision(), r0);
    doc.redo();
    EXPECT_EQ(doc.revision(), r1);
}

TEST(Document, TakeChangeSaysExactlyWhatTheEditsTouched) {
    Scene three = two_points();
    three.curve.points.push_back({80.0, 1.0});
    Document doc(three, {});
    EXPECT_EQ(doc.take_change(), SceneChange::everything()) << "a new document: build it all";
    doc.begin_edit("move");
    ASSERT_TRUE(doc.apply_in_edit(MovePoints{1, {{40.0, 12.0}}}));
    ASSERT_TRUE(doc.apply_in_edit(MovePoints{1, {{42.0, 12.0}}}));
    EXPECT_EQ(doc.take_change(), (SceneChange{{1, 1}, false, false}));
    ASSERT_TRUE(doc.apply_in_edit(MovePoints{0, {{1.0, 1.0}}}));
    ASSERT_TRUE(doc.apply_in_edit(MovePoints{2, {{81.0, 1.0}}}));
    EXPECT_EQ(doc.take_change(), (SceneChange{{0, 2}, false, false})) << "runs merge";
    ASSERT_TRUE(doc.apply_in_edit(SetMotion{five_seconds()}));
    EXPECT_EQ(doc.take_change(), (SceneChange{{}, false, true}));
    ASSERT_TRUE(doc.apply_in_edit(AppendPoint{{90.0, 3.0}}));
    EXPECT_TRUE(doc.take_change().curve);
    EXPECT_EQ(doc.take_change(), SceneChange{}) << "taken: nothing left";
    // A refused edit changes nothing and names the field.
    const Status bad = doc.apply_in_edit(MovePoints{1, {{std::nan(""), 0.0}}});
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "/curve/points/1/0");
    EXPECT_FALSE(doc.take_change().any());
    doc.end_edit();
}

TEST(Document, EditScopeIsOneStepAndCancelRestores) {
    Document doc(two_points(), {});
    {
        Document::EditScope drag(doc, "Move point 1");
        for (int i = 0; i < 5; ++i)
            ASSERT_TRUE(drag.apply(MovePoints{1, {{41.0 + i, 12.5}}}));
        // A scope opened inside joins the outer one: still one step.
        Document::EditScope inner(doc, "inner");
        ASSERT_TRUE(inner.apply(MovePoints{0, {{4.0, -7.0}}}));
        EXPECT_FALSE(inner.commit()) << "only the owner ends the edit";
        EXPECT_TRUE(doc.editing());
    } // the outer scope commits here
    EXPECT_FALSE(doc.editing());
    EXPECT_EQ(doc.undo_label(), "Move point 1");
    EXPECT_EQ(doc.scene().curve.points[0], glm::dvec2(4.0, -7.0));
    {
        Document::EditScope drag(doc, "Move point 0");
        ASSERT_TRUE(drag.apply(MovePoints{0, {{9.0, 9.0}}}));
        drag.cancel();
    }
    EXPECT_EQ(doc.scene().curve.points[0], glm::dvec2(4.0, -7.0));
    EXPECT_EQ(doc.undo_label(), "Move point 1") << "a cancelled scope records nothing";
}

TEST(Document, HistoryIsBounded) {
    Document doc(two_points(), {});
    for (int i = 0; i < static_cast<int>(Document::max_undo_steps) + 50; ++i) {
        MotionSpec m;
        m.set_duration(1.0 + i);
        (void)doc.apply("step", SetMotion{m});
    }
    int undone = 0;
    while (doc.undo())
        ++undone;
    EXPECT_EQ(undone, static_cast<int>(Document::max_undo_steps));
}

TEST(Document, ResetClearsHistoryAndIsClean) {
    Document doc(two_points(), {});
    (void)doc.apply("edit", SetAlpha{0.9});
    doc.reset(Scene{}, "other.json");
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.path(), "other.json");
}

} // namespace
} // namespace mp
