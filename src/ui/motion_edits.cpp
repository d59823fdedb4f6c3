#include "motion_edits.hpp"

#include "core/format_number.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

std::string num(double v) {
    return format_readable(v);
}

// The core's trapezoid messages leave the parameter to Error::field ("must be between ...");
// the status bar reads better as a sentence, "v must be between ...".
std::string sentence(const Error& e) {
    if (e.field.empty() || e.message.rfind(e.field, 0) == 0) return e.message;
    return e.field + " " + e.message;
}

MotionEdit refuse(const MotionSpec& spec, std::string why) {
    return {spec, false, error_message(std::move(why))};
}

const char* name(TrapezoidParameter p) {
    switch (p) {
    case TrapezoidParameter::t1:
        return "t1";
    case TrapezoidParameter::t2:
        return "t2";
    case TrapezoidParameter::v:
        return "v";
    }
    return "";
}

// The range of the edited free parameter that keeps the derived one valid, given the other free
// parameter (from eq. 15-17 with 0 <= t1 <= t2 <= 1, which also bounds v to [1, 2]).
void feasible_range(const TrapezoidProfile& p, TrapezoidParameter derived, TrapezoidParameter which,
                    double* lo, double* hi) {
    using P = TrapezoidParameter;
    if (derived == P::v) {
        // v = 2 / (1 + t2 - t1) is valid whenever t1 <= t2.
        if (which == P::t1)
            *lo = 0.0, *hi = p.t2;
        else
            *lo = p.t1, *hi = 1.0;
    } else if (derived == P::t2) {
        // t2 = 2/v + t1 - 1 in [t1, 1]  <=>  v <= 2 and t1 <= 2 - 2/v, i.e. v >= 2 / (2 - t1).
        if (which == P::t1)
            *lo = 0.0, *hi = 2.0 - 2.0 / p.v;
        else
            *lo = 2.0 / (2.0 - p.t1), *hi = 2.0;
    } else {
        // t1 = 1 + t2 - 2/v in [0, t2]  <=>  v <= 2 and t2 >= 2/v - 1.
        if (which == P::t2)
            *lo = std::max(0.0, 2.0 / p.v - 1.0), *hi = 1.0;
        else
            *lo = std::max(1.0, 2.0 / (1.0 + p.t2)), *hi = 2.0;
    }
}

Expected<TrapezoidProfile> solve_with(const TrapezoidProfile& base, TrapezoidParameter which,
                                      double value, TrapezoidParameter derived) {
    TrapezoidProfile p = base;
    switch (which) {
    case TrapezoidParameter::t1:
        p.t1 = value;
        break;
    case TrapezoidParameter::t2:
        p.t2 = value;
        break;
    case TrapezoidParameter::v:
        p.v = value;
        break;
    }
    return solve_trapezoid(p.t1, p.t2, p.v, derived);
}

} // namespace

MotionEdit edit_sine_constant(const MotionSpec& spec, bool edit_k1, double value) {
    const char* which = edit_k1 ? "k1" : "k2";
    if (!std::isfinite(value)) return refuse(spec, std::string(which) + " must be a number");
    MotionSpec out = spec;
    SineConstantProfile& p = out.spans.front().sine_constant;
    std::optional<StatusMessage> msg;
    double v = std::clamp(value, 0.0, 1.0);
    if (v != value)
        msg =
            warning_message(std::string(which) + " must be between 0 and 1 — clamped to " + num(v));
    if (edit_k1 && v > p.k2) {
        msg = warning_message("k1 must be <= k2 = " + num(p.k2) +
                              " (the ease-in must end before the ease-out starts, eq. 4-10) — "
                              "clamped to " +
                              num(p.k2));
        v = p.k2;
    }
    if (!edit_k1 && v < p.k1) {
        msg = warning_message("k2 must be >= k1 = " + num(p.k1) +
                              " (the ease-out starts after the ease-in ends, eq. 4-10) — "
                              "clamped to " +
                              num(p.k1));
        v = p.k1;
    }
    (edit_k1 ? p.k1 : p.k2) = v;
    if (Status st = validate(out.spans.front()); !st) return refuse(spec, sentence(st.error()));
    return {out, true, msg};
}

MotionEdit edit_trapezoid(const MotionSpec& spec, TrapezoidParameter which, double value) {
    const TrapezoidParameter derived = spec.spans.front().derived;
    if (which == derived)
        return refuse(spec, std::string(name(which)) +
                                " is derived from the other two (eq. 15-17); "
                                "choose another parameter to derive");
    if (!std::isfinite(value)) return refuse(spec, std::string(name(which)) + " must be a number");
    const TrapezoidProfile& base = spec.spans.front().trapezoid;
    MotionSpec out = spec;

    Expected<TrapezoidProfile> solved = solve_with(base, which, value, derived);
    if (solved) {
        out.spans.front().trapezoid = *solved;
        return {out, true, std::nullopt};
    }
    // Clamp into the range that keeps the derived parameter valid, and say why.
    double lo = 0.0, hi = 0.0;
    feasible_range(base, derived, which, &lo, &hi);
    if (!(lo <= hi)) return refuse(spec, sentence(solved.error()));
    const double clamped = std::clamp(value, lo, hi);
    Expected<TrapezoidProfile> retry = solve_with(base, which, clamped, derived);
    // At the exact limit rounding can put the derived value a hair outside; step inside.
    for (int i = 0; !retry && i < 4; ++i) {
        const double nudge = 1e-12 * std::pow(10.0, i);
        const double inside = clamped == hi ? hi - nudge : lo + nudge;
        retry = solve_with(base, which, std::clamp(inside, lo, hi), derived);
    }
    if (!retry) return refuse(spec, sentence(solved.error()));
    out.spans.front().trapezoid = *retry;
    const double kept = which == TrapezoidParameter::t1   ? retry->t1
                        : which == TrapezoidParameter::t2 ? retry->t2
                                                          : retry->v;
    return {out, true,
            warning_message(sentence(solved.error()) + " — " + name(which) + " clamped to " +
                            num(kept))};
}

MotionSpec set_trapezoid_derived(const MotionSpec& spec, TrapezoidParameter derived) {
    MotionSpec out = spec;
    out.spans.front().derived = derived;
    return out;
}

MotionEdit edit_duration(const MotionSpec& spec, double seconds) {
    if (!std::isfinite(seconds)) return refuse(spec, "duration must be a number of seconds");
    MotionSpec out = spec;
    out.set_duration(std::clamp(seconds, 0.05, 1e6));
    std::optional<StatusMessage> msg;
    if (out.duration() != seconds)
        msg = warning_message("duration must be between 0.05 s and 1e6 s — clamped to " +
                              num(out.duration()) + " s");
    return {out, true, msg};
}

MotionEdit edit_resolution(const MotionSpec& spec, double resolution) {
    if (!std::isfinite(resolution)) return refuse(spec, "resolution must be a number");
    MotionSpec out = spec;
    out.arc_length.resolution = std::clamp(resolution, 1e-4, 1.0);
    std::optional<StatusMessage> msg;
    if (out.arc_length.resolution != resolution)
        msg = warning_message("resolution (u step) must be between 0.0001 and 1 — clamped to " +
                              num(out.arc_length.resolution));
    return {out, true, msg};
}

} // namespace mp
