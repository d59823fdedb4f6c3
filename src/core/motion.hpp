// The motion (eq. 1 and the five steps of "Controlling Motion"): a curve, its arc length and the
// keyed timing (keys with a profile per span, keyed_timing.hpp), tied together. Built from a
// Scene; rebuilt when the scene changes, or updated in part after one point, key or span changed.
#pragma once

#include "arc_length.hpp"
#include "curve.hpp"
#include "keyed_timing.hpp"
#include "scene.hpp"

#include <vector>

#include <glm/vec2.hpp>

namespace mp {

struct MotionSample {
    double t = 0.0;        // normalized time over the whole motion
    double s = 0.0;        // normalized distance s(t): the place, a fraction of the path length
    CurveParam param;      // where on the curve: L_arc(param) = s * L (step 2)
    glm::dvec2 position{}; // P(param) (step 3)
    double v = 0.0;        // ds/dt, normalized (multiply by L / duration for units per second)
};

class Motion {
public:
    Motion() = default;
    // Precondition: validate(scene) is ok (asserted in debug builds).
    explicit Motion(const Scene& scene);

    // After control point `point_index` (or its tangent) moved and nothing else changed: rebuilds
    // only the segments that point touches (segments_touched_by_point), so dragging one point of
    // a long curve costs O(1) quadrature instead of a full rebuild. Precondition: `scene` is the
    // scene this motion was built from with that one point changed, and validate(scene) is ok.
    // Keys on control points follow the path (their fractions are resolved again, O(keys)).
    void update_point(const Scene& scene, int point_index);
    // The same for a run of segments (a typed edit that moved several neighbouring points).
    // Precondition as above, with only segments in `range` changed; an empty range does nothing.
    void update_segments(const Scene& scene, SegmentRange range);
    // After only the motion's timing changed (keys, spans, fps; same curve, same arc-length
    // options): the curve and its arc length are kept, the keyed timing is rebuilt (O(keys)).
    void update_timing(const Scene& scene);
    // After key `key_index` (time, place or smooth flag) changed and nothing else: re-solves the
    // spans beside it only (KeyedTiming::update_key). Precondition as for update_point.
    void update_key(const Scene& scene, int key_index);
    // After span `span_index`'s profile changed and nothing else.
    void update_span(const Scene& scene, int span_index);

    const Curve& curve() const { return m_curve; }
    const ArcLengthTable& arc_length() const { return m_arc_length; }
    const KeyedTiming& timing() const { return m_timing; }
    double duration() const { return m_timing.duration(); }
    double length() const { return m_arc_length.total_length(); }
    double fps() const { return m_fps; }

    // Distance from the start to `p` along the curve by the exact method (Gauss-Legendre
    // quadrature on the segments), whatever method the lookup uses: the check of where the
    // lookup put the ball, independent of it. With the exact method this is
    // arc_length().distance_at_param; with the table a second, exact table is kept for it (built
    // and updated with the lookup's, O(segments) quadrature more per build).
    double exact_distance_at(CurveParam p) const;
    // The path length by the exact method (length() is the lookup's: the table's is short).
    double exact_length() const;

    // t in [0, 1] (clamped; NaN counts as 0). at(0) is the first point and at(1) the curve's last
    // point, bitwise (s = 1 is pinned to segment n - 1, u = 1, whatever the arc-length method).
    // Degenerate curves are defined: with no segment (0 or 1 points, a Bezier short of 4) the
    // ball stays on the first point ((0, 0) with none); a zero-length path keeps it on that point.
    // Cost: one keyed-timing evaluation (a binary search and one span) and one arc-length lookup.
    MotionSample at(double t) const;
    // Frame n of the motion at fps (n / fps seconds, clamped to the motion): at(n / fps / d).
    MotionSample at_frame(long n, double fps) const;
    // Playback time in seconds -> sample; loops (time modulo duration) or ping-pongs when asked.
    // Derives t from the elapsed time, never accumulates, so 10^7 frames stay on the path.
    // once: clamped to [0, duration]; loop: the seam (whole periods) shows t = 0; ping_pong:
    // forward over [0, d], back over (d, 2d]. Negative times wrap (once: clamp). -inf and NaN are
    // taken as 0 s, +inf as one duration (the end for once and ping_pong, the seam for loop).
    enum class Playback { once, loop, ping_pong };
    MotionSample at_time(double seconds, Playback mode) const;

private:
    // The exact-method table: m_arc_length when it is exact, else m_exact_reference.
    const ArcLengthTable& exact_table() const;

    Curve m_curve;
    ArcLengthTable m_arc_length;
    // Exact reference for exact_distance_at when m_arc_length is not exact; empty otherwise.
    ArcLengthTable m_exact_reference;
    KeyedTiming m_timing;
    double m_fps = default_fps;
};

// The keys of `spec` with their places as fractions of the path length: a fraction key as it is,
// a point key at the arc length of its control point divided by the length (0 on a zero-length
// path; a point beyond the last complete segment is at the end).
std::vector<ResolvedKey> resolve_keys(const MotionSpec& spec, const CurveSpec& curve,
                                      const ArcLengthTable& arc_length);
// The place of one key (as above).
double resolve_place(const KeyPlace& place, const CurveSpec& curve,
                     const ArcLengthTable& arc_length);

// Motion time in [0, duration] of the clock time `seconds` in `mode`: the map Motion::at_time
// applies before its one division (once: clamped; loop: modulo; ping-pong: forward then back;
// non-finite as at_time takes them). 0 when duration <= 0. The editor's playback shows the same
// time (ui/playback.hpp).
double wrapped_time(double seconds, double duration, Motion::Playback mode);

// The paper's loop (steps 1-5) with a fixed step dt (normalized): t = 0, dt, 2 dt, ... and the
// last sample exactly at t = 1 even when 1 / dt is not an integer (the paper's ball stopped short).
// Sample i is at t = i / steps.
class MotionStepper {
public:
    MotionStepper(const Motion& motion, int steps);
    bool done() const { return m_index > m_steps; }
    MotionSample next(); // precondition: !done()

private:
    const Motion* m_motion;
    int m_steps;
    int m_index = 0;
};

} // namespace mp
