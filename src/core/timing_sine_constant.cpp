// Ease with constant speed, section 1.1.2 (eq. 4-12): a quarter sine wave accelerating over
// [0, k1], constant speed over [k1, k2], a quarter sine wave decelerating over [k2, 1].
#include "format_number.hpp"
#include "timing.hpp"
#include "timing_trig.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace mp {

namespace {

constexpr double pi = std::numbers::pi;

// eq. 11: the distance the un-normalized eq. 4/7/9 travel, k1/(pi/2) + (k2 - k1) + (1-k2)/(pi/2).
// >= 2/pi for every valid k1, k2, so dividing by it is always safe.
double total_distance(double k1, double k2) {
    return 2.0 / pi * k1 + (k2 - k1) + 2.0 / pi * (1.0 - k2);
}

// (pi/2) / section / d: the normalized acceleration at the outer end of a sine section of that
// length (d/dt of eq. 5 or eq. 10, over eq. 12's d). For a subnormal k1 (5e-324) the true value,
// about 3e323, is beyond the double range; it is reported as the largest finite double instead of
// infinity, so every sample field stays a number.
double peak_acceleration(double section, double inv_d) {
    const double max = std::numeric_limits<double>::max();
    const double numerator = 0.5 * pi * inv_d; // <= pi^2 / 4: d >= 2 / pi
    return section * max >= numerator ? numerator / section : max;
}

Status check_unit(double value, const char* name) {
    if (!std::isfinite(value))
        return Error{"", name, "must be a finite number, got " + format_number(value)};
    if (value < 0.0 || value > 1.0)
        return Error{"", name, "must be between 0 and 1, got " + format_number(value)};
    return Status::ok();
}

} // namespace

Status validate(const SineConstantProfile& p) {
    if (Status s = check_unit(p.k1, "k1"); !s) return s;
    if (Status s = check_unit(p.k2, "k2"); !s) return s;
    if (p.k1 > p.k2)
        return Error{"", "k1",
                     "must be <= k2 (" + format_number(p.k2) + "), got " + format_number(p.k1) +
                         "; valid k1 is in [0, " + format_number(p.k2) + "]"};
    return Status::ok();
}

TimingSample evaluate(const SineConstantProfile& p, double t) {
    const double k1 = p.k1;
    const double k2 = p.k2;
    t = clamp_unit(t);
    const double d = total_distance(k1, k2); // eq. 12 divides every section by it
    const double inv_d = 1.0 / d;

    // The branches are chosen so that no division has a zero denominator: t < k1 implies k1 > 0,
    // t > k2 implies k2 < 1. k1 = 0 or k2 = 1 therefore simply have no A or C section, which is
    // the limit of eq. 4-10 as the section shrinks (its s range k1 / (pi/2) goes to 0).
    if (t < k1) {
        // Section A. With x = (pi/2) t / k1, eq. 4 is (k1 / (pi/2)) (1 - cos x) because
        // sin(x - pi/2) = -cos x; eq. 5 is cos(x - pi/2) = sin x. Written with the half angle
        // (1 - cos x = 2 sin^2(x/2), sin x = 2 sin(x/2) cos(x/2)) so that s keeps its relative
        // accuracy at small t instead of cancelling.
        // t / k1 first: it is in [0, 1) even for a subnormal k1, where 0.25 pi t would round.
        const double half = 0.25 * pi * (t / k1);
        const auto [h, c] = detail::quarter_sincos(half);
        return {4.0 / pi * k1 * h * h * inv_d,                       // eq. 4 / eq. 12
                2.0 * h * c * inv_d,                                 // eq. 5 / eq. 12
                peak_acceleration(k1, inv_d) * (1.0 - 2.0 * h * h)}; // d/dt of eq. 5
    }
    if (t <= k2) {
        // Section B, eq. 7 (s = t + k1/(pi/2) - k1) and eq. 8 (v = 1). With k2 = 1 this section
        // ends the motion, so its end is pinned to exactly 1 and rounding may not pass it.
        const double s = t >= 1.0 ? 1.0 : std::fmin((t - k1 + 2.0 / pi * k1) * inv_d, 1.0);
        return {s, inv_d, 0.0};
    }
    // Section C, eq. 9-10, measured back from the end so that s(1) = 1 exactly: with
    // y = (pi/2) (1 - t) / (1 - k2), the eq. 9 distance still to go is ((1-k2)/(pi/2)) (1 - cos y)
    // and eq. 10 is cos((pi/2)(t - k2)/(1 - k2)) = sin y.
    const double rest = 1.0 - k2;
    const double half = 0.25 * pi * ((1.0 - t) / rest);
    const auto [h, c] = detail::quarter_sincos(half);
    return {1.0 - 4.0 / pi * rest * h * h * inv_d,                  // eq. 9 / eq. 12
            2.0 * h * c * inv_d,                                    // eq. 10 / eq. 12
            -peak_acceleration(rest, inv_d) * (1.0 - 2.0 * h * h)}; // d/dt of eq. 10
}

} // namespace mp
