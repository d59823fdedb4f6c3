// The linear profile and the sine ease of section 1.1.1 (eq. 2-3), inline (included at the end
// of timing.hpp, the way GLM keeps its definitions in .inl files): the keyed timing evaluates
// them in its hot path, where a call and the sample returned through memory showed in the
// profile (docs/keyed-timing.md, "Speed").
#pragma once

#include "timing_trig.hpp"

#include <cmath>
#include <numbers>

namespace mp {

inline TimingSample linear_ease(double t) {
    return {clamp_unit(t), 1.0, 0.0};
}

namespace detail {
// sine_ease without the clamp, for callers that know 0 <= t <= 1 (the keyed timing's spans).
inline TimingSample sine_ease_unit(double t) {
    constexpr double pi = std::numbers::pi;
    // eq. 2: s = (sin(pi t - pi/2) + 1) / 2 = (1 - cos(pi t)) / 2 = sin^2(pi t / 2). The last form
    // keeps full relative accuracy near t = 0, where 1 - cos would cancel; sin x = 2 sin(x/2)
    // cos(x/2) and cos x = 1 - 2 sin^2(x/2) then give v and a from the same half angle, whose
    // cosine is sqrt(1 - sin^2) (at least 1/2 under the root there, so no cancellation: about
    // an ulp, and one instruction instead of a second polynomial).
    // The second half is the mirror image of the first (s(t) = 1 - s(1 - t), exact for t >= 1/2),
    // which keeps the angle in [0, pi/4], where the series is short, and makes s(1) = 1.
    // Without branches: random times make the mirror unpredictable, and in the keyed timing t is
    // known only after the span lookup, so a mispredicted branch there discards the lookups
    // already in flight. The sign of 1/2 - t (+0 at t = 1/2, so +1 there) comes from copysign,
    // a bit operation; selects such as (t > 0.5 ? -1 : 1) or std::min(t, 1 - t) are compiled
    // to branches here. upper + sign t is t or 1 - t exactly (1 - t is exact for t >= 1/2), and
    // multiplying by +-1 and adding 0 or 1 is exact too.
    const double sign = std::copysign(1.0, 0.5 - t); // -1 in the mirrored half, else +1
    const double upper = 0.5 - 0.5 * sign;           // 1 in the mirrored half, else 0
    const double h = quarter_sin(0.5 * pi * (upper + sign * t));
    const double s = h * h;                           // eq. 2
    const double v = pi * h * std::sqrt(1.0 - s);     // eq. 3: (pi/2) cos(pi t - pi/2)
    const double a = 0.5 * pi * pi * (1.0 - 2.0 * s); // d/dt of eq. 3: (pi^2/2) cos(pi t)
    return {upper + sign * s, v, sign * a};
}
} // namespace detail

inline TimingSample sine_ease(double t) {
    return detail::sine_ease_unit(clamp_unit(t));
}

} // namespace mp
