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

template <class Timing>
std::vector<glm::dvec2> velocity_series(const Timing& timing, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
        const double t = sample_time(i, n);
        double v = evaluate(timing, t).v;
        // A profile end can be vertical (in-circ at 1, a cubic-bezier with x1 = 0): plot the mean
        // speed over the adjacent interval there instead of an infinity no axis can hold.
        if (!std::isfinite(v)) {
            const double other = i > 0 ? sample_time(i - 1, n) : sample_time(1, n);
            v = (evaluate(timing, t).s - evaluate(timing, other).s) / (t - other);
        }
        out.emplace_back(t, v);
    }
    return out;
}

template <class Timing>
std::vector<glm::dvec2> distance_series(const Timing& timing, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
        const double t = sample_time(i, n);
        out.emplace_back(t, evaluate(timing, t).s);
    }
    return out;
}

} // namespace

std::vector<glm::dvec2> profile_velocity_series(const TimingFunction& timing, int n) {
    return velocity_series(timing, n);
}
std::vector<glm::dvec2> profile_distance_series(const TimingFunction& timing, int n) {
    return distance_series(timing, n);
}
std::vector<glm::dvec2> profile_velocity_series(const KeyedTiming& timing, int n) {
    return velocity_series(timing, n);
}
std::vector<glm::dvec2> profile_distance_series(const KeyedTiming& timing, int n) {
    return distance_series(timing, n);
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
    return max_velocity_deviation(measured_velocity_series(motion, n), motion.timing());
}

double max_velocity_deviation(const std::vector<glm::dvec2>& measured, const KeyedTiming& timing) {
    double worst = 0.0;
    for (const glm::dvec2& m : measured)
        worst = std::max(worst, std::fabs(m.y - evaluate(timing, m.x).v));
    return worst;
}

PlotSeries PlotSeries::compute(const Motion& motion, int n) {
    PlotSeries s;
    refresh_plot_series(s, motion, true, n);
    return s;
}

void refresh_plot_series(PlotSeries& s, const Motion& motion, bool timing_changed, int n) {
    n = std::max(n, 1);
    const std::size_t size = static_cast<std::size_t>(n) + 1;
    if (timing_changed || s.profile_velocity.size() != size || s.profile_distance.size() != size) {
        s.timing = motion.timing();
        s.profile_velocity = profile_velocity_series(motion.timing(), n);
        s.profile_distance = profile_distance_series(motion.timing(), n);
    }
    // One pass over the positions gives both measured series (the chords of
    // measured_velocity_series and their running sum), so each position is computed once.
    s.measured_velocity.clear();
    s.measured_velocity.reserve(size - 1);
    s.measured_distance.clear();
    s.measured_distance.reserve(size);
    const double length = motion.length();
    double travelled = 0.0;
    glm::dvec2 previous = motion.at(0.0).position;
    double previous_t = 0.0;
    s.measured_distance.push_back({0.0, 0.0});
    for (int i = 1; i <= n; ++i) {
        const double t = sample_time(i, n);
        const glm::dvec2 p = motion.at(t).position;
        const double chord = glm::length(p - previous);
        const double v = length > 0.0 ? chord / (length * (t - previous_t)) : 0.0;
        s.measured_velocity.emplace_back(0.5 * (previous_t + t), std::isfinite(v) ? v : 0.0);
        travelled += chord;
        s.measured_distance.push_back({t, length > 0.0 ? travelled / length : 0.0});
        previous = p;
        previous_t = t;
    }
    s.v_max = 1.0;
    for (const auto* series : {&s.profile_velocity, &s.measured_velocity})
        for (const glm::dvec2& p : *series)
            if (std::isfinite(p.y)) s.v_max = std::max(s.v_max, p.y);
    s.max_deviation = max_velocity_deviation(s.measured_velocity, s.timing);
    s.length = length;
}

std::vector<glm::dvec2> profile_series(const KeyedTiming& timing, PlotQuantity quantity, double t0,
                                       double t1, int n) {
    assert(n >= 1 && "a series needs at least one interval");
    t0 = clamp_unit(t0);
    t1 = clamp_unit(t1);
    if (t1 < t0) std::swap(t0, t1);
    auto value = [quantity](const TimingSample& x) {
        return quantity == PlotQuantity::distance   ? x.s
               : quantity == PlotQuantity::velocity ? x.v
                                                    : x.a;
    };
    std::vector<glm::dvec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    auto push = [&](double t) {
        const double y = value(timing.evaluate(t));
        if (std::isfinite(y)) out.emplace_back(t, y);
    };
    const double d = timing.duration();
    int key = 1; // the next inner key to put in, in time order
    for (int i = 0; i <= n; ++i) {
        const double t = i == n ? t1 : t0 + (t1 - t0) * static_cast<double>(i) / n;
        // Keys strictly before t (and inside the window) first: the left limit, then the key.
        for (; key + 1 < timing.key_count(); ++key) {
            const double tk = timing.key(key).time / d;
            if (tk > t) break;
            if (tk <= t0) continue;
            push(std::nextafter(tk, 0.0));
            if (tk < t) push(tk); // a key on a sample time is that sample
        }
        push(t);
    }
    return out;
}

} // namespace mp
