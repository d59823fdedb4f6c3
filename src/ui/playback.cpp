#include "playback.hpp"

#include "core/frame_spacing.hpp"

#include <algorithm>
#include <cmath>

namespace mp {

double Playback::time(double now) const {
    if (!m_playing) return m_anchor_time;
    return m_anchor_time + std::max(0.0, now - m_anchor_wall) * m_speed;
}

void Playback::play(double now) {
    if (m_playing) return;
    if (m_at_end) m_anchor_time = 0.0; // play after the end of a `once` run starts over
    m_at_end = false;
    m_anchor_wall = now;
    m_playing = true;
}

void Playback::pause(double now) {
    if (!m_playing) return;
    m_anchor_time = time(now);
    m_playing = false;
}

void Playback::toggle(double now) {
    if (m_playing)
        pause(now);
    else
        play(now);
}

void Playback::rewind(double now) {
    m_anchor_time = 0.0;
    m_anchor_wall = now;
    m_at_end = false;
}

void Playback::pause_at(double seconds, double now) {
    if (!std::isfinite(seconds)) return;
    m_playing = false;
    m_anchor_time = std::max(0.0, seconds);
    m_anchor_wall = now;
    m_at_end = false;
}

double Playback::set_speed(double speed, double now) {
    if (!std::isfinite(speed)) return m_speed;
    m_anchor_time = time(now);
    m_anchor_wall = now;
    m_speed = std::clamp(speed, min_speed, max_speed);
    return m_speed;
}

void Playback::update(double now, double duration) {
    if (m_mode != Motion::Playback::once || !m_playing) return;
    if (time(now) >= duration) {
        m_playing = false;
        m_anchor_time = duration;
        m_at_end = true;
    }
}

void Playback::set_frame_step(int step) {
    m_frame_step = std::clamp(step, 0, max_frame_step);
}

double Playback::shown_seconds(double now, double duration, double fps) const {
    const double seconds = wrapped_time(time(now), duration, m_mode);
    if (m_frame_step == 0) return seconds;
    return frame_time(frame_on_step(seconds, fps, m_frame_step), fps);
}

} // namespace mp
