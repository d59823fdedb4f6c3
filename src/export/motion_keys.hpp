// The motion as keys: intervals of time over which the ball moves along one cubic piece of the
// path with a cubic progress. This is the model Lottie, CSS offset-path and SVG animateMotion
// share: between two keys the object travels a path piece by arc length, its progress (the
// fraction of the piece covered) a cubic-bezier easing of the fraction of the interval's time.
//
// A cubic-bezier easing with x1 = 1/3 and x2 = 2/3 has x(w) = w, so its y is any cubic p(x) with
// p(0) = 0, p(1) = 1: y1 = p'(0) / 3, y2 = 1 - p'(1) / 3. The fit below therefore takes the cubic
// Hermite interpolant of s(t) on each interval (matching s and v at both ends): exact where s is a
// polynomial of degree <= 3 on the interval (linear spans; the trapezoid's quadratic and linear
// phases, eq. 13-17, when its t1/t2 are breakpoints), and subdivided elsewhere (sine eq. 2-3,
// the sine phases of eq. 4-12) until it is within a tolerance of the path length.
#pragma once

#include "bezier_math.hpp"
#include "export_framing.hpp"

#include <core/motion.hpp>

#include <functional>
#include <span>
#include <vector>

namespace mp::exporting {

struct MotionKey {             // the interval from one key to the next
    double t0 = 0.0, t1 = 1.0; // normalized time, t0 < t1
    double s0 = 0.0, s1 = 1.0; // normalized distance at the ends
    // d progress / dx at the ends, progress = (s - s0) / (s1 - s0), x = (t - t0) / (t1 - t0).
    double slope0 = 1.0, slope1 = 1.0;
    bool hold = false; // s stays at s0: the ball does not move
    Bezier path;       // export pixels: the path from s0 to s1, one piece of one curve segment
    int segment = 0;   // the curve segment `path` is a piece of

    double ease_y1() const { return slope0 / 3.0; } // cubic-bezier(1/3, y1, 2/3, y2)
    double ease_y2() const { return 1.0 - slope1 / 3.0; }
    double progress(double x) const; // the Hermite cubic, x in [0, 1]
};

struct KeyFitOptions {
    double tolerance = 1e-5; // max |s_fit(t) - s(t)|, as a fraction of the path length
    // > 0: split keys whose path piece is longer than this many pixels. Lottie players measure a
    // spatial segment with their own length approximation (rlottie: up to 0.9 px off on a 476 px
    // cubic), so shorter pieces keep their error small.
    double max_piece_px = 0.0;
    // Slopes of the progress at the ends at most this: 3 keeps y1, y2 in [0, 1] as SMIL's
    // keySplines demand.
    double max_slope = 3.0;
};

struct MotionKeys {
    std::vector<MotionKey> keys; // back to back: keys[i].t1 == keys[i + 1].t0, from 0 to 1
    double max_fit_error = 0.0;  // the largest |s_fit - s| seen at the check points (fraction)
};

// Normalized times where the built-in profiles are not smooth (or change formula): trapezoid t1,
// t2 (eq. 13-17), sine-constant k1, k2 (eq. 4-12); none for linear and sine. Only in (0, 1).
std::vector<double> timing_breakpoints(const TimingFunction& timing);
// The same over a keyed motion, in normalized time of the whole motion: every inner key time and
// each span's own breakpoints placed inside the span.
std::vector<double> timing_breakpoints(const KeyedTiming& timing);

// Cuts [0, 1] at the breakpoints, where the speed changes sign, and where s(t) crosses a joint
// of the curve's segments, then fits each interval as above. Uses only motion.at(t) (s and v),
// the curve's segments and the arc-length table, so any timing the motion holds works. Key
// distances are fractions of the true arc length: a motion on the paper's chord table
// (ArcLengthMethod::table) is fitted by where its ball really is, the true-length fraction of
// P(U_table(s L)), so the export follows the core's positions whatever the method.
// Cost: O(keys x 20) motion evaluations.
MotionKeys fit_motion_keys(const Motion& motion, const ExportFraming& framing,
                           std::span<const double> breakpoints, const KeyFitOptions& options);

// The same with the timing s(t), v(t) given separately (t normalized, s a fraction of the true
// path length); the motion supplies only the curve. For timings the Motion does
// not hold (tests of holds and reversals, or keyed timing before Motion carries it).
using TimingSource = std::function<TimingSample(double t)>;
MotionKeys fit_motion_keys(const Motion& motion, const TimingSource& timing,
                           const ExportFraming& framing, std::span<const double> breakpoints,
                           const KeyFitOptions& options);

// The whole curve in export pixels, one Bezier per segment (power basis converted exactly).
BezierPath curve_in_pixels(const Curve& curve, const ExportFraming& framing);

} // namespace mp::exporting
