// The timeline's rest: the playback range (its ends, and playback looping within it at the
// clock's pace), a key's place typed as text, and the key selection following its key across
// undo and redo (not just clamped to the key count).
#include "ui/document.hpp"
#include "ui/key_edits.hpp"
#include "ui/timeline.hpp"
#include "ui/timeline_range.hpp"

#include "../core/curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

// Keys at 0, 1, 2, 4 s (frames 0, 24, 48, 96 at 24 fps).
Scene four_keys(CurveKind kind = CurveKind::catmull_rom) {
    Scene s;
    s.curve = test::random_walk(kind, 10, 3);
    if (kind != CurveKind::hermite) s.curve.tangents.clear();
    s.motion.fps = 24.0;
    s.motion.keys = {
        Key{0.0, KeyPlace::at_fraction(0.0), false}, Key{1.0, KeyPlace::at_fraction(0.3), false},
        Key{2.0, KeyPlace::at_fraction(0.6), false}, Key{4.0, KeyPlace::at_fraction(1.0), false}};
    s.motion.spans.assign(3, TimingFunction{});
    return s;
}

TEST(PlaybackRange, EndsAreClampedAndKeepAFrameBetween) {
    const MotionSpec spec = four_keys().motion; // frames 0 .. 96
    PlaybackRange r;
    EXPECT_FALSE(r.active());
    r.set_in(spec, 24); // no out yet: the motion's end
    ASSERT_TRUE(r.active());
    EXPECT_EQ(r.in_frame(), 24);
    EXPECT_EQ(r.out_frame(), 96);
    r.set_out(spec, 48);
    EXPECT_EQ(r.out_frame(), 48);
    r.set_out(spec, 10); // before in: in goes back to the start
    EXPECT_EQ(r.in_frame(), 0);
    EXPECT_EQ(r.out_frame(), 10);
    r.set_in(spec, 500); // clamped to the last frame but one; out past it goes to the end
    EXPECT_EQ(r.in_frame(), 95);
    EXPECT_EQ(r.out_frame(), 96);
    r.set_out(spec, -3);
    EXPECT_EQ(r.out_frame(), 1);
    EXPECT_EQ(r.in_frame(), 0);
    // Dragging a handle stops a frame short of the other one.
    r.set_in(spec, 24);
    r.set_out(spec, 48);
    r.begin_drag(PlaybackRange::End::in);
    r.drag_to(spec, 70);
    EXPECT_EQ(r.in_frame(), 47);
    EXPECT_EQ(r.out_frame(), 48);
    r.end_drag();
    EXPECT_FALSE(r.drag_to(spec, 3).has_value()); // no drag: nothing changes
    EXPECT_EQ(r.in_frame(), 47);
    // A shorter motion pulls out in; one with no frame left between drops the range.
    MotionSpec shorter = spec;
    shorter.set_duration(1.0); // frames 0 .. 24
    r.set_in(spec, 10);
    r.set_out(spec, 60);
    r.keep_valid(shorter);
    EXPECT_EQ(r.out_frame(), 24);
    r.set_in(spec, 30);
    r.keep_valid(shorter);
    EXPECT_FALSE(r.active());
    r.set_in(spec, 5);
    r.clear();
    EXPECT_FALSE(r.active());
}

// Frames 24 .. 48 (1 s .. 2 s): play pressed at frame 0 starts at the in frame, and then the
// time is in + (elapsed modulo 1 s) at every frame, for 10 s of 60 Hz frames (the loop keeps the
// clock's pace, never drifting by a frame), always inside the range.
TEST(PlaybackRange, PlayLoopsWithinTheRangeAtTheClocksPace) {
    const MotionSpec spec = four_keys().motion;
    PlaybackRange r;
    r.set_in(spec, 24);
    r.set_out(spec, 48);
    Playback pb;
    pb.play(0.0);
    r.keep_playing_within(pb, 0.0, spec);
    EXPECT_EQ(pb.time(0.0), 1.0);
    int wraps = 0;
    double previous = 1.0;
    for (int i = 1; i <= 600; ++i) {
        const double now = i / 60.0;
        r.keep_playing_within(pb, now, spec);
        const double t = pb.time(now);
        ASSERT_GE(t, 1.0) << now;
        ASSERT_LE(t, 2.0) << now;
        // On the cycle of the 1 s range (the out frame and the in frame are its seam).
        const double d = std::abs(t - (1.0 + std::fmod(now, 1.0)));
        EXPECT_LE(std::min(d, 1.0 - d), 1e-9) << now;
        if (t < previous) ++wraps;
        previous = t;
        EXPECT_TRUE(pb.playing());
    }
    EXPECT_EQ(wraps, 9); // 10 s of a 1 s range, started at its beginning
    // Paused, the range leaves the playhead alone (scrubbing outside it is allowed).
    pb.pause_at(0.25, 11.0);
    r.keep_playing_within(pb, 11.5, spec);
    EXPECT_EQ(pb.time(11.5), 0.25);
    // At double speed the loop still keeps the clock: 0.75 s later is 1.5 s into the range.
    pb.pause_at(1.0, 20.0);
    pb.set_speed(2.0, 20.0);
    pb.play(20.0);
    r.keep_playing_within(pb, 20.75, spec);
    EXPECT_NEAR(pb.time(20.75), 1.5, 1e-12);
    // In once mode playback stops at the out frame.
    pb.set_mode(Motion::Playback::once);
    r.keep_playing_within(pb, 21.0, spec); // 2.0 s: on out, still playing
    EXPECT_TRUE(pb.playing());
    r.keep_playing_within(pb, 21.2, spec);
    EXPECT_FALSE(pb.playing());
    EXPECT_EQ(pb.time(30.0), 2.0);
}

TEST(KeyPlaceText, PercentFractionAndPointParse) {
    EXPECT_EQ(*parse_key_place("35 %"), KeyPlace::at_fraction(0.35));
    EXPECT_EQ(*parse_key_place(" 35% "), KeyPlace::at_fraction(0.35));
    EXPECT_EQ(*parse_key_place("0.35"), KeyPlace::at_fraction(0.35));
    EXPECT_EQ(*parse_key_place("1"), KeyPlace::at_fraction(1.0));
    EXPECT_EQ(*parse_key_place("0 %"), KeyPlace::at_fraction(0.0));
    EXPECT_EQ(*parse_key_place("p3"), KeyPlace::at_point(3));
    EXPECT_EQ(*parse_key_place("point 6"), KeyPlace::at_point(6));
    EXPECT_EQ(*parse_key_place("P0"), KeyPlace::at_point(0));
    for (const char* bad : {"", "abc", "35 %%", "p", "p-1", "p3x", "0.3 m", "nan"}) {
        const auto r = parse_key_place(bad);
        ASSERT_FALSE(r.has_value()) << bad;
        EXPECT_EQ(r.error().field, "place");
        EXPECT_NE(r.error().message.find("percentage"), std::string::npos) << bad;
    }
    for (const char* off : {"1.5", "-0.1", "101 %"}) {
        const auto r = parse_key_place(off);
        ASSERT_FALSE(r.has_value()) << off;
        EXPECT_NE(r.error().message.find("off the path"), std::string::npos) << off;
    }
    // What the field shows reads back as the same place (points exactly, fractions to the
    // six digits shown).
    EXPECT_EQ(*parse_key_place(place_text(KeyPlace::at_point(9))), KeyPlace::at_point(9));
    EXPECT_EQ(place_text(KeyPlace::at_fraction(0.35)), "35 %");
    EXPECT_NEAR(parse_key_place(place_text(KeyPlace::at_fraction(0.123456789)))->fraction,
                0.123456789, 5e-7);
}

// The typed place goes through the key edit: a fraction moves the key, a Bezier handle is
// refused with the edit's own reason, and each is one undo step.
TEST(KeyPlaceText, TypedPlacesAreKeyEditsWithTheirChecks) {
    Document doc(four_keys(CurveKind::bezier), {});
    ASSERT_EQ(doc.scene().curve.points.size() % 3, 1u);
    const auto place = parse_key_place("45 %");
    ASSERT_TRUE(place.has_value());
    ASSERT_TRUE(doc.apply("Move key 1", MoveKeyPlace{1, *place}));
    EXPECT_EQ(doc.scene().motion.keys[1].place, KeyPlace::at_fraction(0.45));
    ASSERT_TRUE(doc.apply("Move key 2", MoveKeyPlace{2, *parse_key_place("p3")}));
    EXPECT_EQ(doc.scene().motion.keys[2].place, KeyPlace::at_point(3));
    const auto handle = doc.apply("Move key 2", MoveKeyPlace{2, *parse_key_place("p4")});
    ASSERT_FALSE(handle.has_value());
    EXPECT_EQ(handle.error().field, "/motion/keys/2/at/point") << handle.error().describe();
    EXPECT_EQ(doc.scene().motion.keys[2].place, KeyPlace::at_point(3));
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene().motion.keys[2].place, KeyPlace::at_fraction(0.6));
}

TEST(KeySelection, FollowKeyAcrossAddedAndRemovedKeys) {
    const MotionSpec four = four_keys().motion; // 0, 1, 2, 4 s
    MotionSpec five = four;                     // a key added at 0.5 s: 0, 0.5, 1, 2, 4
    five.keys.insert(five.keys.begin() + 1, Key{0.5, KeyPlace::at_fraction(0.1), false});
    five.spans.push_back(TimingFunction{});
    MotionSpec three = four; // key 1 removed: 0, 2, 4
    three.keys.erase(three.keys.begin() + 1);
    three.spans.pop_back();
    for (int k = 0; k < 4; ++k) { // the key added before key k shifts it
        const int to = follow_key(four, five, k);
        EXPECT_EQ(to, k == 0 ? 0 : k + 1);
        EXPECT_EQ(five.keys[static_cast<std::size_t>(to)].time,
                  four.keys[static_cast<std::size_t>(k)].time);
    }
    EXPECT_EQ(follow_key(five, four, 1), -1); // the added key itself is gone when undone
    EXPECT_EQ(follow_key(five, four, 3), 2);
    EXPECT_EQ(follow_key(four, three, 1), -1);
    EXPECT_EQ(follow_key(four, three, 2), 1);
    EXPECT_EQ(follow_key(four, three, 3), 2);
    EXPECT_EQ(follow_key(three, four, 1), 2); // redo of the delete's undo
    MotionSpec retimed = four;                // the same count: the same key
    retimed.keys[2].time = 1.5;
    EXPECT_EQ(follow_key(four, retimed, 2), 2);
    MotionSpec other = MotionSpec{}; // a different motion: the key at the same time, or none
    EXPECT_EQ(follow_key(four, other, 0), 0);
    EXPECT_EQ(follow_key(four, other, 1), -1);
    EXPECT_EQ(follow_key(four, four, -1), -1);
    EXPECT_EQ(follow_key(four, four, 7), -1);
}

// Through the Document: K-like add at 0.5 s, select the key at 2 s (index 3), undo: the
// selection is the key at 2 s (now index 2), not index 3 clamped (the key at 4 s); redo: index
// 3 again. Deleting the selected key's neighbour and undoing follows the same way.
TEST(KeySelection, UndoAndRedoKeepTheSelectedKeyNotItsIndex) {
    Document doc(four_keys(), {});
    KeyTimeline tl;
    ASSERT_TRUE(doc.apply("Add key", AddKey{0.5, KeyPlace::at_fraction(0.1)}));
    tl.select_key(doc.scene().motion, 3);
    ASSERT_EQ(doc.scene().motion.keys[3].time, 2.0);
    MotionSpec before = doc.scene().motion;
    ASSERT_TRUE(doc.undo());
    tl.follow_keys(before, doc.scene().motion);
    ASSERT_EQ(tl.selected_key(), 2);
    EXPECT_EQ(doc.scene().motion.keys[2].time, 2.0);
    EXPECT_EQ(tl.selected_span(), 2);
    before = doc.scene().motion;
    ASSERT_TRUE(doc.redo());
    tl.follow_keys(before, doc.scene().motion);
    EXPECT_EQ(tl.selected_key(), 3);
    ASSERT_TRUE(doc.apply("Delete key 2", DeleteKey{2})); // keys 0, 0.5, 2, 4
    tl.select_key(doc.scene().motion, 2);                 // the key at 2 s
    before = doc.scene().motion;
    ASSERT_TRUE(doc.undo()); // key 1 s is back at index 2
    tl.follow_keys(before, doc.scene().motion);
    ASSERT_EQ(tl.selected_key(), 3);
    EXPECT_EQ(doc.scene().motion.keys[3].time, 2.0);
}

} // namespace
} // namespace mp
