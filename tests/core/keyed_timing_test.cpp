// Keyed timing: keys hit their places at their times, spans follow their profiles, smooth keys
// match speeds, one key's edit equals a rebuild, version 2 files read and write.
#include "core/keyed_timing.hpp"
#include "core/motion.hpp"
#include "core/scene_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace {

using namespace mp;

TimingFunction profile(ProfileKind kind) {
    TimingFunction f;
    f.kind = kind;
    return f;
}

TimingFunction bezier(double x1, double y1, double x2, double y2) {
    TimingFunction f;
    f.kind = ProfileKind::cubic_bezier;
    f.cubic_bezier = {x1, y1, x2, y2};
    return f;
}

// Keys 0 .. m at 0 .. m seconds and random places, key i smooth where smooth(i) holds.
template <class Smooth>
std::vector<ResolvedKey> keys_a_second_apart(std::mt19937_64& rng, int m, Smooth smooth) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ResolvedKey> keys;
    for (int i = 0; i <= m; ++i)
        keys.push_back({static_cast<double>(i), unit(rng), smooth(i)});
    return keys;
}

TEST(KeyedTiming, KeysAreHitAtTheirTimes) {
    const KeyedTiming k(
        {{0.0, 0.1, false}, {1.5, 0.6, false}, {2.0, 0.6, false}, {4.0, 0.2, false}},
        {profile(ProfileKind::sine), profile(ProfileKind::hold), profile(ProfileKind::min_jerk)});
    EXPECT_EQ(k.evaluate(0.0).s, 0.1);
    EXPECT_EQ(k.evaluate(1.5 / 4.0).s, 0.6);
    EXPECT_EQ(k.evaluate(2.0 / 4.0).s, 0.6);
    EXPECT_EQ(k.evaluate(1.0).s, 0.2);
    // The hold rests; the last span goes back (reverses) along the path.
    EXPECT_EQ(k.evaluate(0.45).s, 0.6);
    EXPECT_EQ(k.evaluate(0.45).v, 0.0);
    EXPECT_LT(k.evaluate(0.75).v, 0.0);
    // Inside the sine span: p0 + sine(tau) (p1 - p0), v scaled by the span's share of the time.
    const double tau = 0.3;
    const TimingSample local = sine_ease(tau);
    const TimingSample s = k.evaluate(tau * 1.5 / 4.0);
    EXPECT_NEAR(s.s, 0.1 + local.s * 0.5, 1e-15);
    EXPECT_NEAR(s.v, local.v * 0.5 * 4.0 / 1.5, 1e-12);
}

TEST(KeyedTiming, OneSpanIsTheProfileBitwise) {
    TimingFunction f = profile(ProfileKind::sine_constant);
    f.sine_constant = {0.25, 0.7};
    const KeyedTiming k({{0.0, 0.0, false}, {2.7, 1.0, false}}, {f});
    for (double t = 0.0; t <= 1.0; t += 0.013) {
        EXPECT_EQ(k.evaluate(t).s, evaluate(f, t).s) << t;
        EXPECT_EQ(k.evaluate(t).v, evaluate(f, t).v) << t;
    }
}

TEST(KeyedTiming, SmoothKeyBetweenBeziersMatchesSpeeds) {
    const KeyedTiming k({{0.0, 0.0, false}, {1.0, 0.3, true}, {3.0, 1.0, false}},
                        {bezier(0.3, 0.1, 0.6, 0.4), bezier(0.2, 0.9, 0.7, 1.0)});
    const KeySpeeds sp = k.speeds(1);
    EXPECT_EQ(sp.continuity, KeyContinuity::smooth);
    EXPECT_FALSE(sp.jump);
    EXPECT_NEAR(sp.before, sp.after, 1e-9 * std::fabs(sp.after));
    // The handles' influence (x) is kept; the speed is the mean of the two given ones.
    EXPECT_EQ(k.span_profile(0).cubic_bezier.x2, 0.6);
    EXPECT_EQ(k.span_profile(1).cubic_bezier.x1, 0.2);
    const double given_before = (1.0 - 0.4) / (1.0 - 0.6) * 0.3 / 1.0;
    const double given_after = 0.9 / 0.2 * 0.7 / 2.0;
    EXPECT_NEAR(sp.before, 0.5 * (given_before + given_after), 1e-12);
    // Numerically too: the place's slope on either side of the key.
    const double h = 1e-7, t = 1.0 / 3.0;
    const double left = (k.evaluate(t).s - k.evaluate(t - h).s) / h;
    const double right = (k.evaluate(t + h).s - k.evaluate(t).s) / h;
    EXPECT_NEAR(left, right, 1e-4 * right);
}

TEST(KeyedTiming, SmoothKeyTakesTheFixedSidesSpeed) {
    // Linear on the left (fixed slope 1), bezier on the right.
    const KeyedTiming k({{0.0, 0.0, false}, {1.0, 0.5, true}, {2.0, 1.0, false}},
                        {profile(ProfileKind::linear), bezier(0.3, 0.0, 0.6, 1.0)});
    const KeySpeeds sp = k.speeds(1);
    EXPECT_EQ(sp.continuity, KeyContinuity::smooth);
    EXPECT_NEAR(sp.after, 0.5, 1e-12);
    EXPECT_NEAR(sp.before, 0.5, 1e-15);
}

TEST(KeyedTiming, SmoothKeyBetweenRestToRestProfilesIsAStop) {
    const KeyedTiming k({{0.0, 0.0, false}, {1.0, 0.5, true}, {2.0, 1.0, false}},
                        {profile(ProfileKind::sine), profile(ProfileKind::min_jerk)});
    EXPECT_EQ(k.speeds(1).continuity, KeyContinuity::stop);
    EXPECT_FALSE(k.speeds(1).jump);
}

TEST(KeyedTiming, SmoothKeyThatCannotBeMatchedIsReported) {
    const KeyedTiming k({{0.0, 0.0, false}, {1.0, 0.5, true}, {2.0, 1.0, false}},
                        {profile(ProfileKind::linear), profile(ProfileKind::sine)});
    EXPECT_EQ(k.speeds(1).continuity, KeyContinuity::impossible);
    EXPECT_TRUE(k.speeds(1).jump);
}

TEST(KeyedTiming, EditingOneKeyEqualsARebuild) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int m = 40;
    std::vector<ResolvedKey> keys = keys_a_second_apart(rng, m, [](int i) { return i % 3 == 1; });
    std::vector<TimingFunction> spans;
    for (int i = 0; i < m; ++i)
        spans.push_back(bezier(unit(rng), unit(rng), unit(rng), unit(rng)));
    KeyedTiming edited(keys, spans);
    for (int e = 0; e < 30; ++e) {
        const int i = 1 + static_cast<int>(rng() % (m - 1));
        keys[static_cast<std::size_t>(i)].place = unit(rng);
        keys[static_cast<std::size_t>(i)].smooth = rng() % 2 == 0;
        edited.update_key(i, keys[static_cast<std::size_t>(i)]);
    }
    keys.back().time = 55.0; // the duration
    edited.update_key(m, keys.back());
    const KeyedTiming rebuilt(keys, spans);
    for (double t = 0.0; t <= 1.0; t += 0.00123)
        ASSERT_EQ(edited.evaluate(t).s, rebuilt.evaluate(t).s) << t;
    for (int i = 0; i <= m; ++i)
        EXPECT_EQ(edited.speeds(i).continuity, rebuilt.speeds(i).continuity) << i;
}

// Cubic-bezier spans are solved by solvers shared per time handles (timing_cubic_bezier.hpp):
// changing spans' handles one at a time, as a drag in the graph does, gives the tables of a
// rebuild, and the values of the profiles themselves.
TEST(KeyedTiming, EditingSpanHandlesEqualsARebuild) {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int m = 6;
    const std::vector<ResolvedKey> keys = keys_a_second_apart(rng, m, [](int i) { return i == 2; });
    std::vector<TimingFunction> spans;
    for (int i = 0; i < m; ++i)
        spans.push_back(i == 4 ? profile(ProfileKind::sine) : bezier(0.42, 0.0, 0.58, 1.0));
    KeyedTiming edited(keys, spans);
    for (int e = 0; e < 60; ++e) {
        const int i = static_cast<int>(rng() % m);
        spans[static_cast<std::size_t>(i)] =
            e % 7 == 0 ? profile(ProfileKind::linear)
                       : bezier(unit(rng), 3.0 * unit(rng) - 1.0, unit(rng), unit(rng));
        edited.update_span(i, spans[static_cast<std::size_t>(i)]);
    }
    const KeyedTiming rebuilt(keys, spans);
    EXPECT_TRUE(edited == rebuilt);
    for (double t = 0.0; t <= 1.0; t += 0.00123) {
        ASSERT_EQ(edited.evaluate(t).s, rebuilt.evaluate(t).s) << t;
        const int i = rebuilt.span_at(t);
        const double width =
            keys[static_cast<std::size_t>(i) + 1].time - keys[static_cast<std::size_t>(i)].time;
        const double tau = (t * keys.back().time - keys[static_cast<std::size_t>(i)].time) / width;
        const double p0 = keys[static_cast<std::size_t>(i)].place;
        const double p1 = keys[static_cast<std::size_t>(i) + 1].place;
        const double expected = p0 + evaluate(rebuilt.span_profile(i), tau).s * (p1 - p0);
        EXPECT_NEAR(edited.evaluate(t).s, std::clamp(expected, 0.0, 1.0), 1e-12) << t;
    }
}

// Retiming a key moves a span start across buckets of the span index: the incremental update of
// the index must give the same tables as a rebuild (operator== compares them all), and span_at
// the same spans. Bunched keys put many spans in one bucket, sparse ones leave buckets empty.
TEST(KeyedTiming, RetimingKeysEqualsARebuild) {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ResolvedKey> keys{{0.0, 0.0, false}};
    for (int i = 1; i <= 60; ++i)
        keys.push_back(
            {keys.back().time + (i % 20 < 12 ? 1e-3 : 2.0) * (0.5 + unit(rng)), unit(rng), false});
    const std::vector<TimingFunction> spans(keys.size() - 1);
    KeyedTiming edited(keys, spans);
    for (int e = 0; e < 200; ++e) {
        const auto i = 1 + static_cast<std::size_t>(rng() % (keys.size() - 2));
        const double before = keys[i - 1].time, after = keys[i + 1].time;
        keys[i].time = before + (after - before) * (0.01 + 0.98 * unit(rng));
        edited.update_key(static_cast<int>(i), keys[i]);
    }
    const KeyedTiming rebuilt(keys, spans);
    EXPECT_TRUE(edited == rebuilt);
    for (int j = 0; j < 20000; ++j) {
        const double t = unit(rng);
        ASSERT_EQ(edited.span_at(t), rebuilt.span_at(t)) << t;
        ASSERT_EQ(edited.evaluate(t).s, rebuilt.evaluate(t).s) << t;
    }
}

TEST(KeyedTiming, ValidateNamesTheKey) {
    const std::vector<TimingFunction> three(3, TimingFunction{});
    const Status s = validate_keys({{0, 0}, {1.5, 0.5}, {1.5, 0.6}, {4, 1}}, three);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().field, "keys/2/time");
    EXPECT_EQ(s.error().message, "must be greater than the previous key's 1.5, got 1.5");
    EXPECT_EQ(validate_keys({{0.5, 0}, {1, 1}}, {TimingFunction{}}).error().field, "keys/0/time");
    EXPECT_EQ(validate_keys({{0, 0}, {1, 1.5}}, {TimingFunction{}}).error().field, "keys/1/at");
    EXPECT_EQ(validate_keys({{0, 0}, {1, 1}}, three).error().field, "spans");
}

Scene keyed_scene() {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{10, 20}, {40, 20}, {40, 60}, {100, 60}};
    s.motion.fps = 30;
    s.motion.keys = {{0.0, KeyPlace::at_fraction(0.0), false},
                     {1.25, KeyPlace::at_point(2), true},
                     {2.0, KeyPlace::at_point(2), false},
                     {3.5, KeyPlace::at_fraction(1.0), false}};
    TimingFunction preset;
    preset.kind = ProfileKind::preset;
    preset.preset = Preset::in_out_cubic;
    s.motion.spans = {bezier(0.42, 0.0, 0.58, 1.0), profile(ProfileKind::hold), preset};
    return s;
}

TEST(KeyedMotion, PointKeysSitOnTheirControlPoint) {
    const Scene s = keyed_scene();
    const Motion motion(s);
    // Point 2 is (40, 60), 70 of the 130 path units.
    EXPECT_NEAR(motion.timing().key(1).place, 70.0 / 130.0, 1e-15);
    EXPECT_NEAR(motion.at_time(1.25, Motion::Playback::once).position.x, 40.0, 1e-9);
    EXPECT_NEAR(motion.at_time(1.25, Motion::Playback::once).position.y, 60.0, 1e-9);
    EXPECT_NEAR(motion.at_time(1.7, Motion::Playback::once).position.y, 60.0, 1e-9);
    EXPECT_EQ(motion.at(1.0).position, glm::dvec2(100, 60));
    // Moving the point moves the key with it.
    Scene moved = s;
    moved.curve.points[2] = {40, 100}; // path 30 + 80 + 72.1...
    Motion m2(s);
    m2.update_point(moved, 2);
    EXPECT_NEAR(m2.at_time(1.25, Motion::Playback::once).position.y, 100.0, 1e-9);
    EXPECT_EQ(m2.at_time(1.25, Motion::Playback::once).position,
              Motion(moved).at_time(1.25, Motion::Playback::once).position);
}

TEST(KeyedMotion, FramesAreAtNOverFps) {
    const Scene s = keyed_scene();
    EXPECT_EQ(s.motion.last_frame(), 105); // floor(3.5 * 30)
    EXPECT_EQ(frame_time(36, 24.0), 1.5);
    const Motion motion(s);
    EXPECT_EQ(motion.at_frame(105, 30).position, glm::dvec2(100, 60));
}

TEST(KeyedSceneJson, Version2RoundTripsAndNamesPaths) {
    const Scene s = keyed_scene();
    const std::string text = scene_to_json(s);
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
    const Expected<Scene> back = parse_scene(text, "k.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(*back, s);

    const std::string bad = R"({"version": 2, "curve": {"kind": "linear", "points": [[0,0],[1,0]]},
      "motion": {"keys": [{"time": 0, "at": 0}, {"time": 1.5, "at": 0.5}, {"time": 1.5, "at": 0.7},
      {"time": 4, "at": 1}], "spans": [{"profile": "linear"}, {"profile": "hold"},
      {"profile": "trapezoid", "t1": 0.2, "t2": 0.7}]}})";
    const Expected<Scene> e = parse_scene(bad, "bad.json");
    ASSERT_FALSE(e);
    EXPECT_EQ(
        e.error().describe(),
        "bad.json: /motion/keys/2/time: must be greater than the previous key's 1.5, got 1.5");

    const std::string duration =
        R"({"version": 2, "curve": {"kind": "linear", "points": [[0,0],[1,0]]},
      "motion": {"keys": [{"time": 0, "at": 0}, {"time": 2, "at": 1}], "duration": 3,
      "spans": [{"profile": "preset", "name": "out-bounce"}]}})";
    EXPECT_EQ(parse_scene(duration).error().field, "/motion/duration");
}

TEST(KeyedSceneJson, Version1ReadsAsOneSpan) {
    const std::string v1 = R"({"version": 1, "curve": {"kind": "linear", "points": [[0,0],[1,0]]},
      "motion": {"profile": "sine-constant", "k1": 0.25, "k2": 0.75, "duration": 4}})";
    const Expected<Scene> s = parse_scene(v1);
    ASSERT_TRUE(s) << s.error().describe();
    ASSERT_EQ(s->motion.keys.size(), 2u);
    EXPECT_EQ(s->motion.keys[1].time, 4.0);
    EXPECT_EQ(s->motion.keys[1].place.fraction, 1.0);
    EXPECT_EQ(s->motion.spans.front().kind, ProfileKind::sine_constant);
    EXPECT_EQ(s->motion.fps, 24.0);
}

} // namespace

namespace {

// The bucketed search finds the same span as a plain search for every t, uneven keys included.
TEST(KeyedTiming, SpanAtMatchesALinearScan) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<mp::ResolvedKey> keys{{0.0, 0.0, false}};
    double time = 0.0;
    for (int i = 0; i < 300; ++i) {
        time += i % 50 < 40 ? 1e-3 * (1.0 + unit(rng)) : 5.0 * unit(rng) + 1e-6; // bunched, sparse
        keys.push_back({time, unit(rng), false});
    }
    const mp::KeyedTiming k(keys, std::vector<mp::TimingFunction>(keys.size() - 1));
    auto scan = [&](double t) {
        int i = 0;
        while (i + 1 < k.span_count() && k.key(i + 1).time / k.duration() <= t)
            ++i;
        return i;
    };
    for (int j = 0; j < 20000; ++j) {
        const double t = j < 300 ? keys[static_cast<std::size_t>(j)].time / time : unit(rng);
        ASSERT_EQ(k.span_at(t), scan(t)) << t;
    }
    EXPECT_EQ(k.span_at(0.0), 0);
    EXPECT_EQ(k.span_at(1.0), k.span_count() - 1);
    // Outside [0, 1] the time is clamped (NaN counts as 0), as in evaluate().
    EXPECT_EQ(k.span_at(-0.5), 0);
    EXPECT_EQ(k.span_at(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(k.span_at(7.0), k.span_count() - 1);
}

} // namespace

namespace {

TEST(KeyedTiming, EveryKeyIsHitExactlyWithUnevenTimes) {
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<mp::ResolvedKey> keys{{0.0, unit(rng), false}};
        for (int i = 0; i < 5; ++i)
            keys.push_back({keys.back().time + 0.1 + 3.0 * unit(rng), unit(rng), false});
        mp::TimingFunction f;
        f.kind = mp::ProfileKind::min_jerk;
        const mp::KeyedTiming k(keys, std::vector<mp::TimingFunction>(keys.size() - 1, f));
        for (int i = 0; i + 1 < k.key_count(); ++i)
            ASSERT_EQ(k.evaluate(keys[static_cast<std::size_t>(i)].time / k.duration()).s,
                      keys[static_cast<std::size_t>(i)].place)
                << trial << " key " << i;
        ASSERT_EQ(k.evaluate(1.0).s, keys.back().place) << trial;
    }
}

} // namespace
