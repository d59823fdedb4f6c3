// The motion (eq. 1 and the five steps of "Controlling Motion"): a curve, its arc length and a
// timing function, tied together. Built from a Scene; rebuilt when the scene changes.
#pragma once

#include "arc_length.hpp"
#include "curve.hpp"
#include "scene.hpp"

#include <glm/vec2.hpp>

namespace mp {

struct MotionSample {
    double t = 0.0;        // normalized time
    double s = 0.0;        // normalized distance s(t)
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
    void update_point(const Scene& scene, int point_index);
    // The same for a run of segments (a typed edit that moved several neighbouring points).
    // Precondition as above, with only segments in `range` changed; an empty range does nothing.
    void update_segments(const Scene& scene, SegmentRange range);
    // After only the timing function or the duration changed (same curve, same arc-length
    // options): O(1), the curve and its arc length are kept.
    void update_timing(const MotionSpec& motion);

    const Curve& curve() const { return m_curve; }
    const ArcLengthTable& arc_length() const { return m_arc_length; }
    const TimingFunction& timing() const { return m_timing; }
    double duration() const { return m_duration; }
    double length() const { return m_arc_length.total_length(); }

    // t in [0, 1] (clamped; NaN counts as 0). at(0) is the first point and at(1) the curve's last
    // point, bitwise (s = 1 is pinned to segment n - 1, u = 1, whatever the arc-length method).
    // Degenerate curves are defined: with no segment (0 or 1 points, a Bezier short of 4) the
    // ball stays on the first point ((0, 0) with none); a zero-length path keeps it on that point.
    // Cost: one timing evaluation and one arc-length lookup (arc_length.hpp).
    MotionSample at(double t) const;
    // Playback time in seconds -> sample; loops (time modulo duration) or ping-pongs when asked.
    // Derives t from the elapsed time, never accumulates, so 10^7 frames stay on the path.
    // once: clamped to [0, duration]; loop: the seam (whole periods) shows t = 0; ping_pong:
    // forward over [0, d], back over (d, 2d]. Negative times wrap (once: clamp). -inf and NaN are
    // taken as 0 s, +inf as one duration (the end for once and ping_pong, the seam for loop).
    enum class Playback { once, loop, ping_pong };
    MotionSample at_time(double seconds, Playback mode) const;

private:
    Curve m_curve;
    ArcLengthTable m_arc_length;
    TimingFunction m_timing;
    double m_duration = 1.0;
};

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
