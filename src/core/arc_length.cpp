// Arc length s <-> curve parameter (section 1.3, step 2: "determine u such that L_arc(u) = s(t)").
// docs/arc-length.md explains the method, its accuracy and its cost.
#include "arc_length.hpp"

#include "gauss_legendre.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mp {

std::string_view to_string(ArcLengthMethod m) {
    switch (m) {
    case ArcLengthMethod::exact:
        return "exact";
    case ArcLengthMethod::table:
        return "table";
    }
    return "unknown";
}

std::optional<ArcLengthMethod> arc_length_method_from_string(std::string_view name) {
    if (name == "exact") return ArcLengthMethod::exact;
    if (name == "table") return ArcLengthMethod::table;
    return std::nullopt;
}

namespace {

using Knot = detail::ArcLengthKnot;
using Derivative = detail::ArcLengthDerivative;
using Complex = std::complex<double>;

// ---------------------------------------------------------------------------------------------
// Quadrature

constexpr auto gl8 = gauss_legendre::half_rule<double, 8>();
constexpr auto gl2 = gauss_legendre::half_rule<double, 2>();

// An interval is accepted when every singularity of the speed lies outside the Bernstein ellipse
// E_rho of the interval with rho >= min_rho: the 8-point rule's error then falls like
// rho^-16 <= 1e-17 and, measured against a long double reference, stays at the rounding level
// (about 3e-16 of the segment length; docs/arc-length.md). rho = 9 was enough for the rule; 12
// lets the direct interpolant of almost every interval of a smooth curve pass its test (98-100 %
// of the length on the benchmark curves, against 63-86 % at 9) for about 10 % more knots.
constexpr double min_rho = 12.0;
// A root of P'(u) closer than this to the real axis is treated as a real root: a cusp, where the
// speed has a kink. The interval is split there; the speed is analytic on both sides, and the
// difference between |u - x| and |u - x - i eps| integrates to about eps^2 (1e-18).
constexpr double real_root_tolerance = 1e-9;
// Intervals are never split below this width in u (a guard; the ellipse test stops far earlier
// except for a near-cusp at about real_root_tolerance from the real axis).
constexpr double min_interval_width = 0x1p-48;

// |P'(u)|.
struct Speed {
    glm::dvec2 da, db, dc;
    explicit Speed(const Derivative& d) : da(d.da), db(d.db), dc(d.dc) {}
    double operator()(double u) const {
        const glm::dvec2 d = (da * u + db) * u + dc;
        return std::sqrt(d.x * d.x + d.y * d.y);
    }
};

// Gauss-Legendre on [lo, hi] (either order). Most of a lookup's time is spent here, so on x86-64
// the symmetric node pairs go through SSE2 two at a time (std::sqrt cannot be vectorized by the
// compiler: it may set errno). Both paths compute the same sums in the same order.
template <std::size_t Half>
double integrate(const Speed& f, const gauss_legendre::HalfRule<double, Half>& rule, double lo,
                 double hi) {
    const double mid = 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo);
#if defined(__SSE2__)
    const __m128d ax = _mm_set1_pd(f.da.x), ay = _mm_set1_pd(f.da.y);
    const __m128d bx = _mm_set1_pd(f.db.x), by = _mm_set1_pd(f.db.y);
    const __m128d cx = _mm_set1_pd(f.dc.x), cy = _mm_set1_pd(f.dc.y);
    const __m128d m = _mm_set1_pd(mid);
    __m128d sum = _mm_setzero_pd();
    for (std::size_t j = 0; j < Half; ++j) {
        const double offset = half * rule.x[j];
        const __m128d u = _mm_add_pd(m, _mm_set_pd(offset, -offset));
        const __m128d x = _mm_add_pd(_mm_mul_pd(_mm_add_pd(_mm_mul_pd(ax, u), bx), u), cx);
        const __m128d y = _mm_add_pd(_mm_mul_pd(_mm_add_pd(_mm_mul_pd(ay, u), by), u), cy);
        const __m128d speed = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)));
        sum = _mm_add_pd(sum, _mm_mul_pd(_mm_set1_pd(rule.w[j]), speed));
    }
    const double total = _mm_cvtsd_f64(sum) + _mm_cvtsd_f64(_mm_unpackhi_pd(sum, sum));
    return total * half;
#else
    double sum_lo = 0.0;
    double sum_hi = 0.0;
    for (std::size_t j = 0; j < Half; ++j) {
        const double offset = half * rule.x[j];
        sum_lo += rule.w[j] * f(mid - offset);
        sum_hi += rule.w[j] * f(mid + offset);
    }
    return (sum_lo + sum_hi) * half;
#endif
}

// The last element e of the sorted run [first, first + count) with key(e) <= x, given
// key(*first) <= x and count >= 1. Branch-free (the select compiles to a conditional move):
// random lookups would otherwise pay a mispredicted branch per halving.
template <class T, class Key>
const T* last_not_above(const T* first, std::size_t count, double x, Key key) {
    while (count > 1) {
        const std::size_t half = count / 2;
        first = key(first[half]) <= x ? first + half : first;
        count -= half;
    }
    return first;
}

// Neumaier's compensated sum: `sum + carry` is the running total to about one rounding, however
// many terms (Kahan's version loses that when a term is larger than the sum).
struct CompensatedSum {
    double sum = 0.0;
    double carry = 0.0;
    void add(double x) {
        const double t = sum + x;
        carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
        sum = t;
    }
    double value() const { return sum + carry; }
};

// ---------------------------------------------------------------------------------------------
// Where the speed is not analytic.
//
// P'(u) as a complex quadratic z(u) = A u^2 + B u + C (x + i y) has roots r1, r2, and for real u
//   |P'(u)| = |A| |u - r1| |u - r2|,
// so the speed's only singularities are r1, r2 and their conjugates (branch points of
// |u - r| = sqrt((u - r)(u - conj r))). A real root is a kink of the speed (a cusp of the curve),
// and only one where it lies inside the segment. When r2 = conj(r1) (collinear control points)
// |u - r1| |u - r2| = (u - r1)(u - conj r1) is a polynomial and there is no singularity at all.
struct Singularities {
    std::array<double, 2> kinks{}; // real roots inside (0, 1), ascending
    int kink_count = 0;
    std::array<Complex, 2> poles{}; // complex roots that limit the rule's convergence
    int pole_count = 0;
    // Every finite root, wherever it lies: 1 / f has a pole at each, so each one also bounds the
    // convergence of u(s)'s series (even where f itself is a polynomial).
    std::array<Complex, 2> zeros{};
    int zero_count = 0;
};

// |z|, sqrt(z) and x / y without the library's care for infinities and NaNs (hypot, csqrt and
// __divdc3 took a fifth of the build's time). The operands are finite and small: the derivative's
// coefficients are scaled into [1, 2), so the discriminant and q below stay under 100 in
// magnitude. Only a division by a tiny a can overflow; such a root lies far beyond any interval
// and is dropped as not finite.
double magnitude(Complex z) {
    return std::sqrt(z.real() * z.real() + z.imag() * z.imag());
}

Complex principal_sqrt(Complex z) {
    const double t = std::sqrt(0.5 * (magnitude(z) + std::abs(z.real())));
    if (t == 0.0) return {0.0, 0.0};
    const double other = 0.5 * z.imag() / t;
    return z.real() >= 0.0 ? Complex(t, other)
                           : Complex(std::abs(other), std::copysign(t, z.imag()));
}

Complex quotient(Complex x, Complex y) {
    const double norm = y.real() * y.real() + y.imag() * y.imag();
    if (!(norm > 0.0)) return {std::numeric_limits<double>::infinity(), 0.0};
    const double inv = 1.0 / norm;
    return {(x.real() * y.real() + x.imag() * y.imag()) * inv,
            (x.imag() * y.real() - x.real() * y.imag()) * inv};
}

Singularities find_singularities(const Derivative& d) {
    const Complex a(d.da.x, d.da.y);
    const Complex b(d.db.x, d.db.y);
    const Complex c(d.dc.x, d.dc.y);
    std::array<Complex, 2> roots{};
    int count = 0;
    if (a != 0.0) {
        // The stable form: q = -(b + sign sqrt(b^2 - 4ac)) / 2 with the sign that avoids
        // cancellation, r1 = q / a, r2 = c / q.
        Complex disc = principal_sqrt(b * b - 4.0 * a * c);
        if (std::real(std::conj(b) * disc) < 0.0) disc = -disc;
        const Complex q = -0.5 * (b + disc);
        roots[0] = quotient(q, a);
        roots[1] = q != 0.0 ? quotient(c, q) : Complex(0.0);
        count = 2;
    } else if (b != 0.0) {
        roots[0] = -c / b;
        count = 1;
    }
    Singularities out;
    for (int k = 0; k < count; ++k) {
        const Complex r = roots[static_cast<std::size_t>(k)];
        if (std::isfinite(r.real()) && std::isfinite(r.imag())) {
            out.zeros[static_cast<std::size_t>(out.zero_count++)] = r;
        }
    }
    if (count == 2) {
        const Complex r1 = roots[0];
        const Complex r2 = roots[1];
        const double size = std::max({1.0, magnitude(r1), magnitude(r2)});
        if (std::abs(r1.imag()) > real_root_tolerance * size &&
            magnitude(r2 - std::conj(r1)) <= real_root_tolerance * size) {
            return out; // a conjugate pair: the speed is a polynomial
        }
    }
    for (int k = 0; k < count; ++k) {
        const Complex r = roots[static_cast<std::size_t>(k)];
        if (!std::isfinite(r.real()) || !std::isfinite(r.imag())) continue;
        if (std::abs(r.imag()) <= real_root_tolerance * std::max(1.0, std::abs(r.real()))) {
            if (r.real() > 0.0 && r.real() < 1.0) {
                out.kinks[static_cast<std::size_t>(out.kink_count++)] = r.real();
            }
        } else {
            out.poles[static_cast<std::size_t>(out.pole_count++)] = r;
        }
    }
    if (out.kink_count == 2) {
        if (out.kinks[0] > out.kinks[1]) std::swap(out.kinks[0], out.kinks[1]);
        if (out.kinks[0] == out.kinks[1]) out.kink_count = 1;
    }
    return out;
}

// Whether z lies outside the Bernstein ellipse E_rho of [lo, hi] (foci lo and hi, semi-axes
// (rho + 1/rho) h / 2 and (rho - 1/rho) h / 2 for the half-width h).
bool outside_ellipse(Complex z, double lo, double hi) {
    constexpr double semi_major = 0.5 * (min_rho + 1.0 / min_rho);
    constexpr double semi_minor = 0.5 * (min_rho - 1.0 / min_rho);
    const double half = 0.5 * (hi - lo);
    const double x = (z.real() - 0.5 * (lo + hi)) / (semi_major * half);
    const double y = z.imag() / (semi_minor * half);
    return x * x + y * y >= 1.0;
}

// The largest u in [lo, hi] (0 <= start <= lo) with L(start .. u) < target, to the last bit, or
// lo. The midpoint is taken in the bit patterns of the doubles (ordered like the values for
// u >= 0), so it takes at most 64 halvings however close to 0 the answer lies. For s1 < s2 every
// halving that sends s1 right sends s2 right too (the residual L - target is smaller for s2 at
// the same point), so over a fixed bracket the result is monotone in target. Cost: one 8-point
// quadrature per halving.
double bisect_monotone(const Speed& f, double start, double lo, double hi, double target) {
    auto lo_bits = std::bit_cast<std::uint64_t>(lo);
    auto hi_bits = std::bit_cast<std::uint64_t>(hi);
    while (hi_bits - lo_bits > 1) {
        const std::uint64_t mid_bits = lo_bits + (hi_bits - lo_bits) / 2;
        const double mid = std::bit_cast<double>(mid_bits);
        if (integrate(f, gl8, start, mid) < target) {
            lo_bits = mid_bits;
        } else {
            hi_bits = mid_bits;
        }
    }
    return std::bit_cast<double>(lo_bits);
}

// The part of a degenerate interval next to an end where the speed vanishes that is solved by
// bisection (bisect_monotone), as a fraction of the interval's width.
constexpr double vanishing_end_fraction = 0x1p-20;

// ---------------------------------------------------------------------------------------------
// Building

void set_interval_widths(std::vector<Knot>& knots, std::size_t first) {
    for (std::size_t k = first; k + 1 < knots.size(); ++k) {
        const double ds = knots[k + 1].s - knots[k].s;
        knots[k].inv_ds = ds > 0.0 ? 1.0 / ds : 0.0;
    }
}

// 1 / speed, capped so that a vanishing speed gives a huge but finite slope (0 * cap stays 0).
double inverse_speed(double speed) {
    return speed > 1e-300 ? 1.0 / speed : 1e300;
}

// du/ds = 1 / f and d2u/ds2 = -f_u / f^3 at a knot, with f_u = (P' . P'') / f.
void set_guess_slopes(const Derivative& d, Knot& knot) {
    const Knot slopes = detail::exact_knot_at(d, knot.u);
    knot.inv_speed = slopes.inv_speed;
    knot.bend = slopes.bend;
}

// A straight segment (a = b = 0) runs at constant speed: one interval, an exact linear inverse.
bool is_straight(const Derivative& d) {
    return d.da == glm::dvec2(0.0) && d.db == glm::dvec2(0.0);
}

// Whether the speed is bounded away from 0 at both knots of an interval: the first guess's slope
// ds / f stays within three widths at each end. Where it does not, the polish splits off a sliver
// at that end and the interval has no direct interpolant.
bool regular_interval(const Knot& k, const Knot& next) {
    const double width = next.u - k.u;
    const double ds = next.s - k.s;
    return ds * k.inv_speed <= 3.0 * width && ds * next.inv_speed <= 3.0 * width;
}

// Appends knots u = 0 .. 1 of one segment for the exact method; returns the segment's length.
double append_exact_knots(const Derivative& d, std::vector<Knot>& knots) {
    const std::size_t first = knots.size();
    const Speed f(d);
    knots.push_back({0.0, 0.0});
    if (is_straight(d)) {
        // One interval; its length and inverse are exact.
        const double length = std::hypot(d.dc.x, d.dc.y);
        knots.push_back({1.0, length, 0.0, inverse_speed(length)});
        knots[first].inv_ds = length > 0.0 ? 1.0 / length : 0.0;
        knots[first].inv_speed = inverse_speed(length);
        return length;
    }
    const Singularities sing = find_singularities(d);
    std::array<double, 4> breaks{};
    int break_count = 0;
    breaks[static_cast<std::size_t>(break_count++)] = 0.0;
    for (int k = 0; k < sing.kink_count; ++k) {
        breaks[static_cast<std::size_t>(break_count++)] = sing.kinks[static_cast<std::size_t>(k)];
    }
    breaks[static_cast<std::size_t>(break_count++)] = 1.0;

    CompensatedSum s;
    // Depth-first bisection, left half first, so accepted intervals come out in order. The stack
    // holds at most one pending right half per level.
    // Left uninitialized: zeroing it took 5 % of the build.
    struct Pending {
        double lo, hi;
    };
    std::array<Pending, 64> stack;
    for (int piece = 0; piece + 1 < break_count; ++piece) {
        std::size_t top = 0;
        stack[top++] = {breaks[static_cast<std::size_t>(piece)],
                        breaks[static_cast<std::size_t>(piece) + 1]};
        while (top > 0) {
            const auto [lo, hi] = stack[--top];
            bool accept = true;
            for (int j = 0; j < sing.pole_count; ++j) {
                accept = accept && outside_ellipse(sing.poles[static_cast<std::size_t>(j)], lo, hi);
            }
            accept = accept || hi - lo <= min_interval_width || top + 2 > stack.size();
            if (accept) {
                s.add(integrate(f, gl8, lo, hi));
                knots.push_back({hi, s.value()});
            } else {
                const double mid = 0.5 * (lo + hi);
                stack[top++] = {mid, hi};
                stack[top++] = {lo, mid};
            }
        }
    }
    knots.back().u = 1.0;
    for (std::size_t k = first; k < knots.size(); ++k) {
        set_guess_slopes(d, knots[k]);
    }
    set_interval_widths(knots, first);
    return knots.back().s;
}

// The paper's table (section 1.3): samples at u = j * resolution (the last one at u = 1), the
// distance at each by summed chords. Returns the segment's (chord) length.
double append_table_samples(const CubicSegment& seg, double resolution, int steps,
                            std::vector<double>& samples) {
    CompensatedSum s;
    glm::dvec2 prev = seg.position(0.0);
    samples.push_back(0.0);
    for (int j = 1; j <= steps; ++j) {
        const glm::dvec2 p = seg.position(j == steps ? 1.0 : j * resolution);
        const glm::dvec2 chord = p - prev;
        const double square = chord.x * chord.x + chord.y * chord.y;
        // hypot only where the square underflows (chords below 1e-145): it is much slower.
        s.add(square > 1e-290 ? std::sqrt(square) : std::hypot(chord.x, chord.y));
        prev = p;
        samples.push_back(s.value());
    }
    return samples.back();
}

Derivative derivative_of(const CubicSegment& seg) {
    Derivative d{3.0 * seg.a, 2.0 * seg.b, seg.c};
    const double largest = std::max({std::abs(d.da.x), std::abs(d.da.y), std::abs(d.db.x),
                                     std::abs(d.db.y), std::abs(d.dc.x), std::abs(d.dc.y)});
    if (largest > 0.0 && std::isfinite(largest)) {
        const int exponent = std::clamp(std::ilogb(largest), -1000, 1000);
        d.scale = std::ldexp(1.0, -exponent);
        d.unscale = std::ldexp(1.0, exponent);
        d.da *= d.scale;
        d.db *= d.scale;
        d.dc *= d.scale;
    }
    return d;
}

// Whether the interval [k, next] of a segment with derivative d has a direct interpolant, built
// into `out`: the interval must be regular (the same test solve_exact uses for its degenerate
// path), no zero of P' (real or complex, inside the segment or not) within the interval's
// rho = min_rho ellipse, and the interpolant's own check must pass. About 0.7 us: two Taylor
// series and the coefficients.
bool has_direct_interpolant(const Derivative& d, const Knot& k, const Knot& next,
                            detail::DirectInterpolant& out) {
    const double width = next.u - k.u;
    const double ds = next.s - k.s;
    if (!(ds > 0.0 && regular_interval(k, next))) return false;
    const Singularities sing = find_singularities(d);
    for (int j = 0; j < sing.zero_count; ++j) {
        if (!outside_ellipse(sing.zeros[static_cast<std::size_t>(j)], k.u, next.u)) return false;
    }
    return detail::make_direct_interpolant(detail::u_taylor(d.da, d.db, d.dc, k.u),
                                           detail::u_taylor(d.da, d.db, d.dc, next.u), width, ds,
                                           out);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// First-guess data at a knot

detail::ArcLengthKnot detail::exact_knot_at(const ArcLengthDerivative& d, double u) {
    const glm::dvec2 v = (d.da * u + d.db) * u + d.dc;
    const glm::dvec2 w = 2.0 * d.da * u + d.db;
    const double speed = std::sqrt(v.x * v.x + v.y * v.y);
    ArcLengthKnot knot;
    knot.u = u;
    knot.inv_speed = speed > 1e-300 ? 1.0 / speed : 1e300;
    // -f_u / f^3 = -(P' . P'') / f^4. Below 1e-70 the fourth power of 1 / f would overflow (it did
    // for speeds under 1e-77: the bend became infinite or NaN); there the guess drops the
    // curvature anyway (solve_exact caps the slope), so 0 is stored as where the speed vanishes.
    // Above it |P' . P''| / f^4 <= |P''| / f^3 <= 2e210 |P''|: finite.
    if (speed > 1e-70) {
        const double inv = knot.inv_speed;
        knot.bend = -(v.x * w.x + v.y * w.y) * (inv * inv) * (inv * inv);
    }
    return knot;
}

// ---------------------------------------------------------------------------------------------
// ArcLengthTable

ArcLengthTable::ArcLengthTable(const Curve& curve, ArcLengthOptions options) : m_options(options) {
    assert((options.method == ArcLengthMethod::exact ||
            (options.resolution > 0.0 && options.resolution <= 1.0)) &&
           "table resolution in (0, 1]");
    const auto n = static_cast<std::size_t>(curve.segment_count());
    m_local_start.assign(n, 0.0);
    const std::size_t blocks = (n + block_size - 1) / block_size;
    m_block_start.assign(blocks, 0.0);
    m_block_length.assign(blocks, 0.0);
    m_segment_length.assign(n, 0.0);
    m_runs.assign(n, {});
    if (options.method == ArcLengthMethod::table) {
        m_table_steps = arc_length_table_steps(options.resolution);
        const auto per_segment = static_cast<std::size_t>(m_table_steps) + 1;
        m_samples.reserve(n * per_segment);
        for (std::size_t i = 0; i < n; ++i) {
            m_runs[i] = {static_cast<int>(m_samples.size()), static_cast<int>(per_segment)};
            m_segment_length[i] = append_table_samples(
                curve.segment(static_cast<int>(i)), options.resolution, m_table_steps, m_samples);
        }
    } else {
        m_derivatives.resize(n);
        // About 6 knots per segment on clicked paths; more only near cusps.
        m_knots.reserve(n * 8);
        for (std::size_t i = 0; i < n; ++i) {
            const Derivative d = derivative_of(curve.segment(static_cast<int>(i)));
            m_derivatives[i] = d;
            const std::size_t before = m_knots.size();
            m_segment_length[i] = append_exact_knots(d, m_knots) * d.unscale;
            m_runs[i] = {static_cast<int>(before), static_cast<int>(m_knots.size() - before)};
        }
        m_live_knots = m_knots.size();
        m_direct.reset(m_knots.size());
        m_knot_cells.resize(n * (knot_cells + 1));
        for (std::size_t i = 0; i < n; ++i)
            index_knots(static_cast<int>(i));
    }
    update_prefix_sums(0, static_cast<int>(n) - 1);
}

void ArcLengthTable::update_prefix_sums(int first, int last) {
    const int n = segment_count();
    if (n == 0) {
        m_total = 0.0;
        return;
    }
    for (int b = first / block_size; b <= last / block_size; ++b) {
        CompensatedSum s;
        for (int i = b * block_size; i < std::min(n, (b + 1) * block_size); ++i) {
            m_local_start[static_cast<std::size_t>(i)] = s.value();
            s.add(m_segment_length[static_cast<std::size_t>(i)]);
        }
        m_block_length[static_cast<std::size_t>(b)] = s.value();
    }
    CompensatedSum total;
    for (std::size_t b = 0; b < m_block_start.size(); ++b) {
        m_block_start[b] = total.value();
        total.add(m_block_length[b]);
    }
    m_total = total.value();
}

void ArcLengthTable::rebuild_range(const Curve& curve, int first, int last) {
    if (m_options.method == ArcLengthMethod::table) {
        // Every segment has the same number of samples: rewrite them in place.
        std::vector<double> fresh;
        for (int i = first; i <= last; ++i) {
            const auto k = static_cast<std::size_t>(i);
            fresh.clear();
            m_segment_length[k] =
                append_table_samples(curve.segment(i), m_options.resolution, m_table_steps, fresh);
            std::copy(fresh.begin(), fresh.end(),
                      m_samples.begin() + static_cast<std::ptrdiff_t>(m_runs[k].first));
        }
        return;
    }
    std::vector<Knot> fresh;
    for (int i = first; i <= last; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Derivative d = derivative_of(curve.segment(i));
        m_derivatives[k] = d;
        fresh.clear();
        m_segment_length[k] = append_exact_knots(d, fresh) * d.unscale;
        KnotRun& run = m_runs[k];
        const int count = static_cast<int>(fresh.size());
        m_live_knots += fresh.size();
        m_live_knots -= static_cast<std::size_t>(run.count);
        if (count > run.count) {
            // Does not fit: move the run to the end, leaving a hole where it was.
            run.first = static_cast<int>(m_knots.size());
            m_knots.insert(m_knots.end(), fresh.begin(), fresh.end());
            m_direct.grow(m_knots.size());
        } else {
            std::copy(fresh.begin(), fresh.end(),
                      m_knots.begin() + static_cast<std::ptrdiff_t>(run.first));
            m_direct.forget(static_cast<std::size_t>(run.first), fresh.size());
        }
        run.count = count;
        index_knots(i);
    }
    // Holes never take more than the live knots: compacting costs O(total) but happens at most
    // once per that many moved knots.
    if (m_knots.size() > 2 * m_live_knots + 64) compact_knots();
}

void ArcLengthTable::compact_knots() {
    std::vector<Knot> packed;
    packed.reserve(m_live_knots);
    detail::DirectInterpolantCache direct;
    direct.reset(m_live_knots);
    for (KnotRun& run : m_runs) {
        const auto begin = m_knots.begin() + static_cast<std::ptrdiff_t>(run.first);
        direct.copy_slots(m_direct, static_cast<std::size_t>(run.first), packed.size(),
                          static_cast<std::size_t>(run.count));
        run.first = static_cast<int>(packed.size());
        packed.insert(packed.end(), begin, begin + run.count);
    }
    m_knots = std::move(packed);
    m_direct = std::move(direct);
}

void ArcLengthTable::update_segments(const Curve& curve, SegmentRange range) {
    assert(curve.segment_count() == segment_count() && "update keeps the segment count");
    const int first = std::max(range.first, 0);
    const int last = std::min(range.last, segment_count() - 1);
    if (first > last) return;
    rebuild_range(curve, first, last);
    update_prefix_sums(first, last);
}

double ArcLengthTable::segment_start(int i) const {
    assert(i >= 0 && i < segment_count() && "segment index in range");
    const auto k = static_cast<std::size_t>(i);
    return m_block_start[k / block_size] + m_local_start[k];
}

namespace {

// The index cell of distance r >= 0 (knot_cells of them): the same expression at build and
// lookup, so that it is monotone in r across both.
int knot_cell(double r, double cells_per_s, int cells) {
    return static_cast<int>(std::min(r * cells_per_s, static_cast<double>(cells - 1)));
}

} // namespace

void ArcLengthTable::index_knots(int i) {
    KnotRun& run = m_runs[static_cast<std::size_t>(i)];
    const Knot* first = m_knots.data() + run.first;
    const double length = first[run.count - 1].s;
    run.cells_per_s = length > 0.0 ? knot_cells / length : 0.0;
    // A subnormal length would make it infinite (and 0 * inf NaN): one cell then, the whole run.
    if (!std::isfinite(run.cells_per_s)) run.cells_per_s = 0.0;
    std::uint16_t* cells = m_knot_cells.data() + static_cast<std::size_t>(i) * (knot_cells + 1);
    // cells[c + 1] = the last interval start with cell <= c; cells[0] = 0. Since knot_cell is
    // monotone, a knot whose cell is below r's has s < r, and a knot with s <= r has a cell at
    // most r's: the answer lies in [cells[c], cells[c + 1]].
    assert(run.count - 1 <= 65535 && "knot offsets fit the index");
    cells[0] = 0;
    int c = 0; // cells[0 .. c] are final
    std::uint16_t last = 0;
    for (int k = 1; k + 1 < run.count; ++k) {
        const int cell = knot_cell(first[k].s, run.cells_per_s, knot_cells);
        for (; c < cell; ++c)
            cells[c + 1] = last;
        last = static_cast<std::uint16_t>(k);
    }
    for (; c < knot_cells; ++c)
        cells[c + 1] = last;
}

const ArcLengthTable::Knot* ArcLengthTable::find_interval(int i, double r) const {
    const KnotRun run = m_runs[static_cast<std::size_t>(i)];
    const Knot* first = m_knots.data() + run.first;
    const std::uint16_t* cells =
        m_knot_cells.data() + static_cast<std::size_t>(i) * (knot_cells + 1);
    const int c = knot_cell(r, run.cells_per_s, knot_cells);
    const int lo = cells[c];
    // The knot at lo starts at or before r (the index's promise; first->s = 0 <= r for lo = 0).
    return last_not_above(first + lo, static_cast<std::size_t>(cells[c + 1] - lo + 1), r,
                          [](const Knot& k) { return k.s; });
}

const detail::DirectInterpolant*
ArcLengthTable::direct_interpolant(int i, const Knot& k, detail::DirectInterpolant& scratch) const {
    const auto slot = static_cast<std::size_t>(&k - m_knots.data());
    switch (m_direct.state(slot)) {
    case detail::DirectInterpolantCache::State::ready:
        return &m_direct.value(slot);
    case detail::DirectInterpolantCache::State::polished:
        return nullptr;
    case detail::DirectInterpolantCache::State::unknown:
    case detail::DirectInterpolantCache::State::claimed:
        break;
    }
    // Built here, the same bits whoever builds it; published unless another thread is at it.
    const Knot& next = *(&k + 1);
    const bool built =
        has_direct_interpolant(m_derivatives[static_cast<std::size_t>(i)], k, next, scratch);
    m_direct.publish(slot, built ? &scratch : nullptr);
    return built ? &scratch : nullptr;
}

double ArcLengthTable::solve_exact(int i, double r, bool allow_direct) const {
    const Knot& k = *find_interval(i, r);
    const Knot& next = *(&k + 1);
    const Derivative& d = m_derivatives[static_cast<std::size_t>(i)];
    const Speed f(d);
    const double width = next.u - k.u;
    const double ds = next.s - k.s;
    if (!(ds > 0.0)) return k.u;
    // Solve L(k.u .. u) = target for u in [k.u, next.u].
    const double target = std::clamp(r - k.s, 0.0, ds);
    // A straight segment runs at constant speed: the linear inverse is exact.
    if (is_straight(d)) {
        return std::min(k.u + (target * k.inv_ds) * width, next.u);
    }
    if (allow_direct) {
        detail::DirectInterpolant scratch;
        if (const detail::DirectInterpolant* direct = direct_interpolant(i, k, scratch)) {
            // Exact to rounding on this interval (its build checked): no polish.
            return std::clamp(k.u + width * detail::direct_value(*direct, target * k.inv_ds), k.u,
                              next.u);
        }
    }
    // Distances below this are far under one rounding of r.
    const double tolerance = 0x1p-56 * next.s;

    // First guess: the quintic Hermite interpolant of u(s) on the interval, in sigma in [0, 1]
    // (the fraction of ds), from u' = ds / f and u'' = ds^2 (-f_u / f^3) at both ends.
    const double sigma = target * k.inv_ds;
    double m0 = ds * k.inv_speed;
    double m1 = ds * next.inv_speed;
    double c0 = ds * ds * k.bend;
    double c1 = ds * ds * next.bend;
    // Where the result must land when an end's sliver is split off below.
    double floor_u = k.u;
    double ceiling_u = next.u;
    if (!regular_interval(k, next)) {
        // The speed (nearly) vanishes at an end of this interval. Next to that end s grows like
        // (u - end)^2, so the tolerance on s leaves u uncertain by tolerance / f, far more than
        // its rounding: answers for nearby s stepped back by up to 2.4e-10 in u. So the sliver
        // of 2^-20 of the width at such an end is split off at a point that does not depend on
        // s, and s inside it is solved by bisection on the residual's sign, monotone by
        // construction; the rest (speed at least ~2^-20 of its scale) goes to the loop below,
        // its result kept on its side of the split.
        const double sliver = vanishing_end_fraction * width;
        if (m0 > 3.0 * width) {
            const double split = k.u + sliver;
            if (target <= integrate(f, gl8, k.u, split))
                return bisect_monotone(f, k.u, k.u, split, target);
            floor_u = split;
        }
        if (m1 > 3.0 * width) {
            const double split = next.u - sliver;
            if (target >= integrate(f, gl8, k.u, split))
                return bisect_monotone(f, k.u, split, next.u, target);
            ceiling_u = split;
        }
        // The guess is poor but finite here (slope limited to 3 widths, no curvature), and the
        // safeguarded loop below takes over.
        m0 = std::min(m0, 3.0 * width);
        m1 = std::min(m1, 3.0 * width);
        c0 = 0.0;
        c1 = 0.0;
    }
    const double h = width;
    const double g3 = 10.0 * h - 6.0 * m0 - 4.0 * m1 - 1.5 * c0 + 0.5 * c1;
    const double g4 = -15.0 * h + 8.0 * m0 + 7.0 * m1 + 1.5 * c0 - c1;
    const double g5 = 6.0 * h - 3.0 * m0 - 3.0 * m1 - 0.5 * c0 + 0.5 * c1;
    const double guess =
        k.u + sigma * (m0 + sigma * (0.5 * c0 + sigma * (g3 + sigma * (g4 + sigma * g5))));
    double u = std::clamp(guess, floor_u, ceiling_u);
    // residual = L(k.u .. u) - target, increasing in u.
    double residual = integrate(f, gl8, k.u, u) - target;

    // Each iteration takes one step of the inverted Taylor series of L around u, third order:
    // with t = -residual / f, p = f_u / f and q = f_uu / f (derivatives of the speed f), the root
    // is u + t - (p / 2) t^2 + (p^2 / 2 - q / 6) t^3 + O(t^4). The next term is about (g t)^3 t
    // with g = |p| + sqrt|q| (the speed's relative rate of change; a factor 2 on g covers the
    // series' coefficients): once that is below the tolerance the step is the answer. From the
    // guess (good to about 1e-6 of the interval) that happens at once for more than 99.9 % of
    // lookups on smooth curves. Otherwise (degenerate intervals, where the speed vanishes at a
    // knot) the iteration is safeguarded: L is increasing, so the sign of the residual keeps [lo,
    // hi] a bracket, and a step that would leave it is replaced by bisection.
    double lo = floor_u;
    double hi = ceiling_u;
    for (int iteration = 0; iteration < 100; ++iteration) {
        const glm::dvec2 v = (d.da * u + d.db) * u + d.dc; // dP/du
        const double speed = std::sqrt(v.x * v.x + v.y * v.y);
        double next_u = u;
        if (speed > 0.0) {
            const glm::dvec2 w = 2.0 * d.da * u + d.db; // d2P/du2
            const glm::dvec2 j = 2.0 * d.da;            // d3P/du3
            const double inv = 1.0 / speed;
            const double p = (v.x * w.x + v.y * w.y) * inv * inv;
            const double q = (w.x * w.x + w.y * w.y + v.x * j.x + v.y * j.y) * inv * inv - p * p;
            const double t = -residual * inv;
            const double gt = 2.0 * (std::abs(p) + std::sqrt(std::abs(q))) * std::abs(t);
            // Beyond the series' reach (g t >= 1) a plain Newton step is the safer move.
            const double step =
                gt < 1.0 ? t * (1.0 - (0.5 * p) * t + (0.5 * p * p - q / 6.0) * t * t) : t;
            if (gt * gt * gt * std::abs(t) * speed <= tolerance) {
                return std::clamp(u + step, floor_u, ceiling_u);
            }
            next_u = u + step;
        }
        if (residual > 0.0) {
            hi = u;
        } else if (residual < 0.0) {
            lo = u;
        } else {
            return std::clamp(u, floor_u, ceiling_u);
        }
        if (next_u > lo && next_u < hi) {
            // A short step only needs the length of [u, next_u]: 2 points are exact to rounding
            // there.
            residual = std::abs(next_u - u) <= 1e-3 * width
                           ? residual + integrate(f, gl2, u, next_u)
                           : integrate(f, gl8, k.u, next_u) - target;
            u = next_u;
            continue;
        }
        // The step left the bracket (or the speed vanished): bisect.
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) return std::clamp(mid, floor_u, ceiling_u);
        residual = integrate(f, gl8, k.u, mid) - target;
        u = mid;
    }
    return std::clamp(u, floor_u, ceiling_u);
}

CurveParam ArcLengthTable::param_at_distance(double s) const {
    return lookup(s, true);
}

CurveParam ArcLengthTable::param_at_distance_polished(double s) const {
    return lookup(s, false);
}

CurveParam ArcLengthTable::lookup(double s, bool allow_direct) const {
    const int n = segment_count();
    // NaN fails the comparison and maps to the start, like s <= 0.
    if (n == 0 || !(s > 0.0) || !(m_total > 0.0)) return {0, 0.0};
    if (s >= m_total) return {n - 1, 1.0};
    const auto [i, r] = find_segment(s);
    if (m_options.method == ArcLengthMethod::exact) {
        return {i,
                solve_exact(i, r * m_derivatives[static_cast<std::size_t>(i)].scale, allow_direct)};
    }
    // The paper's lookup: bracket, then linear interpolation between the two samples.
    const double* samples = m_samples.data() + m_runs[static_cast<std::size_t>(i)].first;
    const double* below = last_not_above(samples, static_cast<std::size_t>(m_table_steps), r,
                                         [](double v) { return v; });
    const int j = static_cast<int>(below - samples);
    const double ds = below[1] - below[0];
    const double sigma = ds > 0.0 ? std::clamp((r - below[0]) / ds, 0.0, 1.0) : 0.0;
    const double u0 = table_u(j);
    return {i, u0 + sigma * (table_u(j + 1) - u0)};
}

double ArcLengthTable::direct_fraction() const {
    if (m_options.method != ArcLengthMethod::exact || !(m_total > 0.0)) return 0.0;
    CompensatedSum direct;
    detail::DirectInterpolant scratch;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        const Derivative& d = m_derivatives[i];
        if (is_straight(d)) {
            direct.add(m_segment_length[i]);
            continue;
        }
        const KnotRun run = m_runs[i];
        for (int j = run.first; j + 1 < run.first + run.count; ++j) {
            const Knot& k = m_knots[static_cast<std::size_t>(j)];
            if (direct_interpolant(static_cast<int>(i), k, scratch)) {
                direct.add(((&k + 1)->s - k.s) * d.unscale);
            }
        }
    }
    return direct.value() / m_total;
}

std::pair<int, double> ArcLengthTable::find_segment(double s) const {
    // The last segment starting at or before s; zero-length segments before it are skipped.
    const auto identity = [](double v) { return v; };
    const double* block = last_not_above(m_block_start.data(), m_block_start.size(), s, identity);
    const std::ptrdiff_t b = block - m_block_start.data();
    const double rb = s - *block;
    const double* local_first = m_local_start.data() + b * block_size;
    const auto in_block = static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(block_size, segment_count() - b * block_size));
    const double* local = last_not_above(local_first, in_block, rb, identity);
    const int i = static_cast<int>(local - m_local_start.data());
    return {i, rb - *local};
}

double ArcLengthTable::table_u(int j) const {
    return j >= m_table_steps ? 1.0 : j * m_options.resolution;
}

int ArcLengthTable::table_sample_below(double u) const {
    int j = std::clamp(static_cast<int>(u / m_options.resolution), 0, m_table_steps - 1);
    // u / resolution may round across an integer: step to the sample that really brackets u.
    if (j > 0 && table_u(j) > u) --j;
    if (j + 1 < m_table_steps && table_u(j + 1) <= u) ++j;
    return j;
}

double ArcLengthTable::distance_at_param(CurveParam p) const {
    const int n = segment_count();
    if (n == 0) return 0.0;
    assert(p.segment >= 0 && p.segment < n && "segment index in range");
    const auto si = static_cast<std::size_t>(std::clamp(p.segment, 0, n - 1));
    const double block = m_block_start[si / block_size];
    const double local = m_local_start[si];
    if (!(p.u > 0.0)) return block + local;
    const int i = static_cast<int>(si);
    if (p.u >= 1.0) return i + 1 < n ? segment_start(i + 1) : m_total;
    if (m_options.method == ArcLengthMethod::table) {
        const double* samples = m_samples.data() + m_runs[si].first;
        const int j = table_sample_below(p.u);
        const double u0 = table_u(j);
        const double within = (samples[j + 1] - samples[j]) * ((p.u - u0) / (table_u(j + 1) - u0));
        return block + (local + (samples[j] + within));
    }
    const KnotRun run = m_runs[si];
    const Knot* first = m_knots.data() + run.first;
    const Knot* last = first + run.count - 1;
    const Knot* k = std::upper_bound(first + 1, last, p.u,
                                     [](double v, const Knot& knot) { return v < knot.u; }) -
                    1;
    const Derivative& d = m_derivatives[si];
    return block + (local + (k->s + integrate(Speed(d), gl8, k->u, p.u)) * d.unscale);
}

// The guard absorbs 1 / 0.05 = 20.000000000000004 style noise.
int arc_length_table_steps(double resolution) {
    return std::max(1, static_cast<int>(std::ceil(1.0 / resolution - 1e-9)));
}

} // namespace mp
