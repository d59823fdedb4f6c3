#include "timeline_range.hpp"

#include "key_edits.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

std::string range_text(long in, long out) {
    return "Playback range: frames " + std::to_string(in) + " to " + std::to_string(out);
}

constexpr const char* range_advice = "Play loops within it; I and O set its ends, Alt+X clears it";

} // namespace

StatusMessage PlaybackRange::set_in(const MotionSpec& spec, long frame) {
    const long last = spec.last_frame();
    if (last < 1) return warning_message("No playback range: the motion has only one frame");
    const long in = std::clamp(frame, 0L, last - 1);
    long out = m_out.value_or(last);
    if (out <= in) out = last;
    m_in = in;
    m_out = out;
    return info_message(range_text(in, out), range_advice);
}

StatusMessage PlaybackRange::set_out(const MotionSpec& spec, long frame) {
    const long last = spec.last_frame();
    if (last < 1) return warning_message("No playback range: the motion has only one frame");
    const long out = std::clamp(frame, 1L, last);
    long in = m_in.value_or(0);
    if (in >= out) in = 0;
    m_in = in;
    m_out = out;
    return info_message(range_text(in, out), range_advice);
}

std::optional<StatusMessage> PlaybackRange::drag_to(const MotionSpec& spec, long frame) {
    if (!m_drag || !active()) return std::nullopt;
    // A handle stops one frame short of the other rather than pushing it.
    if (*m_drag == End::in) return set_in(spec, std::min(frame, *m_out - 1));
    return set_out(spec, std::max(frame, *m_in + 1));
}

void PlaybackRange::clear() {
    m_in.reset();
    m_out.reset();
}

void PlaybackRange::keep_valid(const MotionSpec& spec) {
    if (!active()) return;
    const long last = spec.last_frame();
    m_out = std::min(*m_out, last);
    if (*m_in >= *m_out) clear();
}

void PlaybackRange::keep_playing_within(Playback& playback, double now,
                                        const MotionSpec& spec) const {
    if (!active() || !playback.playing()) return;
    const double in = frame_time(*m_in, spec.fps);
    const double out = std::min(frame_time(*m_out, spec.fps), spec.duration());
    const double t = playback.time(now);
    if (t >= in && t <= out) return;
    if (playback.mode() == Motion::Playback::once && t > out) {
        playback.pause_at(out, now);
        return;
    }
    const double length = out - in;
    const double into = t < in ? 0.0 : std::fmod(t - in, length);
    playback.pause_at(in + into, now);
    playback.play(now);
}

} // namespace mp
