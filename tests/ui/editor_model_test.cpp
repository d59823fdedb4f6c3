// The editor model without a window: every typed edit's incremental rebuild equals a full rebuild
// bitwise, on every curve kind; playback time and the measured speed; the time read-out wraps.
#include "ui/editor_model.hpp"

#include "../core/curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace mp {
namespace {

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same_bits(glm::dvec2 a, glm::dvec2 b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y);
}

// Everything derived, compared bit for bit: segments, arc length (total and lookups), samples of
// the motion, plot series, joint continuity and its summary.
void expect_bitwise_equal(const DerivedData& incremental, const DerivedData& full,
                          const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(incremental.motion() != nullptr, full.motion() != nullptr);
    if (full.motion() == nullptr) return;
    const Motion& a = *incremental.motion();
    const Motion& b = *full.motion();
    ASSERT_EQ(a.curve().segment_count(), b.curve().segment_count());
    for (int i = 0; i < b.curve().segment_count(); ++i) {
        const CubicSegment& x = a.curve().segment(i);
        const CubicSegment& y = b.curve().segment(i);
        ASSERT_TRUE(same_bits(x.a, y.a) && same_bits(x.b, y.b) && same_bits(x.c, y.c) &&
                    same_bits(x.d, y.d))
            << "segment " << i;
    }
    EXPECT_TRUE(same_bits(a.length(), b.length()));
    for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        const MotionSample p = a.at(t), q = b.at(t);
        EXPECT_TRUE(same_bits(p.position, q.position) && same_bits(p.s, q.s) &&
                    p.param.segment == q.param.segment && same_bits(p.param.u, q.param.u))
            << "t = " << t;
    }
    EXPECT_TRUE(incremental.plot() == full.plot()) << "plot series";
    EXPECT_EQ(incremental.joints(), full.joints());
    EXPECT_EQ(incremental.continuity_summary(), full.continuity_summary());
}

Scene scene_of(CurveKind kind) {
    Scene s;
    s.curve = test::random_walk(kind, 12, 42);
    if (kind != CurveKind::hermite) s.curve.tangents.clear();
    s.motion.spans.front().kind = ProfileKind::sine_constant;
    return s;
}

// Applies `edit` to a document whose derived data is up to date, rebuilds from the recorded
// change, and compares with a fresh build of the resulting scene.
void check_edit(CurveKind kind, const SceneEdit& edit, const std::string& name,
                bool in_gesture = false) {
    const std::string what = std::string(to_string(kind)) + ": " + name;
    Document doc(scene_of(kind), {});
    DerivedData derived;
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    if (in_gesture) {
        // A drag: several frames, each rebuilding from that frame's change.
        Document::EditScope drag(doc, name);
        for (int frame = 0; frame < 3; ++frame) {
            ASSERT_TRUE(drag.apply(edit)) << what;
            ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change())) << what;
        }
    } else {
        Expected<bool> applied = doc.apply(name, edit);
        ASSERT_TRUE(applied) << what << ": " << applied.error().describe();
        ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change())) << what;
    }
    DerivedData fresh;
    ASSERT_TRUE(fresh.rebuild(doc.scene(), SceneChange::everything()));
    expect_bitwise_equal(derived, fresh, what);
}

TEST(EditorModel, EveryEditRebuildsBitwiseLikeAFullBuild) {
    for (CurveKind kind : test::all_kinds) {
        const Scene s = scene_of(kind);
        const auto& p = s.curve.points;
        check_edit(kind, MovePoints{5, {p[5] + glm::dvec2(7.25, -3.5)}}, "move one point", true);
        check_edit(kind, MovePoints{0, {p[0] + glm::dvec2(1.0, 2.0)}}, "move the first point");
        check_edit(kind,
                   MovePoints{static_cast<int>(p.size()) - 1, {p.back() + glm::dvec2(-4.0, 1.0)}},
                   "move the last point");
        // A run, as an anchor drag with its handles writes it.
        const DragBase base = drag_base(s.curve, 6);
        PointsWrite w = drag_point(s.curve, base, p[6] + glm::dvec2(10.0, 5.0), false);
        check_edit(kind, MovePoints{w.first, w.positions}, "drag under the handle rules", true);
        check_edit(kind, AppendPoint{p.back() + glm::dvec2(30.0, 10.0)}, "append");
        check_edit(kind, InsertPoint{{3, 0.4}}, "insert");
        check_edit(kind, DeletePoint{kind == CurveKind::bezier ? 6 : 4}, "delete");
        check_edit(kind, ReplaceTail{static_cast<int>(p.size()) - 1, {p.back(), p.back() + 9.0}},
                   "replace the tail");
        check_edit(kind,
                   SetCurveKind{kind == CurveKind::linear ? CurveKind::hermite : CurveKind::linear},
                   "switch kind");
        check_edit(kind, SetAlpha{0.8}, "alpha");
        check_edit(kind, ClearPoints{}, "clear");
        MotionSpec trapezoid = s.motion;
        trapezoid.spans.front().kind = ProfileKind::trapezoid;
        check_edit(kind, SetMotion{trapezoid}, "profile");
        MotionSpec k1 = s.motion;
        k1.spans.front().sine_constant.k1 = 0.35;
        check_edit(kind, SetMotion{k1}, "profile parameter k1", true);
        MotionSpec longer = s.motion;
        longer.set_duration(7.5);
        check_edit(kind, SetMotion{longer}, "duration");
        MotionSpec table = s.motion;
        table.arc_length.method = ArcLengthMethod::table;
        check_edit(kind, SetMotion{table}, "arc-length method");
        if (kind == CurveKind::hermite) {
            check_edit(kind, SetTangent{4, {55.0, -20.0}}, "set tangent", true);
            check_edit(kind, ResetTangent{4}, "reset one tangent");
            check_edit(kind, ResetTangents{}, "reset tangents");
        }
    }
}

TEST(EditorModel, EditsAfterAnExactHermiteInsertStayBitwise) {
    // In and out tangents differ after the insert; a tangent drag must rebuild the same way.
    Document doc(scene_of(CurveKind::hermite), {});
    ASSERT_TRUE(doc.apply("insert", InsertPoint{{2, 0.3}}));
    DerivedData derived;
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    ASSERT_TRUE(doc.apply("tangent", SetTangent{3, {20.0, 30.0}}));
    ASSERT_TRUE(doc.apply("move", MovePoints{3, {{333.0, 222.0}}}));
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    DerivedData fresh;
    ASSERT_TRUE(fresh.rebuild(doc.scene(), SceneChange::everything()));
    expect_bitwise_equal(derived, fresh, "hermite after insert");
}

TEST(EditorModel, ARefusedEditChangesNothingAndSaysWhichField) {
    Document doc(scene_of(CurveKind::bezier), {});
    const Expected<bool> r = doc.apply("delete a handle", DeletePoint{4});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().field, "/curve/points/4");
    const Expected<bool> far = doc.apply("far", MovePoints{2, {{2e9, 0.0}}});
    ASSERT_FALSE(far);
    EXPECT_EQ(far.error().field, "/curve/points/2/0");
    EXPECT_EQ(doc.scene(), scene_of(CurveKind::bezier));
    EXPECT_FALSE(doc.can_undo());
}

TEST(EditorModel, TheReadOutShowsTheWrappedTime) {
    EditorModel model;
    model.document().reset(scene_of(CurveKind::catmull_rom), {});
    model.rebuild();
    ASSERT_NE(model.motion(), nullptr);
    const double d = model.scene().motion.duration();
    model.playback().set_mode(Motion::Playback::loop);
    model.playback().play(10.0);
    model.advance(10.0 + 5.0 * d + 0.25 * d);
    EXPECT_NEAR(model.clock_time(), 5.25 * d, 1e-9);
    EXPECT_NEAR(model.shown_time(), 0.25 * d, 1e-9) << "loop: the time within the period";
    model.playback().set_mode(Motion::Playback::ping_pong);
    model.advance(10.0 + 5.0 * d + 0.25 * d); // an odd period: on the way back
    EXPECT_NEAR(model.shown_time(), 0.75 * d, 1e-9);
}

TEST(EditorModel, PlaybackGoesOnThroughAnEdit) {
    EditorModel model;
    model.document().reset(scene_of(CurveKind::linear), {});
    model.rebuild();
    model.playback().play(0.0);
    for (int i = 1; i <= 10; ++i)
        model.advance(i / 60.0);
    EXPECT_FALSE(model.live_velocity().empty());
    const double t = model.sample().t;
    ASSERT_TRUE(model.document().apply("append", AppendPoint{{900.0, 100.0}}));
    model.on_edit_committed();
    model.rebuild();
    model.advance(11 / 60.0);
    EXPECT_TRUE(model.playback().playing());
    EXPECT_GT(model.sample().t, t) << "not rewound";
    EXPECT_TRUE(model.live_velocity().empty()) << "positions on the old path are forgotten";
}

TEST(EditorModel, LiveSpeedIsTrueAtTheCornersOfALinearPath) {
    // A zig-zag at a constant speed played at 60 frames/s: frames that straddle a corner used to
    // read a chord, short of the path by up to a third. The exact arc length between the frames'
    // parameters reads the profile's speed, 1, at every frame.
    EditorModel model;
    Scene scene = scene_of(CurveKind::linear);
    // Uneven legs, so that no corner falls on a frame (there a chord would be exact).
    scene.curve.points = {{100.0, 100.0}, {180.0, 420.0}, {300.0, 120.0}, {430.0, 390.0}};
    scene.motion.spans.front().kind = ProfileKind::linear;
    model.document().reset(scene, {});
    model.rebuild();
    model.playback().play(0.0);
    const double d = scene.motion.duration();
    for (int i = 1; i <= static_cast<int>(60 * d); ++i)
        model.advance(i / 60.0);
    ASSERT_GT(model.live_velocity().size(), 30u);
    for (const glm::dvec2& p : model.live_velocity())
        EXPECT_NEAR(p.y, 1.0, 1e-9) << "t = " << p.x;
}

TEST(EditorModel, AnInvalidSceneLeavesNoMotionAndSaysWhy) {
    EditorModel model;
    Scene bad = scene_of(CurveKind::hermite);
    bad.curve.tangents.pop_back();
    model.document().reset(bad, {});
    model.rebuild();
    EXPECT_EQ(model.motion(), nullptr);
    EXPECT_EQ(model.status().message().severity, Severity::error);
    EXPECT_NE(model.status().message().text.find("/curve/tangents"), std::string::npos);
}

} // namespace
} // namespace mp
