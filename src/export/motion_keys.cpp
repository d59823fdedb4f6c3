#include "motion_keys.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace mp::exporting {

namespace {

constexpr int check_points = 16; // interior points where each interval's fit is checked
constexpr int max_depth = 40;    // halvings of one interval (2^-40 of the duration)
constexpr int speed_samples = 32;
// One-sided speeds at interval ends: evaluated this far inside the interval, so a breakpoint
// where the speed jumps (a key of keyed timing) gives each side its own value.
constexpr double one_side = 1e-12;

double hermite_progress(double m0, double m1, double x) {
    const double x2 = x * x, x3 = x2 * x;
    return (-2.0 * x3 + 3.0 * x2) + (x3 - 2.0 * x2 + x) * m0 + (x3 - x2) * m1;
}

struct Fitter {
    const Motion& motion;
    const ArcLengthTable& exact; // true arc length (the motion's own when it is exact)
    const TimingSource& timing;
    const ExportFraming& framing;
    const KeyFitOptions& options;
    MotionKeys out;

    double s_at(double t) const { return timing(t).s; }
    double v_inside(double t, double toward) const {
        const double d = toward > t ? one_side : -one_side;
        return timing(std::abs(toward - t) > 4.0 * one_side ? t + d : t).v;
    }

    // Local u of distance fraction s on segment j (the lookup may land on a neighbour at a joint).
    double local_u(double s, int j) const {
        const int n = motion.curve().segment_count();
        const CurveParam p =
            s >= 1.0 ? CurveParam{n - 1, 1.0} : exact.param_at_distance(s * exact.total_length());
        if (p.segment == j) return p.u;
        return p.segment < j ? 0.0 : 1.0;
    }

    MotionKey make_key(double t0, double t1, double s0, double s1) const {
        MotionKey k;
        k.t0 = t0;
        k.t1 = t1;
        k.s0 = s0;
        k.s1 = s1;
        const Curve& curve = motion.curve();
        if (curve.segment_count() == 0) {
            k.hold = true;
            k.path.p0 = k.path.p1 = k.path.p2 = k.path.p3 = framing.to_pixels(curve.first_point());
            return k;
        }
        const double mid = 0.5 * (s0 + s1);
        k.segment = mid >= 1.0 ? curve.segment_count() - 1
                               : exact.param_at_distance(mid * exact.total_length()).segment;
        const CubicSegment& seg = curve.segment(k.segment);
        const double u0 = local_u(s0, k.segment), u1 = local_u(s1, k.segment);
        const double h = u1 - u0;
        // The sub-cubic over [u0, u1] as a Bezier: end points and end derivatives scaled by h.
        k.path.p0 = framing.to_pixels(seg.position(u0));
        k.path.p3 = framing.to_pixels(seg.position(u1));
        k.path.p1 = k.path.p0 + framing.direction_to_pixels(seg.derivative(u0)) * (h / 3.0);
        k.path.p2 = k.path.p3 - framing.direction_to_pixels(seg.derivative(u1)) * (h / 3.0);
        return k;
    }

    void fit(double t0, double t1, double s0, double s1, int depth) {
        const double ds = s1 - s0, dt = t1 - t0;
        const bool last_chance = depth >= max_depth;
        double worst = 0.0;
        if (std::abs(ds) <= 1e-13) {
            for (int i = 1; i <= check_points; ++i)
                worst = std::max(worst, std::abs(s_at(t0 + dt * i / (check_points + 1.0)) - s0));
            if (worst <= options.tolerance || last_chance) {
                MotionKey k = make_key(t0, t1, s0, s0);
                k.hold = true;
                k.slope0 = k.slope1 = 0.0;
                out.keys.push_back(k);
                out.max_fit_error = std::max(out.max_fit_error, worst);
                return;
            }
        } else {
            const double m0 = v_inside(t0, t1) * dt / ds, m1 = v_inside(t1, t0) * dt / ds;
            bool ok =
                m0 >= -1e-12 && m1 >= -1e-12 && m0 <= options.max_slope && m1 <= options.max_slope;
            if (options.max_piece_px > 0.0 &&
                framing.length_to_pixels(std::abs(ds) * exact.total_length()) >
                    options.max_piece_px)
                ok = false;
            for (int i = 1; ok && i <= check_points; ++i) {
                const double x = i / (check_points + 1.0);
                const double fitted = s0 + ds * hermite_progress(m0, m1, x);
                worst = std::max(worst, std::abs(fitted - s_at(t0 + dt * x)));
            }
            if ((ok && worst <= options.tolerance) || last_chance) {
                MotionKey k = make_key(t0, t1, s0, s1);
                k.slope0 = std::clamp(m0, 0.0, options.max_slope);
                k.slope1 = std::clamp(m1, 0.0, options.max_slope);
                out.keys.push_back(k);
                out.max_fit_error = std::max(out.max_fit_error, worst);
                return;
            }
        }
        const double tm = 0.5 * (t0 + t1);
        const double sm = s_at(tm);
        fit(t0, tm, s0, sm, depth + 1);
        fit(tm, t1, sm, s1, depth + 1);
    }
};

// Where f changes sign between a and b (f(a), f(b) of opposite signs): bisection to ~1e-15.
template <class F>
double bisect(F f, double a, double b) {
    const bool rising = f(a) < f(b);
    for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (a + b);
        if ((f(m) < 0.0) == rising)
            a = m;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

} // namespace

double MotionKey::progress(double x) const {
    if (hold) return 0.0;
    return hermite_progress(slope0, slope1, std::clamp(x, 0.0, 1.0));
}

std::vector<double> timing_breakpoints(const TimingFunction& timing) {
    std::vector<double> out;
    switch (timing.kind) {
    case ProfileKind::linear:
    case ProfileKind::sine:
        break;
    case ProfileKind::sine_constant:
        out = {timing.sine_constant.k1, timing.sine_constant.k2};
        break;
    case ProfileKind::trapezoid:
        out = {timing.trapezoid.t1, timing.trapezoid.t2};
        break;
    default: // hold, cubic-bezier, min-jerk and the presets are smooth inside the span
        break;
    }
    std::erase_if(out, [](double t) { return !(t > 0.0 && t < 1.0); });
    return out;
}

std::vector<double> timing_breakpoints(const KeyedTiming& timing) {
    std::vector<double> out;
    const double d = timing.duration();
    for (int i = 0; i < timing.span_count(); ++i) {
        const double a = timing.key(i).time / d, b = timing.key(i + 1).time / d;
        if (i > 0) out.push_back(a); // a key: speed may jump, the profile changes
        for (double inner : timing_breakpoints(timing.span_profile(i)))
            out.push_back(a + (b - a) * inner);
    }
    std::erase_if(out, [](double t) { return !(t > 0.0 && t < 1.0); });
    return out;
}

MotionKeys fit_motion_keys(const Motion& motion, const ExportFraming& framing,
                           std::span<const double> breakpoints, const KeyFitOptions& options) {
    if (motion.arc_length().options().method == ArcLengthMethod::exact) {
        const TimingSource timing = [&motion](double t) {
            const MotionSample m = motion.at(t);
            return TimingSample{m.s, m.v, 0.0};
        };
        return fit_motion_keys(motion, timing, framing, breakpoints, options);
    }
    // The paper's chord table places the ball at P(U_table(s L)), which is not at the fraction
    // s of the true length; the formats move by true arc length, so fit what the ball does: the
    // true-length fraction sigma(t) of the core's position, its speed by a one-sided difference.
    const ArcLengthTable exact(motion.curve(), {});
    const double length = exact.total_length();
    auto sigma = [&motion, &exact, length](double t) {
        return length > 0.0 ? exact.distance_at_param(motion.at(t).param) / length : 0.0;
    };
    const TimingSource timing = [sigma](double t) {
        constexpr double h = 1e-7;
        const double a = t + h <= 1.0 ? t : t - h;
        return TimingSample{sigma(t), (sigma(a + h) - sigma(a)) / h, 0.0};
    };
    return fit_motion_keys(motion, timing, framing, breakpoints, options);
}

MotionKeys fit_motion_keys(const Motion& motion, const TimingSource& timing,
                           const ExportFraming& framing, std::span<const double> breakpoints,
                           const KeyFitOptions& options) {
    std::optional<ArcLengthTable> own;
    if (motion.arc_length().options().method != ArcLengthMethod::exact)
        own.emplace(motion.curve(), ArcLengthOptions{});
    const ArcLengthTable& exact = own ? *own : motion.arc_length();
    Fitter fitter{motion, exact, timing, framing, options, {}};
    if (!(exact.total_length() > 0.0)) { // no path to move along: one hold on the first point
        MotionKey k = fitter.make_key(0.0, 1.0, 0.0, 0.0);
        k.hold = true;
        k.slope0 = k.slope1 = 0.0;
        fitter.out.keys.push_back(k);
        return std::move(fitter.out);
    }
    std::vector<double> cuts{0.0, 1.0};
    for (double t : breakpoints)
        if (t > 0.0 && t < 1.0) cuts.push_back(t);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    // Where the speed changes sign (a reversal): each interval must be monotone in s.
    std::vector<double> monotone{0.0};
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], b = cuts[i + 1];
        auto v = [&](double t) { return timing(t).v; };
        double prev_t = a + (b - a) * 1e-9, prev_v = v(prev_t);
        for (int k = 1; k <= speed_samples; ++k) {
            const double t =
                k == speed_samples ? b - (b - a) * 1e-9 : a + (b - a) * k / speed_samples;
            const double vt = v(t);
            if ((prev_v > 0.0 && vt < 0.0) || (prev_v < 0.0 && vt > 0.0))
                monotone.push_back(bisect(v, prev_t, t));
            if (vt != 0.0) {
                prev_t = t;
                prev_v = vt;
            }
        }
        monotone.push_back(b);
    }

    // Where s crosses a joint of the curve: each key's path is a piece of one segment.
    const ArcLengthTable& table = exact;
    const double length = exact.total_length();
    std::vector<double> joints;
    if (length > 0.0)
        for (int j = 1; j < table.segment_count(); ++j)
            joints.push_back(table.segment_start(j) / length);
    std::vector<double> times{0.0};
    for (std::size_t i = 0; i + 1 < monotone.size(); ++i) {
        const double a = monotone[i], b = monotone[i + 1];
        const double sa = fitter.s_at(a), sb = fitter.s_at(b);
        const double lo = std::min(sa, sb), hi = std::max(sa, sb);
        auto first = std::upper_bound(joints.begin(), joints.end(), lo);
        auto last = std::lower_bound(joints.begin(), joints.end(), hi);
        std::vector<double> here;
        for (auto it = first; it < last; ++it) {
            const double sj = *it;
            here.push_back(bisect([&](double t) { return fitter.s_at(t) - sj; }, a, b));
        }
        std::sort(here.begin(), here.end());
        for (double t : here)
            if (t > times.back() && t < b) times.push_back(t);
        if (b > times.back()) times.push_back(b);
    }

    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
        const double a = times[i], b = times[i + 1];
        fitter.fit(a, b, fitter.s_at(a), fitter.s_at(b), 0);
    }
    return std::move(fitter.out);
}

BezierPath curve_in_pixels(const Curve& curve, const ExportFraming& framing) {
    BezierPath path;
    for (const CubicSegment& s : curve.segments()) {
        // P = a u^3 + b u^2 + c u + d  ->  Bezier: p0 = d, p1 = d + c/3, p2 = d + (2c + b)/3, p3.
        const glm::dvec2 p1 = s.d + s.c / 3.0;
        const glm::dvec2 p2 = s.d + (2.0 * s.c + s.b) / 3.0;
        path.pieces.push_back({framing.to_pixels(s.start), framing.to_pixels(p1),
                               framing.to_pixels(p2), framing.to_pixels(s.end)});
    }
    return path;
}

} // namespace mp::exporting
