// Playback of the motion: play, pause, rewind, loop / ping-pong / once, speed.
//
// Motion time is derived from the wall clock, never accumulated per frame:
//   time = anchor_time + (now - anchor_wall) * speed   while playing,
// re-anchored whenever play state or speed changes. So a long session stays exact, and
// Motion::at_time() maps it onto the path (modulo the duration for loop and ping-pong).
#pragma once

#include "core/motion.hpp"

namespace mp {

class Playback {
public:
    static constexpr double min_speed = 0.05;
    static constexpr double max_speed = 8.0;

    // `now`: seconds on a monotonic clock (glfwGetTime in the editor, anything in tests).
    void play(double now);
    void pause(double now);
    void toggle(double now);
    // Back to t = 0; keeps playing if it was.
    void rewind(double now);
    // Pauses with the motion at `seconds` (the timeline's scrubbing and frame steps); non-finite
    // values are ignored.
    void pause_at(double seconds, double now);
    // Speed is clamped to [min_speed, max_speed]; non-finite values are ignored. Returns the value
    // kept.
    double set_speed(double speed, double now);
    void set_mode(Motion::Playback mode) { m_mode = mode; }
    // "On ones / twos / threes": 1, 2 or 3 shows (and plays) only every step-th output frame
    // (shown_seconds); 0, the default, shows the motion at the clock's exact time. Values outside
    // [0, max_frame_step] are clamped.
    static constexpr int max_frame_step = 3;
    void set_frame_step(int step);
    int frame_step() const { return m_frame_step; }

    bool playing() const { return m_playing; }
    double speed() const { return m_speed; }
    Motion::Playback mode() const { return m_mode; }

    // Motion time in seconds at `now` (>= 0; unbounded for loop and ping-pong).
    double time(double now) const;
    // Call once per frame: in `once` mode playback stops at the end of a motion of `duration`
    // seconds (the ball rests on the last point; pressing play again starts over).
    void update(double now, double duration);
    // The motion time shown for the clock at `now` on a motion of `duration` seconds at `fps`:
    // wrapped as Motion::at_time wraps it (loop, ping-pong; once clamps), then, when a frame step
    // is set, the time of frame_on_step(...) (core/frame_spacing.hpp), i.e. frame_time(k step).
    double shown_seconds(double now, double duration, double fps) const;

private:
    bool m_playing = false;
    double m_speed = 1.0;
    Motion::Playback m_mode = Motion::Playback::loop;
    double m_anchor_time = 0.0;
    double m_anchor_wall = 0.0;
    bool m_at_end = false;
    int m_frame_step = 0;
};

} // namespace mp
