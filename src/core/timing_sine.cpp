// The linear profile and the sine ease of section 1.1.1 (eq. 2-3).
#include "timing.hpp"
#include "timing_trig.hpp"

#include <cmath>
#include <numbers>

namespace mp {

TimingSample linear_ease(double t) {
    return {clamp_unit(t), 1.0, 0.0};
}

TimingSample sine_ease(double t) {
    constexpr double pi = std::numbers::pi;
    t = clamp_unit(t);
    // eq. 2: s = (sin(pi t - pi/2) + 1) / 2 = (1 - cos(pi t)) / 2 = sin^2(pi t / 2). The last form
    // keeps full relative accuracy near t = 0, where 1 - cos would cancel; sin x = 2 sin(x/2)
    // cos(x/2) and cos x = 1 - 2 sin^2(x/2) then give v and a from the same half-angle pair.
    // The second half is the mirror image of the first (s(t) = 1 - s(1 - t), exact for t >= 1/2),
    // which keeps the angle in [0, pi/4], where sin and cos are fastest, and makes s(1) = 1.
    const bool mirrored = t > 0.5;
    const double half = 0.5 * pi * (mirrored ? 1.0 - t : t);
    const auto [h, c] = detail::quarter_sincos(half);
    const double s = h * h;                               // eq. 2
    const double v = pi * h * c;                          // eq. 3: (pi/2) cos(pi t - pi/2)
    const double a = 0.5 * pi * pi * (1.0 - 2.0 * h * h); // d/dt of eq. 3: (pi^2/2) cos(pi t)
    return mirrored ? TimingSample{1.0 - s, v, -a} : TimingSample{s, v, a};
}

} // namespace mp
