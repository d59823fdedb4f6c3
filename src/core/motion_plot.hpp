// Series for the velocity-time and distance-time plots (the paper's fig. 9), shared by the
// editor's ImGui plot and the headless renderer's --plot so both show the same numbers: one
// PlotSeries type, built here, drawn by both.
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

// Which quantity of the keyed timing a windowed series samples.
enum class PlotQuantity {
    distance,     // s(t), the place
    velocity,     // v = ds/dt (normalized time)
    acceleration, // a = dv/dt, the profiles' closed forms (eq. 3, 5/8/10, 13-17 differentiated)
};
// (t, quantity) of the keyed timing over the window [t0, t1] of normalized time (clamped to
// [0, 1]): n + 1 evenly spaced samples, and at every key inside the window both one-sided values
// (the sample a rounding before the key's time and the one at it), so a jump of v or a at a key is
// drawn as a vertical step, not a slope. Non-finite values (a vertical profile end) are left out.
// n >= 1. For the zoomed graphs: cost n + 2 (keys in the window) evaluations.
std::vector<glm::dvec2> profile_series(const KeyedTiming& timing, PlotQuantity quantity, double t0,
                                       double t1, int n);

// The speed the ball really has: the ball at t_i = i / n sits at the curve parameter p_i the
// arc-length lookup chose; the distance it really travelled, D(p_i), is the exact arc length
// from the start to p_i (Motion::exact_distance_at: quadrature on the segments, independent of
// the lookup being checked). Sample i = 0..n-1 is (D(p_i+1) - D(p_i)) / (L (t_i+1 - t_i)) at the
// midpoint (t_i + t_i+1) / 2, normalized by the exact length L: the ball's mean speed over the
// interval, true at corners and on wiggles finer than the sampling (chords cut them). With the
// exact method it equals the profile's mean speed (s(t_i+1) - s(t_i)) / dt to about 1e-13; with a
// coarse table it shows the table's error. A zero-length path gives v = 0.
std::vector<glm::dvec2> measured_velocity_series(const Motion& motion, int n);

// Largest |v_measured - profile's mean speed| over the intervals of the series above: sample i
// is compared with (s(t_i+1) - s(t_i)) / dt on [t_i, t_i+1] = [i / n, (i + 1) / n], the same
// quantity, so that only the lookup's error remains (not the midpoint rule's O(dt^2)).
double max_velocity_deviation(const Motion& motion, int n);
// The same from a measured series already computed (n = measured.size(); n + 1 profile
// evaluations, no motion evaluations).
double max_velocity_deviation(const std::vector<glm::dvec2>& measured, const KeyedTiming& timing);

// Everything the plots show that does not depend on the current t: computed once per motion.
struct PlotSeries {
    KeyedTiming timing;                        // for the value under the cursor
    std::vector<glm::dvec2> profile_velocity;  // (t, v(t)), profile_velocity_series
    std::vector<glm::dvec2> profile_distance;  // (t, s(t)), profile_distance_series
    std::vector<glm::dvec2> measured_velocity; // measured_velocity_series
    // (t_i, D(p_i) / L): how far along the path the ball really got, the exact arc length at
    // the parameter the lookup chose (as measured_velocity). 0 on a zero-length path.
    std::vector<glm::dvec2> measured_distance;
    double v_max = 1.0;         // largest v in either velocity series (>= 1, the mean speed)
    double max_deviation = 0.0; // max |measured - profile mean| velocity (max_velocity_deviation)
    double length = 0.0;        // path length L in scene units

    // n intervals per series (clamped to >= 1). Cost: n + 1 Motion::at and as many exact
    // distances (one 8-point quadrature each; one pass gives both measured series) plus
    // 3 (n + 1) profile evaluations.
    static PlotSeries compute(const Motion& motion, int n = 240);
    bool operator==(const PlotSeries&) const = default;
};

// Recomputes `series` for `motion`, keeping the profile series when `timing_changed` is false and
// they already have n intervals (they depend on the timing function alone, not on the curve).
// Equal, bitwise, to PlotSeries::compute(motion, n).
void refresh_plot_series(PlotSeries& series, const Motion& motion, bool timing_changed,
                         int n = 240);

} // namespace mp
