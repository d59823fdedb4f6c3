// Timing functions (section 1.1 and 1.2): normalized time t in [0, 1] -> normalized distance
// s in [0, 1], with velocity v = ds/dt and acceleration a = dv/dt. Area under v is 1 for every
// profile. t outside [0, 1] is clamped (s = 0 or 1, v and a of the nearest end); NaN counts as 0.
// s(0) = 0 and s(1) = 1 exactly. Accuracy: a few ulps of the closed forms. Cost: at most one
// sin/cos pair and a few divisions, no allocation (bench/timing_bench.cpp measures it).
#pragma once

#include "expected.hpp"

#include <optional>
#include <string_view>

namespace mp {

enum class ProfileKind {
    linear,        // s = t, v = 1
    sine,          // eq. 2-3: ease in and out, never constant speed
    sine_constant, // eq. 4-12: sine ease in [0, k1], constant speed in [k1, k2], sine ease out
    trapezoid,     // eq. 13-17: trapezoidal velocity with t1, t2, peak v
};
std::string_view to_string(ProfileKind kind); // "linear", "sine", "sine-constant", "trapezoid"
std::optional<ProfileKind> profile_kind_from_string(std::string_view name);

struct TimingSample {
    double s = 0.0; // normalized distance
    double v = 0.0; // ds/dt
    double a = 0.0; // d2s/dt2 (one-sided at the corners of the trapezoid)
};

// t clamped to [0, 1]; NaN gives 0 (a comparison with NaN is false, so std::clamp would keep it).
inline double clamp_unit(double t) {
    if (!(t > 0.0)) return 0.0;
    return t < 1.0 ? t : 1.0;
}

// ---------------------------------------------------------------------------------------------
// Linear: s = t, v = 1, a = 0.
TimingSample linear_ease(double t);

// ---------------------------------------------------------------------------------------------
// Sine (eq. 2-3): s = (1 - cos(pi t)) / 2, v = (pi / 2) sin(pi t), a = (pi^2 / 2) cos(pi t).
TimingSample sine_ease(double t);

// ---------------------------------------------------------------------------------------------
// Sine-constant-sine (eq. 4-12). 0 <= k1 <= k2 <= 1. k1 = 0 or k2 = 1 drop that ease section
// (the limit of the formulas, not a division by zero). Normalized by eq. 11-12, so s(1) = 1 and
// v is d(ease)/dt, the eq. 5/8/10 velocity divided by the eq. 11 total.
struct SineConstantProfile {
    double k1 = 0.2;
    double k2 = 0.8;
    bool operator==(const SineConstantProfile&) const = default;
};
// Checks 0 <= k1 <= k2 <= 1 and finiteness; the message names k1 or k2 and the valid range.
Status validate(const SineConstantProfile& p);
TimingSample evaluate(const SineConstantProfile& p, double t); // precondition: validate() ok

// ---------------------------------------------------------------------------------------------
// Trapezoidal velocity (eq. 13-17 and the three distance formulas after them).
// Constraint eq. 14: v (1 + t2 - t1) / 2 = 1, with 0 <= t1 <= t2 <= 1 and so 1 <= v <= 2.
enum class TrapezoidParameter { t1, t2, v };
std::string_view to_string(TrapezoidParameter p); // "t1", "t2", "v"
std::optional<TrapezoidParameter> trapezoid_parameter_from_string(std::string_view name);

struct TrapezoidProfile {
    double t1 = 0.2;
    double t2 = 0.8;
    double v = 1.25;
    bool operator==(const TrapezoidProfile&) const = default;
};

// Derives `unknown` from the other two by eq. 15, 16 or 17 and checks the result. Errors name the
// constraint that failed and what would be valid, e.g.
//   "v must be between 1 and 2 for t1 = 0.3: derived t2 would be 1.2".
// field of the Error is "t1", "t2" or "v" (the scene reader prefixes it with "/motion/").
Expected<TrapezoidProfile> solve_trapezoid(double t1, double t2, double v,
                                           TrapezoidParameter unknown);
// Checks all three for eq. 14 (within 1e-9) and the ranges.
Status validate(const TrapezoidProfile& p);
// The same, and when eq. 14 fails the message gives the value of `derived` (eq. 15, 16 or 17)
// that would satisfy it with the other two as they are.
Status validate(const TrapezoidProfile& p, TrapezoidParameter derived);
// Sections [0, t1), [t1, t2), [t2, 1]; a is the right-hand value at the corners (the left-hand one
// at t = 1). s is divided by the eq. 13 area, so s(1) = 1 even when the three values satisfy
// eq. 14 only to the 1e-9 that validate() allows. t1 = 0 or t2 = 1 drop that section.
TimingSample evaluate(const TrapezoidProfile& p, double t); // precondition: validate() ok

// ---------------------------------------------------------------------------------------------
// Any of the four, as the motion and the document hold it.
struct TimingFunction {
    ProfileKind kind = ProfileKind::sine;
    SineConstantProfile sine_constant;
    TrapezoidProfile trapezoid;
    // Which trapezoid parameter the editor derives from the other two (the scene file keeps it).
    TrapezoidParameter derived = TrapezoidParameter::v;

    bool operator==(const TimingFunction&) const = default;
};
// Checks the sine-constant and the trapezoid parameters whatever `kind` is: the document keeps
// both, so switching the profile never reveals an invalid set. Error fields are "k1", "k2", "t1",
// "t2" or "v".
Status validate(const TimingFunction& f);
TimingSample evaluate(const TimingFunction& f, double t); // precondition: validate() ok

} // namespace mp
