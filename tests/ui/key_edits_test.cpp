// Key and span edits and the key gestures, without a window: what each edit writes and refuses,
// that the one-key and one-span edits say so in their SceneChange, and that rebuilding from that
// change (Motion::update_key / update_span) equals a full rebuild, bitwise.
#include "ui/editor_model.hpp"
#include "ui/key_edits.hpp"
#include "ui/timeline.hpp"

#include "../core/curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace mp {
namespace {

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Four keys at 0, 1, 2, 4 s (frames 0, 24, 48, 96 at 24 fps) with different profiles, one smooth
// key between two cubic-bezier spans and one key on control point 3.
Scene keyed_scene(CurveKind kind = CurveKind::catmull_rom) {
    Scene s;
    s.curve = test::random_walk(kind, 12, 7);
    if (kind != CurveKind::hermite) s.curve.tangents.clear();
    MotionSpec& m = s.motion;
    m.fps = 24.0;
    m.keys = {Key{0.0, KeyPlace::at_fraction(0.0), false},
              Key{1.0, KeyPlace::at_fraction(0.3), true}, Key{2.0, KeyPlace::at_point(3), false},
              Key{4.0, KeyPlace::at_fraction(1.0), false}};
    TimingFunction bez;
    bez.kind = ProfileKind::cubic_bezier;
    TimingFunction trap;
    trap.kind = ProfileKind::trapezoid;
    m.spans = {bez, bez, trap};
    return s;
}

void expect_bitwise_equal(const DerivedData& a, const DerivedData& b, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_NE(a.motion(), nullptr);
    ASSERT_NE(b.motion(), nullptr);
    EXPECT_TRUE(a.motion()->timing() == b.motion()->timing()) << "keyed timing tables";
    for (int k = 0; k <= 64; ++k) {
        const double t = k / 64.0;
        const MotionSample p = a.motion()->at(t), q = b.motion()->at(t);
        EXPECT_TRUE(same_bits(p.s, q.s) && same_bits(p.v, q.v) &&
                    same_bits(p.position.x, q.position.x) && same_bits(p.position.y, q.position.y))
            << "t = " << t;
    }
    EXPECT_TRUE(a.plot() == b.plot()) << "plot series";
}

// Applies `edit` (in a drag of three frames when `in_gesture`) to an up-to-date document, checks
// the change it recorded, and compares the rebuild from it with a fresh build.
void check_edit(const Scene& start, const SceneEdit& edit, const std::string& name, int key,
                int span, bool in_gesture = false) {
    Document doc(start, {});
    DerivedData derived;
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    SceneChange change;
    if (in_gesture) {
        Document::EditScope drag(doc, name);
        for (int frame = 0; frame < 3; ++frame) {
            ASSERT_TRUE(drag.apply(edit)) << name;
            change = doc.take_change();
            if (frame == 0) {
                EXPECT_EQ(change.key, key) << name;
                EXPECT_EQ(change.span, span) << name;
            }
            ASSERT_TRUE(derived.rebuild(doc.scene(), change)) << name;
        }
    } else {
        Expected<bool> applied = doc.apply(name, edit);
        ASSERT_TRUE(applied) << name << ": " << applied.error().describe();
        change = doc.take_change();
        EXPECT_TRUE(change.motion) << name;
        EXPECT_EQ(change.key, key) << name;
        EXPECT_EQ(change.span, span) << name;
        ASSERT_TRUE(derived.rebuild(doc.scene(), change)) << name;
    }
    DerivedData fresh;
    ASSERT_TRUE(fresh.rebuild(doc.scene(), SceneChange::everything()));
    expect_bitwise_equal(derived, fresh, name);
}

TEST(KeyEdits, EveryKeyEditRebuildsBitwiseLikeAFullBuild) {
    for (CurveKind kind : test::all_kinds) {
        SCOPED_TRACE(std::string(to_string(kind)));
        const Scene s = keyed_scene(kind);
        check_edit(s, RetimeKey{1, 1.25}, "retime a smooth key", 1, -1, true);
        check_edit(s, RetimeKey{2, 2.5}, "retime a point key", 2, -1, true);
        check_edit(s, RetimeKey{3, 6.0}, "retime the last key (the duration)", 3, -1, true);
        check_edit(s, MoveKeyPlace{1, KeyPlace::at_fraction(0.45)}, "slide a key", 1, -1, true);
        check_edit(s, MoveKeyPlace{1, KeyPlace::at_point(kind == CurveKind::bezier ? 6 : 5)},
                   "snap a key to a point", 1, -1);
        check_edit(s, MoveKeyPlace{2, KeyPlace::at_fraction(0.9)}, "unpin a point key", 2, -1);
        check_edit(s, SetKeySmooth{2, true}, "smooth on", 2, -1);
        check_edit(s, SetKeySmooth{1, false}, "smooth off", 1, -1);
        TimingFunction preset;
        preset.kind = ProfileKind::preset;
        preset.preset = Preset::in_out_cubic;
        check_edit(s, SetSpan{0, preset}, "span 0 preset", -1, 0);
        TimingFunction bez;
        bez.kind = ProfileKind::cubic_bezier;
        bez.cubic_bezier = {0.2, -0.4, 0.7, 1.3};
        check_edit(s, SetSpan{1, bez}, "span 1 cubic-bezier handles", -1, 1, true);
        TimingFunction hold;
        hold.kind = ProfileKind::hold;
        check_edit(s, SetSpan{2, hold}, "span 2 hold", -1, 2);
        check_edit(s, AddKey{3.0, KeyPlace::at_fraction(0.7)}, "add a key", -1, -1);
        check_edit(s, DeleteKey{2}, "delete a key", -1, -1);
    }
}

TEST(KeyEdits, AChangeOfTwoKeysRebuildsTheTiming) {
    SceneChange a{{}, false, true};
    a.key = 1;
    SceneChange b{{}, false, true};
    b.key = 2;
    SceneChange same = a;
    same.merge(a);
    EXPECT_EQ(same.key, 1);
    a.merge(b);
    EXPECT_EQ(a.key, -1);
    SceneChange span{{}, false, true};
    span.span = 0;
    SceneChange key = b;
    key.merge(span);
    EXPECT_EQ(key.key, -1);
    EXPECT_EQ(key.span, -1);
    SceneChange none;
    none.merge(b);
    EXPECT_EQ(none.key, 2);
}

TEST(KeyEdits, AddKeySplitsTheSpanItFallsIn) {
    Scene s = keyed_scene();
    ASSERT_TRUE(apply_edit(s, AddKey{1.5, KeyPlace::at_fraction(0.4)}));
    ASSERT_EQ(s.motion.keys.size(), 5u);
    EXPECT_EQ(s.motion.keys[2], (Key{1.5, KeyPlace::at_fraction(0.4), false}));
    EXPECT_EQ(s.motion.keys[3].time, 2.0);
    ASSERT_EQ(s.motion.spans.size(), 4u);
    EXPECT_EQ(s.motion.spans[1].kind, ProfileKind::cubic_bezier);
    EXPECT_EQ(s.motion.spans[2].kind, ProfileKind::cubic_bezier); // both halves keep it
    EXPECT_EQ(s.motion.spans[3].kind, ProfileKind::trapezoid);
    EXPECT_TRUE(validate(s));
}

TEST(KeyEdits, RefusedEditsNameTheFieldAndChangeNothing) {
    const Scene s = keyed_scene();
    auto refused = [&](const SceneEdit& e, const std::string& field, const std::string& part) {
        Scene copy = s;
        Expected<SceneChange> r = apply_edit(copy, e);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().field, field);
        EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
        EXPECT_EQ(copy, s);
    };
    refused(AddKey{1.0, KeyPlace::at_fraction(0.5)}, "/motion/keys/1/time", "already a key");
    refused(AddKey{4.0, KeyPlace::at_fraction(0.5)}, "/motion/keys", "strictly inside");
    refused(AddKey{1.5, KeyPlace::at_fraction(1.5)}, "/motion/keys/new/at", "[0, 1]");
    refused(RetimeKey{2, 1.0}, "/motion/keys/2/time", "greater than the previous key's 1");
    refused(RetimeKey{1, 2.0}, "/motion/keys/1/time", "less than the next key's 2");
    refused(RetimeKey{0, 0.5}, "/motion/keys/0/time", "first key");
    refused(RetimeKey{3, 2e6}, "/motion/keys/3/time", "duration");
    refused(MoveKeyPlace{1, KeyPlace::at_point(40)}, "/motion/keys/1/at/point", "no control point");
    refused(DeleteKey{0}, "/motion/keys/0", "first key cannot be deleted");
    refused(DeleteKey{3}, "/motion/keys/3", "last key cannot be deleted");
    TimingFunction bad;
    bad.kind = ProfileKind::cubic_bezier;
    bad.cubic_bezier.x1 = 1.5;
    refused(SetSpan{0, bad}, "/motion/spans/0/x1", "");
    refused(SetSpan{3, TimingFunction{}}, "/motion/spans", "no span 3");

    Scene bezier = keyed_scene(CurveKind::bezier);
    Expected<SceneChange> handle = apply_edit(bezier, MoveKeyPlace{1, KeyPlace::at_point(4)});
    ASSERT_FALSE(handle);
    EXPECT_NE(handle.error().message.find("anchors"), std::string::npos);
}

TEST(KeyEdits, DeleteKeyJoinsItsSpansWithTheProfileBefore) {
    Scene s = keyed_scene();
    ASSERT_TRUE(apply_edit(s, DeleteKey{2}));
    ASSERT_EQ(s.motion.keys.size(), 3u);
    EXPECT_EQ(s.motion.keys[2].time, 4.0);
    ASSERT_EQ(s.motion.spans.size(), 2u);
    EXPECT_EQ(s.motion.spans[1].kind, ProfileKind::cubic_bezier);
    EXPECT_TRUE(validate(s));
}

TEST(KeyGestures, FramesAndSpans) {
    const Scene s = keyed_scene();
    EXPECT_EQ(nearest_frame(1.5, 24.0), 36);
    EXPECT_EQ(frame_label(1.5, 24.0), "frame 36 (1.5 s)");
    EXPECT_EQ(key_at_frame(s.motion, 48), 2);
    EXPECT_EQ(key_at_frame(s.motion, 47), -1);
    EXPECT_EQ(span_at_time(s.motion, 0.0), 0);
    EXPECT_EQ(span_at_time(s.motion, 1.0), 1); // the span starting at the key
    EXPECT_EQ(span_at_time(s.motion, 3.9), 2);
    EXPECT_EQ(span_at_time(s.motion, 4.0), 2); // the end is in the last span
}

TEST(KeyGestures, KAddsAKeyWhereTheBallIsAtTheNearestFrame) {
    const Scene s = keyed_scene();
    const Motion motion(s);
    // 1.51 s is nearest frame 36 = 1.5 s; the place is where the motion is at 1.5 s.
    Expected<AddKey> k = key_at_ball(s.motion, motion, 1.51);
    ASSERT_TRUE(k) << k.error().describe();
    EXPECT_EQ(k->time, 36.0 / 24.0);
    ASSERT_FALSE(k->place.point);
    EXPECT_DOUBLE_EQ(k->place.fraction, motion.at(1.5 / 4.0).s);
    Scene next = s;
    ASSERT_TRUE(apply_edit(next, *k));
    const Motion after(next);
    // Where a key is added, the ball stays where it was at that moment.
    EXPECT_NEAR(after.at(1.5 / 4.0).s, motion.at(1.5 / 4.0).s, 1e-12);

    Expected<AddKey> on_key = key_at_ball(s.motion, motion, 1.01);
    ASSERT_FALSE(on_key);
    EXPECT_NE(on_key.error().message.find("already at frame 24"), std::string::npos);
    EXPECT_FALSE(key_at_ball(s.motion, motion, 0.0));
    EXPECT_FALSE(key_at_ball(s.motion, motion, 4.0));
}

TEST(KeyGestures, RetimeIsClampedBetweenTheNeighboursWithTheReason) {
    const Scene s = keyed_scene();
    RetimeGesture mid = retime_to_frame(s.motion, 1, 30);
    ASSERT_TRUE(mid.edit);
    EXPECT_EQ(mid.edit->time, 30.0 / 24.0);
    EXPECT_FALSE(mid.message);

    RetimeGesture late = retime_to_frame(s.motion, 1, 60); // past key 2 at frame 48
    ASSERT_TRUE(late.edit);
    EXPECT_EQ(late.edit->time, 47.0 / 24.0);
    ASSERT_TRUE(late.message);
    EXPECT_NE(late.message->text.find("before key 2 (frame 48 (2 s))"), std::string::npos)
        << late.message->text;

    RetimeGesture early = retime_to_frame(s.motion, 2, -5);
    ASSERT_TRUE(early.edit);
    EXPECT_EQ(early.edit->time, 25.0 / 24.0);
    ASSERT_TRUE(early.message);
    EXPECT_NE(early.message->text.find("after key 1"), std::string::npos);

    RetimeGesture last = retime_to_frame(s.motion, 3, 120); // the duration becomes 5 s
    ASSERT_TRUE(last.edit);
    EXPECT_EQ(last.edit->time, 5.0);
    Scene longer = s;
    ASSERT_TRUE(apply_edit(longer, *last.edit));
    EXPECT_EQ(longer.motion.duration(), 5.0);

    RetimeGesture first = retime_to_frame(s.motion, 0, 10);
    EXPECT_FALSE(first.edit);
    ASSERT_TRUE(first.message);
}

TEST(KeyGestures, DeleteRefusesTheFirstAndLastKeys) {
    const Scene s = keyed_scene();
    EXPECT_TRUE(delete_key_gesture(s.motion, 1));
    Expected<DeleteKey> first = delete_key_gesture(s.motion, 0);
    ASSERT_FALSE(first);
    EXPECT_NE(first.error().message.find("first key cannot be deleted"), std::string::npos);
    Expected<DeleteKey> last = delete_key_gesture(s.motion, 3);
    ASSERT_FALSE(last);
    EXPECT_NE(last.error().message.find("last key cannot be deleted"), std::string::npos);
}

TEST(KeyGestures, SlidingAKeySnapsToAControlPointElseTakesTheNearestPlace) {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}}; // length 200
    const Motion motion(s);
    // Near point 1: snapped.
    EXPECT_EQ(place_near(motion, s.curve, {103.0, 4.0}, 8.0), KeyPlace::at_point(1));
    // Away from every point: the nearest place, 40 along the first leg = 0.2 of the path.
    const KeyPlace p = place_near(motion, s.curve, {40.0, 25.0}, 8.0);
    ASSERT_FALSE(p.point);
    EXPECT_NEAR(p.fraction, 0.2, 1e-7);
    const KeyPlace q = place_near(motion, s.curve, {130.0, 150.0}, 8.0);
    ASSERT_FALSE(q.point);
    EXPECT_NEAR(q.fraction, 1.0, 1e-7); // beyond the end: the end
    const KeyPlace r = place_near(motion, s.curve, {90.0, 61.0}, 8.0);
    EXPECT_NEAR(r.fraction, (100.0 + 61.0) / 200.0, 1e-7);
}

TEST(KeyEdits, PointKeysFollowTheirPointAndKeepTheirTime) {
    Document doc(keyed_scene(), {});
    DerivedData derived;
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    const glm::dvec2 moved = doc.scene().curve.points[3] + glm::dvec2(25.0, -10.0);
    ASSERT_TRUE(doc.apply("move", MovePoints{3, {moved}}));
    ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
    EXPECT_EQ(doc.scene().motion.keys[2].time, 2.0);
    const MotionSample at_key = derived.motion()->at(2.0 / 4.0);
    EXPECT_NEAR(at_key.position.x, moved.x, 1e-7);
    EXPECT_NEAR(at_key.position.y, moved.y, 1e-7);
}

} // namespace
} // namespace mp

namespace mp {
namespace {

TEST(KeyTimeline, ADiamondDragSnapsAndIsOneUndoStepEscapeRestores) {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
    s.motion.keys = {Key{0.0, KeyPlace::at_fraction(0.0), false},
                     Key{1.0, KeyPlace::at_fraction(0.25), false},
                     Key{3.0, KeyPlace::at_fraction(1.0), false}};
    s.motion.spans = std::vector<TimingFunction>(2);
    Document doc(s, {});
    const Motion motion(doc.scene());
    KeyTimeline tl;
    tl.begin_slide(doc, 1);
    EXPECT_EQ(tl.selected_key(), 1);
    EXPECT_EQ(tl.selected_span(), 1);
    tl.drag_slide(doc, motion, {60.0, 3.0}, 5.0);
    EXPECT_NEAR(doc.scene().motion.keys[1].place.fraction, 0.3, 1e-7);
    const auto snapped = tl.drag_slide(doc, motion, {98.0, 2.0}, 5.0);
    ASSERT_TRUE(snapped);
    EXPECT_NE(snapped->text.find("on point 1"), std::string::npos);
    EXPECT_EQ(doc.scene().motion.keys[1].place, KeyPlace::at_point(1));
    EXPECT_TRUE(tl.end_drag());
    EXPECT_EQ(doc.undo_label(), "Move key 1");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene().motion.keys[1].place, KeyPlace::at_fraction(0.25));
    EXPECT_FALSE(doc.can_undo()) << "one step for the whole drag";

    tl.begin_retime(doc, 1);
    tl.drag_retime(doc, 40);
    EXPECT_EQ(doc.scene().motion.keys[1].time, 40.0 / 24.0);
    tl.cancel_drag();
    EXPECT_EQ(doc.scene().motion.keys[1].time, 1.0);
    EXPECT_FALSE(doc.can_undo());
}

TEST(KeyTimeline, StepsPauseAndStayOnTheMotionsFrames) {
    MotionSpec spec; // 3 s at 24 fps: frames 0 .. 72
    Playback pb;
    pb.play(0.0);
    EXPECT_EQ(KeyTimeline::step(pb, 1.0, spec, 0.0, 1), 1);
    EXPECT_FALSE(pb.playing());
    EXPECT_EQ(pb.time(5.0), 1.0 / 24.0);
    EXPECT_EQ(KeyTimeline::step(pb, 1.0, spec, 0.0, -1), 0); // not before frame 0
    pb.set_mode(Motion::Playback::once);
    EXPECT_EQ(KeyTimeline::go_to_frame(pb, 1.0, spec, 500), 72);
    EXPECT_EQ(pb.time(1.0), 3.0);
    pb.set_mode(Motion::Playback::loop); // the loop's seam is frame 0: the end is shown just short
    KeyTimeline::go_to_frame(pb, 1.0, spec, 72);
    EXPECT_LT(pb.time(1.0), 3.0);
    EXPECT_EQ(KeyTimeline::current_frame(spec, pb.time(1.0)), 72);
}

} // namespace
} // namespace mp
