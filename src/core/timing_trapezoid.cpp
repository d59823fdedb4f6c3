// Trapezoidal velocity, section 1.2 (eq. 13-17 and the three distance formulas after them):
// v rises linearly to its peak over [0, t1], stays there until t2, falls linearly to 0 at t = 1.
#include "format_number.hpp"
#include "timing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

// How far a derived value may land outside its range from rounding alone before it is an error
// (it is then clamped onto the range). Far below anything a user can type or see.
constexpr double derive_slack = 1e-12;
// eq. 14 tolerance when all three values are given.
constexpr double eq14_tolerance = 1e-9;

std::string num(double x) {
    return format_number(x);
}

Status check_range(double value, const char* name, double lo, double hi) {
    if (!std::isfinite(value)) return Error{"", name, "must be a finite number, got " + num(value)};
    if (value < lo || value > hi)
        return Error{"", name,
                     "must be between " + num(lo) + " and " + num(hi) + ", got " + num(value)};
    return Status::ok();
}

Status check_order(double t1, double t2) {
    if (t1 > t2)
        return Error{"", "t1",
                     "must be <= t2 (" + num(t2) + "), got " + num(t1) + "; valid t1 is in [0, " +
                         num(t2) + "]"};
    return Status::ok();
}

// eq. 13: the area under the trapezoid, v (1 + t2 - t1) / 2.
double area(const TrapezoidProfile& p) {
    return 0.5 * p.v * (1.0 + p.t2 - p.t1);
}

} // namespace

Expected<TrapezoidProfile> solve_trapezoid(double t1, double t2, double v,
                                           TrapezoidParameter unknown) {
    switch (unknown) {
    case TrapezoidParameter::v: {
        if (Status s = check_range(t1, "t1", 0.0, 1.0); !s) return s.error();
        if (Status s = check_range(t2, "t2", 0.0, 1.0); !s) return s.error();
        if (Status s = check_order(t1, t2); !s) return s.error();
        // eq. 17. 1 + t2 - t1 is in [1, 2], so v is in [1, 2].
        const double derived = 2.0 / (1.0 + t2 - t1);
        return TrapezoidProfile{t1, t2, std::clamp(derived, 1.0, 2.0)};
    }
    case TrapezoidParameter::t2: {
        if (Status s = check_range(t1, "t1", 0.0, 1.0); !s) return s.error();
        if (Status s = check_range(v, "v", 1.0, 2.0); !s) return s.error();
        // eq. 16. 2/v - 1 >= 0 for v <= 2, so t2 >= t1; t2 <= 1 needs v >= 2 / (2 - t1).
        const double derived = 2.0 / v + t1 - 1.0;
        if (derived > 1.0 + derive_slack)
            return Error{"", "v",
                         "must be between " + num(2.0 / (2.0 - t1)) + " and 2 for t1 = " + num(t1) +
                             ": derived t2 = 2/v + t1 - 1 (eq. 16) would be " + num(derived) +
                             ", more than 1"};
        return TrapezoidProfile{t1, std::clamp(derived, t1, 1.0), v};
    }
    case TrapezoidParameter::t1: {
        if (Status s = check_range(t2, "t2", 0.0, 1.0); !s) return s.error();
        if (Status s = check_range(v, "v", 1.0, 2.0); !s) return s.error();
        // eq. 15. 2/v >= 1 for v <= 2, so t1 <= t2; t1 >= 0 needs v >= 2 / (1 + t2).
        const double derived = 1.0 + t2 - 2.0 / v;
        if (derived < -derive_slack)
            return Error{"", "v",
                         "must be between " + num(2.0 / (1.0 + t2)) + " and 2 for t2 = " + num(t2) +
                             ": derived t1 = 1 + t2 - 2/v (eq. 15) would be " + num(derived) +
                             ", less than 0"};
        return TrapezoidProfile{std::clamp(derived, 0.0, t2), t2, v};
    }
    }
    return Error{"", "", "unknown trapezoid parameter"};
}

Status validate(const TrapezoidProfile& p) {
    return validate(p, TrapezoidParameter::v);
}

Status validate(const TrapezoidProfile& p, TrapezoidParameter derived) {
    if (Status s = check_range(p.t1, "t1", 0.0, 1.0); !s) return s;
    if (Status s = check_range(p.t2, "t2", 0.0, 1.0); !s) return s;
    if (Status s = check_range(p.v, "v", 1.0, 2.0); !s) return s;
    if (Status s = check_order(p.t1, p.t2); !s) return s;
    const double lhs = area(p);
    if (std::fabs(lhs - 1.0) <= eq14_tolerance) return Status::ok();

    std::string message = "t1 = " + num(p.t1) + ", t2 = " + num(p.t2) + " and v = " + num(p.v) +
                          " violate eq. 14, v (1 + t2 - t1) / 2 = 1 (it is " + num(lhs) + "); ";
    const std::string name(to_string(derived));
    const Expected<TrapezoidProfile> fixed = solve_trapezoid(p.t1, p.t2, p.v, derived);
    if (fixed) {
        const double value = derived == TrapezoidParameter::t1   ? fixed->t1
                             : derived == TrapezoidParameter::t2 ? fixed->t2
                                                                 : fixed->v;
        message += "with the other two as given, " + name + " would be " + num(value);
    } else {
        message += "no valid " + name + " exists for the other two (" + fixed.error().message + ")";
    }
    return Error{"", name, message};
}

TimingSample evaluate(const TrapezoidProfile& p, double t) {
    const double t1 = p.t1;
    const double t2 = p.t2;
    const double v = p.v;
    t = clamp_unit(t);
    // Dividing by the eq. 13 area (1 when eq. 14 holds) makes s(1) = 1 and the area under v
    // exactly 1 even for three values that satisfy eq. 14 only to validate()'s tolerance.
    const double inv_area = 1.0 / area(p);
    if (t < t1) {
        // Section A (t < t1 implies t1 > 0): s = v t^2 / (2 t1), v(t) = v t / t1. Through
        // t / t1 < 1, so that a t1 as small as a denormal cannot overflow s or v (only a).
        const double ratio = t / t1;
        return {0.5 * v * ratio * t * inv_area, v * ratio * inv_area, v / t1 * inv_area};
    }
    if (t < t2 || t2 >= 1.0) {
        // Section B: s = v t1 / 2 + v (t - t1). With t2 = 1 it ends the motion; pin s(1) = 1.
        const double s = t >= 1.0 ? 1.0 : std::fmin((0.5 * v * t1 + v * (t - t1)) * inv_area, 1.0);
        return {s, v * inv_area, 0.0};
    }
    // Section C (t >= t2 with t2 < 1). The paper's formula
    //   s = v t1/2 + v (t2 - t1) + (v - (v/2) (t - t2)/(1 - t2)) (t - t2)
    // equals area - v (1 - t)^2 / (2 (1 - t2)); the second form is exact at t = 1 and keeps its
    // relative accuracy as the ball comes to rest.
    const double rest = 1.0 - t;
    const double rate = v / (1.0 - t2) * inv_area; // deceleration
    return {1.0 - 0.5 * rate * rest * rest, rate * rest, -rate};
}

} // namespace mp
