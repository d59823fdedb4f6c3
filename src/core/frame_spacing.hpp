// Spacing at the real frame rate: where the ball is at every output frame, as an animator's
// "motion path with frame dots" shows it. Frame n is at frame_time(n, fps) = n / fps seconds and
// its sample is Motion::at_frame(n, fps), the evaluator playback uses, so a dot on the canvas is
// exactly where the ball is drawn when playback shows that frame (on ones, twos or threes).
#pragma once

#include "motion.hpp"

#include <vector>

namespace mp {

// One output frame of the motion.
struct FrameMark {
    long frame = 0;       // n: at frame_time(n, fps) seconds
    double seconds = 0.0; // frame_time(n, fps)
    MotionSample sample;  // Motion::at_frame(n, fps), bitwise
    double speed = 0.0;   // path units per second: sample.v * length / duration
    bool key = false;     // a key's time is nearer this frame than any other (keys are marked)
};

// The frames of a motion shown "on `step`s": 0, step, 2 step, ... up to the last frame
// (last_frame_of(duration, fps)). More than max_frame_marks marks would be dots closer than a
// pixel on any screen (and each dot is a quad the canvas pays for, about 1.7 us on llvmpipe), so
// the step is raised to the smallest multiple of `step` that fits.
inline constexpr long max_frame_marks = 5000;
struct FrameSpacing {
    int step = 1; // the step used (the one asked for, or raised to fit max_frame_marks)
    std::vector<FrameMark> marks;
    double max_speed = 0.0; // the largest finite |speed| among the marks (0 when none)
};

// Precondition: fps > 0 (a validated scene's) and step >= 1 (smaller counts as 1).
// Cost: one Motion::at_frame per mark, O(keys) to mark the keys; allocates the marks.
FrameSpacing frame_spacing(const Motion& motion, double fps, int step = 1);

// The frame shown at `seconds` of motion time on `step`s: the last frame at or before it
// (last_frame_of) rounded down to a multiple of step. 0 for seconds <= 0; step < 1 counts as 1.
long frame_on_step(double seconds, double fps, int step);

// The spacing chart of one span (the chart on an animator's key drawing): the span's two keys at
// the ends of a line and a tick per in-between, at its place within the span:
//   local = (s(t_n) - p_i) / (p_{i+1} - p_i),  s the motion's place at frame n (KeyedTiming),
// so 0 is key i's place and 1 key i+1's (0 for every tick of a rest span, p_i = p_{i+1}).
struct ChartTick {
    long frame = 0;
    double t = 0.0;     // normalized motion time of the frame
    double place = 0.0; // s(t): fraction of the path
    double local = 0.0; // place within the span, as above
};
struct SpanChart {
    int span = 0;
    double p0 = 0.0, p1 = 0.0;    // the keys' places
    long first_frame = 0;         // the first in-between's frame
    int step = 1;                 // the step used (raised past max_frame_marks, as frame_spacing)
    std::vector<ChartTick> ticks; // frames on `step`s strictly between the two keys' times
};
// Precondition: 0 <= span < motion.timing().span_count(), fps > 0. Cost: one timing evaluation
// per in-between (at most max_frame_marks).
SpanChart span_chart(const Motion& motion, int span, double fps, int step = 1);

// Onion skin: the frames `count` steps of `step` frames before and after `current`, nearest
// first, inside [0, last_frame]. distance is k (1 .. count) and negative before the current one.
struct OnionFrame {
    long frame = 0;
    int distance = 0;
};
std::vector<OnionFrame> onion_frames(long current, int count, int step, long last_frame);

} // namespace mp
