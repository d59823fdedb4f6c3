// The named presets of timing_presets.hpp: each family's "in" curve f(u) with f' and f'', and the
// out / in-out constructions of Penner's equations built from it.
#include "timing.hpp"
#include "timing_cubic_bezier.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace mp {

namespace {

constexpr std::array<std::string_view, preset_count> names{
    "ease",           "ease-in",   "ease-out",   "ease-in-out",   "in-quad",    "out-quad",
    "in-out-quad",    "in-cubic",  "out-cubic",  "in-out-cubic",  "in-quart",   "out-quart",
    "in-out-quart",   "in-quint",  "out-quint",  "in-out-quint",  "in-sine",    "out-sine",
    "in-out-sine",    "in-expo",   "out-expo",   "in-out-expo",   "in-circ",    "out-circ",
    "in-out-circ",    "in-back",   "out-back",   "in-out-back",   "in-elastic", "out-elastic",
    "in-out-elastic", "in-bounce", "out-bounce", "in-out-bounce",
};

// f, f', f'' of a family's "in" curve at u in [0, 1].
struct Base {
    double f, df, ddf;
};

enum class Family { quad, cubic, quart, quint, sine, expo, circ, back, elastic, bounce };
enum class Shape { in, out, in_out };

Base power(double u, int n) {
    // u^n, n u^(n-1), n (n-1) u^(n-2) for n = 2..5 by repeated products (exact for small n).
    double p[6] = {1.0, u, u * u, u * u * u, u * u * u * u, u * u * u * u * u};
    return {p[n], n * p[n - 1], n * (n - 1) * p[n - 2]};
}

Base bounce_out(double x) {
    // Penner's out-bounce: b(x) = n1 (x - c)^2 + h on four pieces.
    constexpr double n1 = 7.5625, d1 = 2.75;
    double c = 0.0, h = 0.0;
    if (x < 1.0 / d1) {
        c = 0.0, h = 0.0;
    } else if (x < 2.0 / d1) {
        c = 1.5 / d1, h = 0.75;
    } else if (x < 2.5 / d1) {
        c = 2.25 / d1, h = 0.9375;
    } else {
        c = 2.625 / d1, h = 0.984375;
    }
    const double w = x - c;
    return {n1 * w * w + h, 2.0 * n1 * w, 2.0 * n1};
}

Base base(Family family, Shape shape, double u) {
    constexpr double pi = std::numbers::pi;
    constexpr double ln2 = std::numbers::ln2;
    switch (family) {
    case Family::quad:
        return power(u, 2);
    case Family::cubic:
        return power(u, 3);
    case Family::quart:
        return power(u, 4);
    case Family::quint:
        return power(u, 5);
    case Family::sine: {
        const double x = 0.5 * pi * u;
        // 1 - cos x = 2 sin^2(x / 2) keeps relative accuracy near u = 0.
        const double h = std::sin(0.5 * x);
        return {2.0 * h * h, 0.5 * pi * std::sin(x), 0.25 * pi * pi * std::cos(x)};
    }
    case Family::expo: {
        if (u == 0.0) return {0.0, 0.0, 0.0};
        const double e = std::exp2(10.0 * u - 10.0);
        const double k = 10.0 * ln2;
        return {e, k * e, k * k * e};
    }
    case Family::circ: {
        const double r2 = (1.0 - u) * (1.0 + u); // 1 - u^2 without cancellation near u = 1
        const double r = std::sqrt(r2);
        return {u * u / (1.0 + r), u / r, 1.0 / (r2 * r)}; // 1 - r = u^2 / (1 + r)
    }
    case Family::back: {
        const double c = shape == Shape::in_out ? 1.70158 * 1.525 : 1.70158;
        return {((c + 1.0) * u - c) * u * u, (3.0 * (c + 1.0) * u - 2.0 * c) * u,
                6.0 * (c + 1.0) * u - 2.0 * c};
    }
    case Family::elastic: {
        if (u == 0.0) return {0.0, 0.0, 0.0};
        const double w = shape == Shape::in_out ? 2.0 * pi / 4.5 : 2.0 * pi / 3.0;
        const double q = shape == Shape::in_out ? 1.125 : 0.75;
        const double e = std::exp2(10.0 * u - 10.0);
        const double phi = (10.0 * u - 10.0 - q) * w;
        const double sn = std::sin(phi), cs = std::cos(phi);
        const double k = 10.0 * ln2, m = 10.0 * w;
        if (u == 1.0)
            return {1.0, -e * (k * sn + m * cs), -e * ((k * k - m * m) * sn + 2 * k * m * cs)};
        return {-e * sn, -e * (k * sn + m * cs), -e * ((k * k - m * m) * sn + 2.0 * k * m * cs)};
    }
    case Family::bounce: {
        const Base b = bounce_out(1.0 - u);
        return {1.0 - b.f, b.df, -b.ddf};
    }
    }
    return {u, 1.0, 0.0};
}

TimingSample shaped(Family family, Shape shape, double t) {
    switch (shape) {
    case Shape::in: {
        const Base b = base(family, shape, t);
        return {t == 1.0 ? 1.0 : b.f, b.df, b.ddf};
    }
    case Shape::out: {
        const Base b = base(family, shape, 1.0 - t);
        return {t == 0.0 ? 0.0 : 1.0 - b.f, b.df, -b.ddf};
    }
    case Shape::in_out:
        if (t < 0.5) {
            const Base b = base(family, shape, 2.0 * t);
            return {0.5 * b.f, b.df, 2.0 * b.ddf};
        } else {
            const Base b = base(family, shape, 2.0 - 2.0 * t);
            return {t == 1.0 ? 1.0 : 1.0 - 0.5 * b.f, b.df, -2.0 * b.ddf};
        }
    }
    return {t, 1.0, 0.0};
}

} // namespace

std::string_view to_string(Preset preset) {
    const auto i = static_cast<std::size_t>(preset);
    return i < names.size() ? names[i] : "?";
}

std::optional<Preset> preset_from_string(std::string_view name) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<Preset>(i);
    return std::nullopt;
}

std::string_view preset_names() {
    static const std::string all = [] {
        std::string out;
        for (std::string_view n : names) {
            if (!out.empty()) out += ", ";
            out += n;
        }
        return out;
    }();
    return all;
}

namespace {

// CSS's four named curves (ease, ease-in, ease-out, ease-in-out, in Preset's order), each solver
// made once (thread-safe statics).
TimingSample css_curve(Preset preset, double t) {
    static constexpr std::array<CubicBezierProfile, 4> curves{{{0.25, 0.1, 0.25, 1.0},
                                                               {0.42, 0.0, 1.0, 1.0},
                                                               {0.0, 0.0, 0.58, 1.0},
                                                               {0.42, 0.0, 0.58, 1.0}}};
    static const std::array<CubicBezierSolver, 4> solvers = [] {
        std::array<CubicBezierSolver, 4> out;
        for (std::size_t i = 0; i < out.size(); ++i)
            out[i] = CubicBezierSolver(curves[i].x1, curves[i].x2);
        return out;
    }();
    const auto i = static_cast<std::size_t>(preset);
    return solvers[i].evaluate(curves[i], t);
}

} // namespace

TimingSample evaluate(Preset preset, double t) {
    t = clamp_unit(t);
    if (preset <= Preset::ease_in_out) return css_curve(preset, t);
    // The Penner presets come in threes (in, out, in-out) in the order of Family.
    const int index = static_cast<int>(preset) - static_cast<int>(Preset::in_quad);
    const auto family = static_cast<Family>(index / 3);
    const auto shape = static_cast<Shape>(index % 3);
    return shaped(family, shape, t);
}

} // namespace mp
