// The plot series (the paper's fig. 9: velocity-time graphs for motion along the curve).
#include "motion_plot.hpp"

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

namespace {

// Both measured series in one pass over the positions: the ball at t_i = i / n sits at the curve
// parameter p_i the lookup chose; the distance it has really travelled along the path is the
// exact arc length D(p_i) (quadrature on the segments, Motion::exact_distance_at), which does not
// trust the lookup being checked. A chord |P(p_i) - P(p_i-1)| would cut every corner of a linear
// path and every wiggle shorter than a sample step, and read a speed dip the ball does not have.
// Either output may be null.
void measure(const Motion& motion, int n, std::vector<glm::dvec2>* velocity,
             std::vector<glm::dvec2>* distance) {
    assert(n >= 1 && "a series needs at least one interval");
    const auto size = static_cast<std::size_t>(n);
    if (velocity != nullptr) {
        velocity->clear();
        velocity->reserve(size);
    }
    if (distance != nullptr) {
        distance->clear();
        distance->reserve(size + 1);
        distance->push_back({0.0, 0.0});
    }
    // Normalized by the exact length, so that the real path is 1 whatever the lookup's length.
    const double length = motion.exact_length();
    // A zero-length path does not move: v = 0, not 0/0. So does a path the lookup takes for one
    // (a table whose chords all vanish on a loop): the ball stays on the start point and only
    // its parameter is pinned to the end at t = 1.
    const double inv_length = length > 0.0 && motion.length() > 0.0 ? 1.0 / length : 0.0;
    double previous = motion.exact_distance_at(motion.at(0.0).param);
    double previous_t = 0.0;
    for (int i = 1; i <= n; ++i) {
        const double t = sample_time(i, n);
        const double travelled = motion.exact_distance_at(motion.at(t).param);
        if (velocity != nullptr) {
            const double v = (travelled - previous) * inv_length / (t - previous_t);
            velocity->emplace_back(0.5 * (previous_t + t), std::isfinite(v) ? v : 0.0);
        }
        if (distance != nullptr) distance->push_back({t, travelled * inv_length});
        previous = travelled;
        previous_t = t;
    }
}

} // namespace

std::vector<glm::dvec2> measured_velocity_series(const Motion& motion, int n) {
    std::vector<glm::dvec2> out;
    measure(motion, n, &out, nullptr);
    return out;
}

double max_velocity_deviation(const Motion& motion, int n) {
    return max_velocity_deviation(measured_velocity_series(motion, n), motion.timing());
}

double max_velocity_deviation(const std::vector<glm::dvec2>& measured, const KeyedTiming& timing) {
    // Sample i is the mean speed over [t_i, t_i+1] = [i / n, (i + 1) / n]: it is compared with
    // the profile's mean over the same interval, (s(t_i+1) - s(t_i)) / dt, so that the midpoint
    // rule's O(dt^2) (about 1e-5 for a sine at n = 240) does not hide the lookup's own error.
    const int n = static_cast<int>(measured.size());
    double worst = 0.0;
    double s0 = evaluate(timing, 0.0).s;
    for (int i = 0; i < n; ++i) {
        const double t0 = sample_time(i, n);
        const double t1 = sample_time(i + 1, n);
        const double s1 = evaluate(timing, t1).s;
        const double mean = (s1 - s0) / (t1 - t0);
        worst = std::max(worst, std::fabs(measured[static_cast<std::size_t>(i)].y - mean));
        s0 = s1;
    }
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
    measure(motion, n, &s.measured_velocity, &s.measured_distance);
    const double length = motion.length();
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
