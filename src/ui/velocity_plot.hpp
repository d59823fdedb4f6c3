// The velocity-time and distance-time plots beside the canvas (the paper's fig. 9), drawn with
// ImGui draw lists: the profile's v(t) over the whole motion, the speed the ball really has on
// screen drawn over it (so an arc-length table's error is visible), a cursor at the current time,
// and s(t) below. The series are core's PlotSeries (the same the headless renderer draws), built by
// the model (editor_model.hpp) when the motion changes, not every frame.
#pragma once

#include "core/motion.hpp"
#include "core/motion_plot.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace mp {

// What moves every frame.
struct PlotCursor {
    bool valid = false;
    double t = 0.0; // normalized time of the ball
    double v = 0.0; // profile velocity at t
    double s = 0.0; // profile distance at t
};

// Both plots stacked in a region of `size` (logical pixels) at the cursor position of the current
// window. `live_v` are (t, v) samples measured from the positions the ball was actually drawn at
// in the frames shown so far (drawn as dots). `duration` labels the time axis in seconds.
void draw_motion_plots(const PlotSeries& data, const PlotCursor& cursor,
                       const std::vector<glm::dvec2>& live_v, double duration, float width,
                       float height);

// A "nice" tick step (1, 2, 2.5 or 5 times a power of ten) giving about `target` ticks over
// `range`. Exposed for tests.
double nice_tick_step(double range, int target);

} // namespace mp
