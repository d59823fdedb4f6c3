// The motion of section 1.3, "Controlling Motion": at time t the ball is at P(u) with
// L_arc(u) = s(t) L (steps 2-3); the stepper is the loop of steps 1, 4 and 5 with eq. 1's fixed Δt.
#include "motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace mp {

double resolve_place(const KeyPlace& place, const CurveSpec& curve,
                     const ArcLengthTable& arc_length) {
    if (!place.point) return place.fraction;
    const double length = arc_length.total_length();
    if (!(length > 0.0)) return 0.0;
    // Point p sits at the start of segment p (bezier: anchor p at segment p / 3).
    const int boundary = curve.kind == CurveKind::bezier ? *place.point / 3 : *place.point;
    if (boundary <= 0) return 0.0;
    if (boundary >= arc_length.segment_count()) return 1.0;
    return std::clamp(arc_length.segment_start(boundary) / length, 0.0, 1.0);
}

std::vector<ResolvedKey> resolve_keys(const MotionSpec& spec, const CurveSpec& curve,
                                      const ArcLengthTable& arc_length) {
    std::vector<ResolvedKey> out;
    out.reserve(spec.keys.size());
    for (const Key& k : spec.keys)
        out.push_back({k.time, resolve_place(k.place, curve, arc_length), k.smooth});
    return out;
}

Motion::Motion(const Scene& scene)
    : m_curve(scene.curve), m_arc_length(m_curve, scene.motion.arc_length),
      m_fps(scene.motion.fps) {
    assert(validate(scene).is_ok() && "Motion built from a scene that does not validate");
    if (scene.motion.arc_length.method != ArcLengthMethod::exact)
        m_exact_reference = ArcLengthTable(m_curve, {ArcLengthMethod::exact, 0.05});
    m_timing =
        KeyedTiming(resolve_keys(scene.motion, scene.curve, m_arc_length), scene.motion.spans);
}

void Motion::update_key(const Scene& scene, int key_index) {
    const Key& k = scene.motion.keys[static_cast<std::size_t>(key_index)];
    m_timing.update_key(key_index,
                        {k.time, resolve_place(k.place, scene.curve, m_arc_length), k.smooth});
}

void Motion::update_span(const Scene& scene, int span_index) {
    m_timing.update_span(span_index, scene.motion.spans[static_cast<std::size_t>(span_index)]);
}

MotionSample Motion::at_frame(long n, double fps) const {
    return at_time(frame_time(n, fps), Playback::once);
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
    if (m_arc_length.options().method != ArcLengthMethod::exact)
        m_exact_reference.update_segments(m_curve, range);
    // Every fraction after the moved point shifts with the length: point keys are resolved again.
    const auto& keys = scene.motion.keys;
    if (std::any_of(keys.begin(), keys.end(),
                    [](const Key& k) { return k.place.point.has_value(); }))
        m_timing =
            KeyedTiming(resolve_keys(scene.motion, scene.curve, m_arc_length), scene.motion.spans);
}

void Motion::update_timing(const Scene& scene) {
    assert(scene.motion.arc_length == m_arc_length.options() &&
           "Motion::update_timing after a change of arc-length options");
    m_timing =
        KeyedTiming(resolve_keys(scene.motion, scene.curve, m_arc_length), scene.motion.spans);
    m_fps = scene.motion.fps;
}

const ArcLengthTable& Motion::exact_table() const {
    return m_arc_length.options().method == ArcLengthMethod::exact ? m_arc_length
                                                                   : m_exact_reference;
}

double Motion::exact_distance_at(CurveParam p) const {
    return exact_table().distance_at_param(p);
}

double Motion::exact_length() const {
    return exact_table().total_length();
}

MotionSample Motion::at(double t) const {
    MotionSample m;
    m.t = clamp_unit(t);
    const TimingSample timing = m_timing.evaluate(m.t); // s(t), the distance-time function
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
    const double d = duration();
    return at(wrapped_time(seconds, d, mode) / d);
}

double wrapped_time(double seconds, double duration, Motion::Playback mode) {
    const double d = duration;
    if (!(d > 0.0)) return 0.0;
    if (!std::isfinite(seconds)) seconds = seconds > 0 ? d : 0.0; // +inf: the end; -inf/NaN: start
    switch (mode) {
    case Motion::Playback::once:
        return std::clamp(seconds, 0.0, d);
    case Motion::Playback::loop: {
        double phase = std::fmod(seconds, d);
        if (phase < 0.0) phase += d;
        return phase;
    }
    case Motion::Playback::ping_pong: {
        // Forward over [0, d], back over (d, 2d): the turn is on the last point.
        double phase = std::fmod(seconds, 2.0 * d);
        if (phase < 0.0) phase += 2.0 * d;
        return phase <= d ? phase : 2.0 * d - phase;
    }
    }
    return 0.0;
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
