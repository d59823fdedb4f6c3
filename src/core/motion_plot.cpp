// The plot series (the paper's fig. 9: velocity-time graphs for motion along the curve).
#include "motion_plot.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace mp {

namespace {

// i / n with the last one exactly 1.
double sample_time(int i, int n) {
    return i == n ? 1.0 : static_cast<double>(i) / n;
}

} // namespace

std::vector<glm::dvec2> profile_velocity_series(const TimingFunction& timing, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
        const double t = sample_time(i, n);
        out.emplace_back(t, evaluate(timing, t).v);
    }
    return out;
}

std::vector<glm::dvec2> profile_distance_series(const TimingFunction& timing, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
        const double t = sample_time(i, n);
        out.emplace_back(t, evaluate(timing, t).s);
    }
    return out;
}

std::vector<glm::dvec2> measured_velocity_series(const Motion& motion, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n));
    const double length = motion.length();
    glm::dvec2 previous = motion.at(0.0).position;
    double previous_t = 0.0;
    for (int i = 1; i <= n; ++i) {
        const double t = sample_time(i, n);
        const glm::dvec2 p = motion.at(t).position;
        const double dt = t - previous_t;
        // A zero-length path does not move: v = 0, not 0/0. std::hypot, not glm::length: the
        // squares of a tiny step underflow (at scale 1e-200 the chord would read 0).
        const glm::dvec2 d = p - previous;
        const double v = length > 0.0 ? std::hypot(d.x, d.y) / length / dt : 0.0;
        out.emplace_back(0.5 * (previous_t + t), std::isfinite(v) ? v : 0.0);
        previous = p;
        previous_t = t;
    }
    return out;
}

double max_velocity_deviation(const Motion& motion, int n) {
    double worst = 0.0;
    for (const glm::dvec2& m : measured_velocity_series(motion, n))
        worst = std::max(worst, std::fabs(m.y - evaluate(motion.timing(), m.x).v));
    return worst;
}

} // namespace mp
