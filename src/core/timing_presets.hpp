// Named easing presets: the CSS ease family and Robert Penner's easing equations, as profiles of
// one span (t in [0, 1] -> s, with s(0) = 0 and s(1) = 1 exactly). Formulas (f is a family's "in"
// curve; "out" and "in-out" are built from it the way Penner's equations are):
//   in:      s = f(t)
//   out:     s = 1 - f(1 - t)
//   in-out:  s = f(2t) / 2 for t < 1/2, 1 - f(2 - 2t) / 2 otherwise
//   quad  f = u^2      cubic f = u^3      quart f = u^4      quint f = u^5
//   sine  f = 1 - cos(pi u / 2)
//   expo  f = 2^(10u - 10), f(0) = 0 (Penner's: the curve starts 2^-10 above 0, and in-expo and
//         in-out-expo step by that at t = 0, out-expo at t = 1)
//   circ  f = 1 - sqrt(1 - u^2) (vertical at u = 1: v is infinite at the end of in-circ, the
//         start of out-circ and the middle of in-out-circ)
//   back  f = (c + 1) u^3 - c u^2 with c = 1.70158 (in, out), c = 1.70158 * 1.525 (in-out):
//         undershoots to about -0.1 (in-out: -0.1 at each end)
//   elastic f = -2^(10u - 10) sin((10u - 10 - q) w) with q w = pi / 2: w = 2 pi / 3 (in, out),
//         w = 2 pi / 4.5 (in-out); f(0) = 0; overshoots
//   bounce  f = 1 - b(1 - u) with Penner's out-bounce b: four parabolas of curvature 2 * 7.5625
//         meeting the line s = 1 at 1/2.75, 2/2.75, 2.5/2.75 and 1: b(x) = 7.5625 (x - c)^2 + h,
//         (c, h) = (0, 0), (1.5/2.75, 0.75), (2.25/2.75, 0.9375), (2.625/2.75, 0.984375)
//   CSS ease = cubic-bezier(0.25, 0.1, 0.25, 1), ease-in = (0.42, 0, 1, 1),
//       ease-out = (0, 0, 0.58, 1), ease-in-out = (0.42, 0, 0.58, 1) (the exact solver of
//       timing.hpp)
// v and a are the closed-form derivatives. Cost: at most one pow/exp2, sin/cos or sqrt.
#pragma once

#include <optional>
#include <string_view>

namespace mp {

struct TimingSample;

enum class Preset {
    ease,
    ease_in,
    ease_out,
    ease_in_out,
    in_quad,
    out_quad,
    in_out_quad,
    in_cubic,
    out_cubic,
    in_out_cubic,
    in_quart,
    out_quart,
    in_out_quart,
    in_quint,
    out_quint,
    in_out_quint,
    in_sine,
    out_sine,
    in_out_sine,
    in_expo,
    out_expo,
    in_out_expo,
    in_circ,
    out_circ,
    in_out_circ,
    in_back,
    out_back,
    in_out_back,
    in_elastic,
    out_elastic,
    in_out_elastic,
    in_bounce,
    out_bounce,
    in_out_bounce,
};
inline constexpr int preset_count = 34;

// "ease", "ease-in", "ease-out", "ease-in-out", "in-quad", "out-quad", "in-out-quad", ...
std::string_view to_string(Preset preset);
std::optional<Preset> preset_from_string(std::string_view name);
// Every name, comma-separated, for error messages.
std::string_view preset_names();

TimingSample evaluate(Preset preset, double t);

} // namespace mp
