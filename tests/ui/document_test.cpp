// The Document: edits, one undo step per gesture, dirty tracking through undo, saving.
#include "ui/document.hpp"

#include "ui_test_support.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

Scene two_points() {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{3.0, -7.0}, {41.0, 12.5}};
    return s;
}

TEST(Document, ApplyIsOneUndoStepAndRedoReappliesIt) {
    Document doc(two_points(), {});
    EXPECT_TRUE(doc.apply("Add point", [](Scene& s) { s.curve.points.push_back({90.0, 4.0}); }));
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
    EXPECT_FALSE(doc.apply("Nothing", [](Scene& s) { s.curve.points[0] = {3.0, -7.0}; }));
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
}

TEST(Document, AContinuousEditIsOneStepHoweverManyFramesItTakes) {
    Document doc(two_points(), {});
    doc.begin_edit("Move point 1");
    for (int i = 0; i < 30; ++i)
        doc.modify_point(1).curve.points[1] = {41.0 + i, 12.5};
    doc.begin_edit("ignored while an edit is open");
    EXPECT_TRUE(doc.end_edit());
    EXPECT_EQ(doc.undo_label(), "Move point 1");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene(), two_points());
    EXPECT_FALSE(doc.can_undo());
}

TEST(Document, UndoIsRefusedWhileAnEditIsOpen) {
    Document doc(two_points(), {});
    doc.apply("a", [](Scene& s) { s.curve.alpha = 0.1; });
    doc.begin_edit("drag");
    doc.modify_point(0).curve.points[0] = {0.0, 0.0};
    EXPECT_FALSE(doc.undo());
    doc.cancel_edit();
    EXPECT_EQ(doc.scene().curve.points[0], glm::dvec2(3.0, -7.0)) << "cancel restores";
    EXPECT_TRUE(doc.undo());
}

TEST(Document, DirtyFollowsTheContentThroughUndoAndRedo) {
    test::TempDir dir;
    Document doc(two_points(), {});
    EXPECT_FALSE(doc.dirty());
    doc.apply("edit", [](Scene& s) { s.motion.duration = 5.0; });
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
    doc.apply("edit", [](Scene& s) { s.motion.duration = 5.0; });
    const Status st = doc.save();
    EXPECT_FALSE(st);
    EXPECT_TRUE(doc.dirty());
}

TEST(Document, RevisionsIdentifyContent) {
    Document doc(two_points(), {});
    const auto r0 = doc.revision();
    doc.apply("edit", [](Scene& s) { s.curve.alpha = 0.9; });
    const auto r1 = doc.revision();
    EXPECT_NE(r1, r0);
    doc.undo();
    EXPECT_EQ(doc.revision(), r0);
    doc.redo();
    EXPECT_EQ(doc.revision(), r1);
}

TEST(Document, TakeChangeSaysWhenOnlyOnePointMoved) {
    Document doc(two_points(), {});
    (void)doc.take_change();
    doc.begin_edit("move");
    doc.modify_point(1);
    doc.modify_point(1);
    DocumentChange c = doc.take_change();
    EXPECT_TRUE(c.any);
    EXPECT_FALSE(c.structural);
    EXPECT_EQ(c.moved_point, 1);
    doc.modify_point(0);
    doc.modify_point(1);
    c = doc.take_change();
    EXPECT_TRUE(c.structural) << "two different points";
    doc.modify_motion();
    c = doc.take_change();
    EXPECT_TRUE(c.motion);
    EXPECT_FALSE(c.structural);
    doc.end_edit();
}

TEST(Document, HistoryIsBounded) {
    Document doc(two_points(), {});
    for (int i = 0; i < static_cast<int>(Document::max_undo_steps) + 50; ++i)
        doc.apply("step", [i](Scene& s) { s.motion.duration = 1.0 + i; });
    int undone = 0;
    while (doc.undo())
        ++undone;
    EXPECT_EQ(undone, static_cast<int>(Document::max_undo_steps));
}

TEST(Document, ResetClearsHistoryAndIsClean) {
    Document doc(two_points(), {});
    doc.apply("edit", [](Scene& s) { s.curve.alpha = 0.9; });
    doc.reset(Scene{}, "other.json");
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.path(), "other.json");
}

} // namespace
} // namespace mp
