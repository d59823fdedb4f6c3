// Keyed timing: the motion as keys pinned in time ("be at this place at 1.5 s") with a profile per
// span between two keys, the way animation packages key a motion path. Key i has a time T_i in
// seconds (T_0 = 0 < T_1 < ... < T_m = duration) and a place p_i, a fraction of the path length
// in [0, 1] (keys on control points are resolved to fractions by the motion, motion.hpp). On span
// i, with local time tau = (T - T_i) / (T_{i+1} - T_i), the place is
//   p(T) = p_i + s_i(tau) (p_{i+1} - p_i), clamped to [0, 1] (overshooting profiles stop at the
// path's ends), where s_i is the span's TimingFunction (timing.hpp). Places may go back (the ball
// reverses) or repeat (a rest).
//
// Smooth keys: a key marked smooth gets the same speed (path fraction per second, so the same
// path units per second) on both sides, to 1e-9 relative. What is adjusted is what the adjacent
// spans leave free: the time-side handle slope of a cubic-bezier span (y1 at its start, y2 at its
// end, keeping the handle's influence x1 or x2, like After Effects' continuous keys). Both sides
// free: both take the mean of the two speeds the handles had; one side free: it takes the other
// side's speed; neither: the key is reported as it is (a stop when both speeds are 0, e.g. between
// two sine spans, which are rest to rest; otherwise "cannot be made smooth" with both speeds).
// The adjustment always starts from the spans as given, so editing one key gives the same result
// as building everything again.
//
// Cost: evaluate() is a binary search over the key times plus one span profile, no allocation
// (bench/keyed_timing_bench.cpp: 10 000 keys, random t); cubic-bezier spans share a solver per
// distinct time handles, made when the span is placed (about 12 microseconds each). update_key()
// re-solves the two spans beside the key and the smoothing of the keys at their ends: O(1) besides
// the O(m) shift of the normalized times when the duration changes.
#pragma once

#include "expected.hpp"
#include "timing.hpp"
#include "timing_cubic_bezier.hpp"

#include <string>
#include <vector>

namespace mp {

// How a key's two speeds relate after smoothing.
enum class KeyContinuity {
    free,      // not marked smooth: the speeds are whatever the spans give (a jump is allowed)
    smooth,    // marked smooth and matched, speed != 0
    stop,      // marked smooth, both speeds 0 (rest-to-rest neighbours): a stop, which is fine
    impossible // marked smooth but neither neighbour has a free handle and the speeds differ
};
std::string_view to_string(KeyContinuity c); // "free", "smooth", "stop", "cannot be made smooth"

struct KeySpeeds {
    double before = 0.0; // path fraction per second just before the key (0 at the first key)
    double after = 0.0;  // just after (0 at the last key)
    KeyContinuity continuity = KeyContinuity::free;
    // A jump: |before - after| > 1e-9 max(|before|, |after|). Infinite speeds count as a jump.
    bool jump = false;
};

// One key as the keyed timing needs it: the place already resolved to a fraction.
struct ResolvedKey {
    double time = 0.0;  // seconds
    double place = 0.0; // fraction of the path length in [0, 1]
    bool smooth = false;
    bool operator==(const ResolvedKey&) const = default;
};

// Checks the keys and spans a KeyedTiming can be built from: at least 2 keys, the first at 0,
// times finite and strictly increasing, places finite in [0, 1], one span per gap, every span's
// validate(). Error fields are relative to the motion object: "keys/2/time", "spans/0/x1".
Status validate_keys(const std::vector<ResolvedKey>& keys,
                     const std::vector<TimingFunction>& spans);

class KeyedTiming {
public:
    // One sine span from place 0 to 1 over 1 s.
    KeyedTiming();
    // Precondition: validate_keys(keys, spans) is ok (asserted in debug builds).
    KeyedTiming(std::vector<ResolvedKey> keys, std::vector<TimingFunction> spans);

    int key_count() const { return static_cast<int>(m_keys.size()); }
    int span_count() const { return static_cast<int>(m_given.size()); }
    double duration() const { return m_keys.back().time; }
    const ResolvedKey& key(int i) const { return m_keys[static_cast<std::size_t>(i)]; }
    // The profile of span i as evaluated: the given one with the smooth keys' handle slopes.
    const TimingFunction& span_profile(int i) const {
        return m_profiles[static_cast<std::size_t>(i)];
    }
    // The profile of span i as given.
    const TimingFunction& given_profile(int i) const {
        return m_given[static_cast<std::size_t>(i)];
    }

    // Normalized time t in [0, 1] over the whole motion (clamped; NaN counts as 0) -> s, the
    // place (fraction of the path length, clamped to [0, 1]); v = ds/dt and a = d2s/dt2 in
    // normalized time (multiply v by 1 / duration for fractions per second). At a key's time the
    // span starting there is used (so s is that key's place exactly); t = 1 is the last key's
    // place exactly. With one span from 0 to 1, s(t) is the span profile's s(t) bitwise, except
    // that a cubic-bezier span is solved by its prepared CubicBezierSolver, within a few ulps of
    // evaluate() and as accurate (timing_cubic_bezier.hpp).
    TimingSample evaluate(double t) const;
    // The span holding normalized time t (clamped to [0, 1]): a bucket index (span_count() equal
    // buckets of t, each knowing the spans that overlap it) narrows the search; where a bucket
    // holds at most three spans (evenly spread keys) two comparisons without branches pick the
    // span, elsewhere (bunched keys) a binary search over the bucket's spans does.
    int span_at(double t) const;

    // Speeds on both sides of key i and what smoothing made of them.
    KeySpeeds speeds(int i) const;

    // Replaces key i (time, place, smooth flag) and re-solves only the spans beside it (and the
    // smoothing at their other ends). Precondition: the result passes validate_keys; i = 0 keeps
    // time 0. Changing the last key's time (the duration) also renormalizes every span start.
    void update_key(int i, const ResolvedKey& key);
    // Replaces span i's profile (precondition: validate() ok); re-solves that span.
    void update_span(int i, const TimingFunction& profile);

    // Equal keys, spans and derived tables (an incremental update equals a rebuild, bitwise).
    bool operator==(const KeyedTiming&) const = default;

private:
    // What evaluate() reads of span i, 32 bytes: one aligned record, so that the span is one
    // cache line away from the bucket index, whose starts it compares (random times over 10 000
    // spans miss the core's caches: every dependent miss counts). The kind is apart, in
    // m_kinds, and the profiles too (a TimingFunction holds every profile's parameters).
    struct alignas(32) Span {
        double start = 0.0;     // normalized time of its first key
        double inv_width = 1.0; // 1 / normalized width
        double p0 = 0.0;        // place of its first key; p0 + delta of the next record
        double delta = 0.0;     // p1 - p0; the place of its last key is the next record's p0
        bool operator==(const Span&) const = default;
    };
    std::vector<ResolvedKey> m_keys;
    std::vector<TimingFunction> m_given;
    // Span records 0 .. n - 1, then two sentinels with start = +infinity (so span_at may read two
    // past the last span without a bounds check); the first sentinel's p0 is the last key's place.
    std::vector<Span> m_spans;
    std::vector<ProfileKind> m_kinds;       // the profiles without parameters need no more
    std::vector<TimingFunction> m_profiles; // as evaluated (smoothed)
    // The cubic-bezier spans as evaluate() reads them: a solver per distinct time handles (the
    // smoothing leaves those) and each span's y1, y2 as m_profiles holds them (smoothed).
    CubicBezierSolverSet m_bezier;
    // The bucket index of span_at: n = span_count() buckets, b = bucket_of(t) (floor(t n), the
    // last bucket taking t = 1). m_bucket[b] is the last span whose start lies in an earlier
    // bucket (0 for b = 0), so the span holding any t of bucket b is in
    // m_bucket[b] .. m_bucket[b + 1]; size n + 1. Defined by bucket_of itself rather than by the
    // bucket's bounds b / n, so the rounding of t n needs no widening.
    std::vector<int> m_bucket;
    double m_bucket_count = 1.0; // n as a double, for bucket_of
    std::vector<KeyContinuity> m_continuity;

    int bucket_of(double t) const; // precondition: 0 <= t <= 1
    int find_span(double t) const; // span_at of a clamped t, inline in evaluate (in the .cpp only)
    int search(double t, int lo, int hi) const; // the span holding t among spans lo..hi
    void index_buckets(int first, int last);    // m_bucket[first .. last] (clamped to 0 .. n)

    void place_span(int i); // times and places of span i from the keys, profile as given
    void smooth_key(int i); // adjusts the handles beside key i when it is smooth
    void renormalize();     // every span's start and width after the duration changed
};

// The keyed timing at normalized t (KeyedTiming::evaluate), for the callers that plot a profile.
inline TimingSample evaluate(const KeyedTiming& timing, double t) {
    return timing.evaluate(t);
}

} // namespace mp
