#include "frame_spacing.hpp"

#include <algorithm>
#include <cmath>

namespace mp {

namespace {

// The step for a run of `frames` frames shown as frames / s + `extra` marks on steps of s: `step`
// (at least 1), raised to a multiple of it when the marks would not fit max_frame_marks.
long step_to_fit(long frames, int step, long extra) {
    long s = std::max(1, step);
    if (frames / s + extra > max_frame_marks) s *= (frames / s) / max_frame_marks + 1;
    return s;
}

// The step as reported (an int; a step that large shows one mark anyway).
int reported_step(long s) {
    return static_cast<int>(std::min<long>(s, 1L << 30));
}

} // namespace

FrameSpacing frame_spacing(const Motion& motion, double fps, int step) {
    FrameSpacing out;
    const double duration = motion.duration();
    const long last = last_frame_of(duration, fps);
    // Frames 0, s, 2 s, ... last: last / s + 1 marks.
    const long s = step_to_fit(last, step, 1);
    out.step = reported_step(s);
    out.marks.reserve(static_cast<std::size_t>(last / s + 1));
    // Path units per second per unit of normalized speed.
    const double scale = duration > 0.0 ? motion.length() / duration : 0.0;
    for (long n = 0; n <= last; n += s) {
        FrameMark m;
        m.frame = n;
        m.seconds = frame_time(n, fps);
        m.sample = motion.at_frame(n, fps);
        m.speed = m.sample.v * scale;
        if (std::isfinite(m.speed)) out.max_speed = std::max(out.max_speed, std::abs(m.speed));
        out.marks.push_back(m);
    }
    // A key belongs to the frame nearest its time; keys and marks are both sorted by time.
    const KeyedTiming& timing = motion.timing();
    std::size_t i = 0;
    for (int k = 0; k < timing.key_count() && !out.marks.empty(); ++k) {
        const double t = timing.key(k).time;
        while (i + 1 < out.marks.size() &&
               std::abs(out.marks[i + 1].seconds - t) <= std::abs(out.marks[i].seconds - t))
            ++i;
        // Only when that frame is shown (on twos a key on an odd frame has no mark of its own).
        if (std::abs(out.marks[i].seconds - t) <= 0.5 / fps) out.marks[i].key = true;
    }
    return out;
}

SpanChart span_chart(const Motion& motion, int span, double fps, int step) {
    SpanChart out;
    out.span = span;
    const KeyedTiming& timing = motion.timing();
    const ResolvedKey& k0 = timing.key(span);
    const ResolvedKey& k1 = timing.key(span + 1);
    out.p0 = k0.place;
    out.p1 = k1.place;
    const double rise = k1.place - k0.place;
    const double d = motion.duration();
    // The in-betweens strictly between the keys' frames: at most frames / s ticks.
    const long frames = last_frame_of(k1.time, fps) - last_frame_of(k0.time, fps);
    const long s = step_to_fit(frames, step, 0);
    out.step = reported_step(s);
    // The first frame on a step after key i's time; frames up to (not at) key i+1's time.
    long n = last_frame_of(k0.time, fps) + 1;
    n = ((n + s - 1) / s) * s;
    out.first_frame = n;
    for (; frame_time(n, fps) < k1.time; n += s) {
        ChartTick tick;
        tick.frame = n;
        tick.t = frame_time(n, fps) / d;
        tick.place = timing.evaluate(tick.t).s;
        tick.local = rise != 0.0 ? (tick.place - k0.place) / rise : 0.0;
        out.ticks.push_back(tick);
    }
    return out;
}

long frame_on_step(double seconds, double fps, int step) {
    const long s = std::max(1, step);
    const long n = last_frame_of(seconds, fps);
    return n - n % s;
}

std::vector<OnionFrame> onion_frames(long current, int count, int step, long last_frame) {
    std::vector<OnionFrame> out;
    const long s = std::max(1, step);
    for (int k = 1; k <= count; ++k) {
        for (const int sign : {-1, 1}) {
            const long f = current + sign * k * s;
            if (f >= 0 && f <= last_frame) out.push_back({f, sign * k});
        }
    }
    return out;
}

} // namespace mp
