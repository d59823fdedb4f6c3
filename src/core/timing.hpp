// Timing functions (section 1.1 and 1.2): normalized time t in [0, 1] -> normalized distance
// s, with velocity v = ds/dt and acceleration a = dv/dt. Area under v is 1 for every profile
// (s(1) - s(0) = 1). t outside [0, 1] is clamped (s = 0 or 1, v and a of the nearest end); NaN
// counts as 0. s(0) = 0 and s(1) = 1 exactly. s stays in [0, 1] for the paper's profiles; the
// cubic-bezier with y outside [0, 1] and the back and elastic presets overshoot (the keyed motion
// clamps the place to the path's ends). Accuracy: a few ulps of the closed forms (cubic-bezier:
// see its section). Cost: at most one sin/cos pair (or exp2) and a few divisions, no allocation
// (bench/timing_bench.cpp measures it). In a keyed motion (keyed_timing.hpp) one TimingFunction
// is the profile of one span between two keys, t the span's local time.
#pragma once

#include "expected.hpp"
#include "timing_presets.hpp"

#include <optional>
#include <string_view>

namespace mp {

enum class ProfileKind {
    linear,        // s = t, v = 1
    sine,          // eq. 2-3: ease in and out, never constant speed
    sine_constant, // eq. 4-12: sine ease in [0, k1], constant speed in [k1, k2], sine ease out
    trapezoid,     // eq. 13-17: trapezoidal velocity with t1, t2, peak v
    hold,          // s = 0 until the end, s(1) = 1: the place of the span's first key is held
    cubic_bezier,  // CSS cubic-bezier(x1, y1, x2, y2), solved exactly (see below)
    min_jerk,      // 10 t^3 - 15 t^4 + 6 t^5 (Flash and Hogan's minimum-jerk path)
    preset,        // a named closed form: CSS ease family, Penner easings (timing_presets.hpp)
};
// "linear", "sine", "sine-constant", "trapezoid", "hold", "cubic-bezier", "min-jerk", "preset"
std::string_view to_string(ProfileKind kind);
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
inline TimingSample linear_ease(double t);

// ---------------------------------------------------------------------------------------------
// Sine (eq. 2-3): s = (1 - cos(pi t)) / 2, v = (pi / 2) sin(pi t), a = (pi^2 / 2) cos(pi t).
inline TimingSample sine_ease(double t);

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
// Hold: s = 0 for t < 1, s(1) = 1, v = a = 0. The ball stays on the span's first key and is on
// the next key's place at its time (a jump when the two places differ, as After Effects' hold
// keys do; a hold between two keys on the same place is a rest).
TimingSample hold_ease(double t);

// Minimum jerk: s = 10 t^3 - 15 t^4 + 6 t^5, v = 30 t^2 (1 - t)^2, a = 60 t (1 - t) (1 - 2 t).
// Rest to rest with zero acceleration at both ends.
TimingSample min_jerk_ease(double t);

// ---------------------------------------------------------------------------------------------
// Cubic Bezier with CSS semantics: the curve from (0, 0) to (1, 1) with handles (x1, y1) and
// (x2, y2); x(theta) = 3 (1-theta)^2 theta x1 + 3 (1-theta) theta^2 x2 + theta^3, y likewise.
// x1, x2 in [0, 1] make x monotone, so each t has one theta* with x(theta*) = t and s = y(theta*).
// y1, y2 are free (finite, |y| <= max_bezier_y): s may overshoot [0, 1].
//
// Exactness: theta* is found in double-double arithmetic (about 106 bits) on x(theta) - t
// expanded around theta0, the double nearest the inflection of x (where x' is smallest), so near a
// flat point the cubic in (theta - theta0) keeps its relative accuracy instead of drowning in the
// rounding of x(theta) ~ t. Stated accuracy: |s - y(theta*)| <= 1e-12 for every t and every
// control set with |y1|, |y2| <= 100, (1, 0, 0, 1) included, where x'(1/2) = 0 and
// theta* = 1/2 + cbrt((t - 1/2) / 4), and (0, 1, 1, 0), whose s is flat at t = 1/2. The one case
// the bound does not cover: x' with a double root inside (0, 1) at a point that is not a double
// ((x2 - x1)^2 = x1 (1 - x2) with an irrational root), where the 1e-31 residual of the expansion
// can move theta by cbrt(1e-31 / |a|) ~ 3e-11. tests/core/timing_cubic_bezier_test.cpp checks the
// solver against a long-double bisection, against the closed form of (1, 0, 0, 1), and next to the
// ends (t within 1e-16 .. 1e-4 of 0 or 1, handles at or within 1e-9 of the ends among them)
// against a 113-bit bisection.
// v = y'(theta*) / x'(theta*) (infinite where x' = 0 and y' != 0, e.g. x1 = 0 at t = 0).
// Cost: a few Newton steps in doubles when their error bound (rounding of x(theta) - t over x',
// times y') is below 2e-13, else a few in double-double; no allocation.
inline constexpr double max_bezier_y = 100.0;
struct CubicBezierProfile {
    double x1 = 0.42;
    double y1 = 0.0;
    double x2 = 0.58;
    double y2 = 1.0;
    bool operator==(const CubicBezierProfile&) const = default;
};
// x1, x2 in [0, 1]; y1, y2 finite with |y| <= max_bezier_y. Fields "x1", "y1", "x2", "y2".
Status validate(const CubicBezierProfile& p);
TimingSample evaluate(const CubicBezierProfile& p, double t); // precondition: validate() ok
// theta* of t: x(theta*) = t (t clamped to [0, 1]).
double cubic_bezier_theta(const CubicBezierProfile& p, double t);

// ---------------------------------------------------------------------------------------------
// Any of the profiles, as the motion and the document hold it.
struct TimingFunction {
    ProfileKind kind = ProfileKind::sine;
    SineConstantProfile sine_constant;
    TrapezoidProfile trapezoid;
    // Which trapezoid parameter the editor derives from the other two (the scene file keeps it).
    TrapezoidParameter derived = TrapezoidParameter::v;
    CubicBezierProfile cubic_bezier;
    Preset preset = Preset::ease;

    bool operator==(const TimingFunction&) const = default;
};
// Checks the sine-constant and the trapezoid parameters whatever `kind` is: the document keeps
// both, so switching the profile never reveals an invalid set; the cubic-bezier's likewise.
// Error fields are "k1", "k2", "t1", "t2", "v", "x1", "y1", "x2" or "y2".
Status validate(const TimingFunction& f);
TimingSample evaluate(const TimingFunction& f, double t); // precondition: validate() ok

// ds/dt at the ends t = 0 and t = 1 (one-sided). Infinite where the profile starts or ends
// vertically (in-circ at 1, a cubic-bezier with x1 = 0 and y1 != 0 at 0); the hold's is 0.
double start_velocity(const TimingFunction& f);
double end_velocity(const TimingFunction& f);

} // namespace mp

#include "timing_sine.inl"
