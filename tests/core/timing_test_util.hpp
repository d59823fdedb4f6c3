// Shared checks for the timing-function tests: numerical integration and finite differences
// that know nothing of the implementation, only of s, v and a as functions of t.
#pragma once

#include "core/timing.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

namespace mp::test {

using Evaluator = std::function<TimingSample(double)>;

// integral of v over [a, b] by 8-point Gauss-Legendre on `pieces` equal sub-intervals. v is smooth
// inside [a, b] (callers split at the section boundaries), so this is accurate to rounding.
inline double integrate_velocity(const Evaluator& f, double a, double b, int pieces = 64) {
    static constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290,
                                             0.7966664774136267, 0.9602898564975363};
    static constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873,
                                             0.2223810344533745, 0.1012285362903763};
    double total = 0.0;
    const double h = (b - a) / pieces;
    for (int i = 0; i < pieces; ++i) {
        const double mid = a + (i + 0.5) * h;
        for (std::size_t k = 0; k < x.size(); ++k)
            total += w[k] * (f(mid - 0.5 * h * x[k]).v + f(mid + 0.5 * h * x[k]).v);
    }
    return total * 0.5 * h;
}

// integral of v over [0, 1], split at `breaks` (the profile's section boundaries).
inline double area_under_velocity(const Evaluator& f, std::vector<double> breaks) {
    breaks.push_back(0.0);
    breaks.push_back(1.0);
    std::sort(breaks.begin(), breaks.end());
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
        if (breaks[i + 1] > breaks[i]) total += integrate_velocity(f, breaks[i], breaks[i + 1]);
    return total;
}

// Central difference of s (-> v) and of v (-> a) at t, step h.
inline double central_ds(const Evaluator& f, double t, double h) {
    return (f(t + h).s - f(t - h).s) / (2.0 * h);
}
inline double central_dv(const Evaluator& f, double t, double h) {
    return (f(t + h).v - f(t - h).v) / (2.0 * h);
}

// True when t is at least `margin` away from every break (finite differences straddling a corner
// measure the average of two slopes, not the derivative).
inline bool away_from(const std::vector<double>& breaks, double t, double margin) {
    for (double b : breaks)
        if (t > b - margin && t < b + margin) return false;
    return true;
}

} // namespace mp::test
