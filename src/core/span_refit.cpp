#include "span_refit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

TimingFunction as_cubic_bezier(const TimingFunction& profile) {
    if (profile.kind == ProfileKind::cubic_bezier) return profile;
    TimingFunction out = profile; // keeps the other profiles' parameters, as the document does
    out.kind = ProfileKind::cubic_bezier;
    const double limit = 3.0 * max_bezier_y;
    auto slope = [&](double v) {
        return std::isfinite(v) ? std::clamp(v, -limit, limit) : (v > 0 ? limit : -limit);
    };
    // x1 = 1/3, x2 = 2/3 make x(theta) = theta, so s is the Hermite cubic with these end slopes.
    out.cubic_bezier = {1.0 / 3.0, slope(start_velocity(profile)) / 3.0, 2.0 / 3.0,
                        1.0 - slope(end_velocity(profile)) / 3.0};
    return out;
}

namespace {

Error span_error(int span, std::string message) {
    return Error{"", "spans/" + std::to_string(span), std::move(message)};
}

} // namespace

Expected<SpanRefit> refit_span(const KeyedTiming& timing, int span, double t, double place) {
    if (span < 0 || span >= timing.span_count())
        return span_error(span, "there is no span " + std::to_string(span));
    if (!std::isfinite(place) || !std::isfinite(t))
        return span_error(span, "the dragged place must be a finite number");
    const double d = timing.duration();
    const ResolvedKey& k0 = timing.key(span);
    const ResolvedKey& k1 = timing.key(span + 1);
    const double t0 = k0.time / d, t1 = k1.time / d;
    if (!(t > t0 && t < t1))
        return span_error(span, "only an in-between (a frame strictly inside the span) can be "
                                "dragged");
    const double rise = k1.place - k0.place;
    if (rise == 0.0)
        return span_error(span, "both keys of this span are at the same place: it is a rest, "
                                "every in-between sits on that place");
    const bool free_start = !k0.smooth || span == 0;
    const bool free_end = !k1.smooth || span + 1 == timing.key_count() - 1;
    if (!free_start && !free_end)
        return span_error(span, "both keys of this span are smooth, so smoothing sets both of its "
                                "handles: turn one key's smooth off to drag its in-betweens");

    // The span as a cubic-bezier, evaluated with the smoothing its keys apply.
    KeyedTiming work = timing;
    TimingFunction given = as_cubic_bezier(timing.given_profile(span));
    work.update_span(span, given);
    const CubicBezierProfile& eval = work.span_profile(span).cubic_bezier;

    // Local time as KeyedTiming::evaluate computes it, and the wanted local place.
    const double tau = std::clamp((t - t0) * (1.0 / (t1 - t0)), 0.0, 1.0);
    const double sigma = (place - k0.place) / rise;
    const double theta = cubic_bezier_theta(eval, tau);
    const double b1 = 3.0 * (1.0 - theta) * (1.0 - theta) * theta;
    const double b2 = 3.0 * (1.0 - theta) * theta * theta;
    const double b3 = theta * theta * theta;
    const double w1 = free_start ? b1 : 0.0, w2 = free_end ? b2 : 0.0;
    const double norm = w1 * w1 + w2 * w2;
    if (!(norm > 0.0))
        return span_error(span, "that frame is too close to a key to move on its own");

    // The smallest (y1, y2) change that moves s(tau) to sigma; then the bounds |y| <= max.
    const double r = sigma - (b1 * eval.y1 + b2 * eval.y2 + b3);
    double y1 = eval.y1 + r * w1 / norm, y2 = eval.y2 + r * w2 / norm;
    bool clamped = false;
    auto bound = [](double y) { return std::clamp(y, -max_bezier_y, max_bezier_y); };
    if (std::abs(y1) > max_bezier_y && w2 > 0.0) { // y1 at its bound, y2 takes the rest
        y1 = bound(y1);
        y2 = (sigma - b3 - b1 * y1) / b2;
    } else if (std::abs(y2) > max_bezier_y && w1 > 0.0) {
        y2 = bound(y2);
        y1 = (sigma - b3 - b2 * y2) / b1;
    }
    if (std::abs(y1) > max_bezier_y || std::abs(y2) > max_bezier_y) clamped = true;
    y1 = bound(y1);
    y2 = bound(y2);
    if (free_start) given.cubic_bezier.y1 = y1;
    if (free_end) given.cubic_bezier.y2 = y2;

    work.update_span(span, given);
    SpanRefit out;
    out.profile = given;
    out.place = work.evaluate(t).s;
    // The motion clamps places to the path: a drag past its ends lands on them.
    out.clamped = clamped || std::abs(out.place - place) > 1e-12;
    return out;
}

} // namespace mp
