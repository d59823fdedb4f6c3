// Series for the velocity-time and distance-time plots (the paper's fig. 9), shared by the
// editor's ImGui plot and the headless renderer's --plot so both show the same numbers.
#pragma once

#include "motion.hpp"
#include "timing.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace mp {

// (t, v(t)) of the profile at t = i / n, i = 0..n. n >= 1. Where v is infinite (a vertical profile
// end) the mean speed over the adjacent interval is given, so the series stays finite.
std::vector<glm::dvec2> profile_velocity_series(const TimingFunction& timing, int n);
// (t, s(t)) of the profile at t = i / n, i = 0..n. n >= 1.
std::vector<glm::dvec2> profile_distance_series(const TimingFunction& timing, int n);
// The same for the whole keyed motion: t normalized over the motion, s the place, v = ds/dt.
std::vector<glm::dvec2> profile_velocity_series(const KeyedTiming& timing, int n);
std::vector<glm::dvec2> profile_distance_series(const KeyedTiming& timing, int n);

// The speed the ball really has: from the motion's positions at t = i / n it takes the chord
// |P(t_{i+1}) - P(t_i)| / (L (t_{i+1} - t_i)) and reports it at the midpoint (t_i + t_{i+1}) / 2,
// i = 0..n-1, normalized by the path length L so it is directly comparable with v(t).
// With the exact arc length it lies on v(t) (up to the chord's O(dt^2) shortfall on curved
// parts); with a coarse table it shows the table's error. A zero-length path gives v = 0.
std::vector<glm::dvec2> measured_velocity_series(const Motion& motion, int n);

// Largest |v_measured - v_profile| over the series above (profile evaluated at the midpoints).
double max_velocity_deviation(const Motion& motion, int n);

} // namespace mp
