// The motion of section 1.3, "Controlling Motion": at time t the ball is at P(u) with
// L_arc(u) = s(t) L (steps 2-3); the stepper is the loop of steps 1, 4 and 5 with eq. 1's fixed Δt.
#include "motion.hpp"

#include <cassert>
#include <cmath>

namespace mp {

Motion::Motion(const Scene& scene)
    : m_curve(scene.curve), m_arc_length(m_curve, scene.motion.arc_length),
      m_timing(scene.motion.timing), m_duration(scene.motion.duration) {
    assert(validate(scene).is_ok() && "Motion built from a scene that does not validate");
}

void Motion::update_point(const Scene& scene, int point_index) {
    assert(segment_count(scene.curve) == m_curve.segment_count() &&
           "Motion::update_point after a change of segment count");
    update_segments(scene, segments_touched_by_point(scene.curve, point_index));
}

void Motion::update_segments(const Scene& scene, SegmentRange range) {
    assert(segment_count(scene.curve) == m_curve.segment_count() &&
           "Motion::update_segments after a change of segment count");
    if (range.empty()) return;
    m_curve.update_segments(scene.curve, range);
    m_arc_length.update_segments(m_curve, range);
}

void Motion::update_timing(const MotionSpec& motion) {
    assert(motion.arc_length == m_arc_length.options() &&
           "Motion::update_timing after a change of arc-length options");
    m_timing = motion.timing;
    m_duration = motion.duration;
}

MotionSample Motion::at(double t) const {
    MotionSample m;
    m.t = clamp_unit(t);
    const TimingSample timing = evaluate(m_timing, m.t); // s(t), the distance-time function
    m.s = timing.s;
    m.v = timing.v;
    const int n = m_curve.segment_count();
    // Step 2: the parameter at distance s L. s = 1 is pinned to the curve's end (rather than
    // left to the lookup of s L = L) so that the arrival is exact even on a zero-length path.
    if (n > 0 && m.s >= 1.0)
        m.param = {n - 1, 1.0};
    else
        m.param = m_arc_length.param_at_distance(m.s * length());
    m.position = m_curve.position(m.param); // step 3 (the first point when there is no segment)
    return m;
}

MotionSample Motion::at_time(double seconds, Playback mode) const {
    // t comes from the elapsed time each frame, never from a sum of frame steps, so rounding
    // cannot accumulate: fmod is exact, and the one division rounds once.
    const double d = m_duration;
    if (!std::isfinite(seconds)) seconds = seconds > 0 ? d : 0.0; // +inf: the end; -inf/NaN: start
    switch (mode) {
    case Playback::once:
        return at(seconds / d);
    case Playback::loop: {
        double phase = std::fmod(seconds, d);
        if (phase < 0.0) phase += d;
        return at(phase / d);
    }
    case Playback::ping_pong: {
        double phase = std::fmod(seconds, 2.0 * d);
        if (phase < 0.0) phase += 2.0 * d;
        // Forward over [0, d], back over (d, 2d): the turn is on the last point.
        return at(phase <= d ? phase / d : (2.0 * d - phase) / d);
    }
    }
    return at(0.0);
}

MotionStepper::MotionStepper(const Motion& motion, int steps) : m_motion(&motion), m_steps(steps) {
    assert(steps >= 1 && "MotionStepper needs at least one step");
}

MotionSample MotionStepper::next() {
    assert(!done() && "MotionStepper::next() after the last sample");
    // Steps 4-5 with Δt = 1 / steps. t = i / steps rather than a running t += Δt: the sum would
    // drift, and the paper's loop "until t = t_end" then misses t = 1 and stops short.
    const int i = m_index++;
    const double t = i == m_steps ? 1.0 : static_cast<double>(i) / m_steps;
    return m_motion->at(t);
}

} // namespace mp
