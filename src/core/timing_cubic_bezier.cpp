// The CSS cubic-bezier timing profile, solved exactly (timing.hpp states the accuracy).
//
// x(theta) = a theta^3 + b theta^2 + c theta with c = 3 x1, b = 3 x2 - 6 x1, a = 1 + 3 x1 - 3 x2.
// Where x' is nearly 0 (x1 = 1, x2 = 0 makes x'(1/2) = 0), x(theta) - t evaluated directly loses
// everything: its terms are ~1 and their rounding (1e-16, or 1e-32 in double-double) moves the
// root of a triple-ish zero by the cube root of that. So the cubic is re-expanded around theta0,
// the double where x' is smallest: g(delta) = A delta^3 + B delta^2 + C delta + D, whose
// coefficients are computed once in double-double (exact for control points with short binary
// expansions, (1, 0, 0, 1) among them: B = C = 0, D = 1/2 - t). Near the flat point the terms of
// g are all small, so Horner in delta keeps relative accuracy, and a bracketed Newton iteration
// in double-double finds delta to ~1e-30.
#include "timing_cubic_bezier.hpp"

#include "format_number.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace mp {

namespace {

// Double-double arithmetic: value = hi + lo with |lo| <= ulp(hi) / 2 (Knuth's TwoSum, Dekker's
// TwoProduct).
struct DD {
    double hi = 0.0;
    double lo = 0.0;
};

DD two_sum(double a, double b) {
    const double s = a + b;
    const double bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

DD quick_two_sum(double a, double b) { // |a| >= |b|
    const double s = a + b;
    return {s, b - (s - a)};
}

// Veltkamp's split of a into two 26-bit halves, exact for |a| < 1e300.
DD split(double a) {
    constexpr double factor = 134217729.0; // 2^27 + 1
    const double c = factor * a;
    const double high = c - (c - a);
    return {high, a - high};
}

// Dekker's exact product (std::fma would do it in one instruction, but without -mfma it is a
// library call costing more than this).
DD two_prod(double a, double b) {
    const double p = a * b;
    const DD x = split(a), y = split(b);
    const double error = ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo;
    return {p, error};
}

DD operator+(DD x, DD y) {
    const DD s = two_sum(x.hi, y.hi);
    const DD t = two_sum(x.lo, y.lo);
    DD r = quick_two_sum(s.hi, s.lo + t.hi);
    return quick_two_sum(r.hi, r.lo + t.lo);
}

DD operator+(DD x, double y) {
    const DD s = two_sum(x.hi, y);
    return quick_two_sum(s.hi, s.lo + x.lo);
}

DD operator*(DD x, double y) {
    const DD p = two_prod(x.hi, y);
    return quick_two_sum(p.hi, p.lo + x.lo * y);
}

DD negate(DD x) {
    return {-x.hi, -x.lo};
}

// The cubic's coefficients (double-double) for one coordinate with handles p1, p2.
struct Cubic {
    DD a, b, c; // value(theta) = a theta^3 + b theta^2 + c theta
};

Cubic power_basis(double p1, double p2) {
    const DD three_p1 = two_prod(3.0, p1);
    const DD three_p2 = two_prod(3.0, p2);
    const DD six_p1 = two_prod(6.0, p1);
    return {three_p1 + negate(three_p2) + 1.0, three_p2 + negate(six_p1), three_p1};
}

double slope(const Cubic& k, double theta) {
    return (3.0 * k.a.hi * theta + 2.0 * k.b.hi) * theta + k.c.hi;
}

double second_slope(const Cubic& k, double theta) {
    return 6.0 * k.a.hi * theta + 2.0 * k.b.hi;
}

// The value of the cubic at theta0 + delta, both doubles, in double-double, by the re-expansion:
// A delta^3 + B delta^2 + C delta + D0 with D0 = value(theta0).
struct Shifted {
    DD a, b, c, d;
};

Shifted shift(const Cubic& k, double theta0) {
    Shifted s;
    s.a = k.a;
    // (a theta0) 3 rather than a (3 theta0): 3 theta0 would round in double (it needs two more
    // bits), and that rounding, 1e-16, is what near a flat point moves theta by 1e-14.
    s.b = (k.a * theta0) * 3.0 + k.b;
    s.c = (s.b + k.b) * theta0 + k.c; // 3 a theta0^2 + 2 b theta0 + c
    s.d = ((k.a * theta0 + k.b) * theta0 + k.c) * theta0;
    return s;
}

DD evaluate_dd(const Shifted& s, double delta) {
    return ((s.a * delta + s.b) * delta + s.c) * delta + s.d;
}

double derivative(const Shifted& s, double delta) {
    return (3.0 * s.a.hi * delta + 2.0 * s.b.hi) * delta + s.c.hi;
}

double second_derivative(const Shifted& s, double delta) {
    return 6.0 * s.a.hi * delta + 2.0 * s.b.hi;
}

// The double in [0, 1] where x' is smallest: the inflection -b / (3a) when x' is convex there
// (a > 0), else an end.
double flattest_theta(const Cubic& x) {
    double best = 0.0;
    double best_slope = slope(x, 0.0);
    auto consider = [&](double theta) {
        const double m = slope(x, theta);
        if (m < best_slope) best = theta, best_slope = m;
    };
    consider(1.0);
    if (x.a.hi > 0.0) {
        const double inflection = -x.b.hi / (3.0 * x.a.hi);
        if (inflection > 0.0 && inflection < 1.0) consider(inflection);
    }
    return best;
}

// ds/dt at theta = 0 for handles (x1, y1), (x2, y2): the ratio of the first derivatives of y and
// x that do not both vanish.
double start_slope(const CubicBezierProfile& p) {
    if (p.x1 > 0.0) return p.y1 / p.x1;
    if (p.y1 != 0.0) return std::copysign(std::numeric_limits<double>::infinity(), p.y1);
    // x'(0) = y'(0) = 0: second derivatives 6 x2 and 6 y2.
    if (p.x2 > 0.0) return p.y2 / p.x2;
    if (p.y2 != 0.0) return std::copysign(std::numeric_limits<double>::infinity(), p.y2);
    return 1.0; // x = y = theta^3
}

} // namespace

Status validate(const CubicBezierProfile& p) {
    auto bad_x = [](double x) { return !std::isfinite(x) || x < 0.0 || x > 1.0; };
    auto bad_y = [](double y) { return !std::isfinite(y) || std::fabs(y) > max_bezier_y; };
    if (bad_x(p.x1))
        return Error{"", "x1",
                     "must be between 0 and 1 (a time handle), got " + format_number(p.x1)};
    if (bad_x(p.x2))
        return Error{"", "x2",
                     "must be between 0 and 1 (a time handle), got " + format_number(p.x2)};
    if (bad_y(p.y1))
        return Error{"", "y1",
                     "must be a finite number within +-" + format_number(max_bezier_y) + ", got " +
                         format_number(p.y1)};
    if (bad_y(p.y2))
        return Error{"", "y2",
                     "must be a finite number within +-" + format_number(max_bezier_y) + ", got " +
                         format_number(p.y2)};
    return Status::ok();
}

namespace {

// delta with g(delta) = 0, g = x(theta0 + delta) - t re-expanded (g.d includes -t).
double evaluate_double(const Shifted& g, double delta) {
    return ((g.a.hi * delta + g.b.hi) * delta + g.c.hi) * delta + (g.d.hi + g.d.lo);
}

// First guess: the real root of A d^3 + C d + D (B, which is ~0 at the inflection, left out),
// in the form without cancellation: w = cbrt(-q/2 - sign(q) sqrt(q^2/4 + p^3/27)), d = w - p/(3w).
double depressed_root(const Shifted& g) {
    const double a = g.a.hi, c = g.c.hi, d = g.d.hi + g.d.lo;
    if (a == 0.0) return c != 0.0 ? -d / c : 0.0;
    const double p = c / a, q = d / a;
    const double disc = 0.25 * q * q + p * p * p / 27.0;
    if (!(disc >= 0.0)) return c != 0.0 ? -d / c : std::cbrt(-q);
    const double w = std::cbrt(-0.5 * q - std::copysign(std::sqrt(disc), q));
    return w != 0.0 ? w - p / (3.0 * w) : 0.0;
}

// delta with g(delta) = 0, g = x(theta0 + delta) - t re-expanded (g.d includes -t). Bracketed
// Newton: in doubles until the step is below 1e-12 of delta (cheap, and near the flat point the
// re-expanded terms are small, so already accurate), then in double-double until it is within
// two ulps.
// `off` (when given) bounds how far delta may be from the root of the rounded g beyond the
// iteration's own convergence: 0, or the last step (up to 1e-12 |delta|) when that step would have
// left the bracket and was not taken. That happens where the rounding of g decides its sign near
// the root, for instance with the root far from theta0 (theta* within 1e-15 of an end, theta0 at
// the other), where s was up to 4e-11 off before this was counted.
double solve_delta(const Shifted& g, double theta0, bool allow_precise = true,
                   double* off = nullptr) {
    if (off) *off = 0.0;
    // g is non-decreasing on [-theta0, 1 - theta0], g(lo) = -t < 0 < 1 - t = g(hi).
    double lo = -theta0, hi = 1.0 - theta0;
    double delta = depressed_root(g);
    if (!(delta > lo && delta < hi)) delta = 0.5 * (lo + hi);
    double step_before = hi - lo;
    bool precise = false;
    // Below this, the sign of g in doubles is its rounding's (|delta| <= 1): such a sign must not
    // move the bracket, or the double-double search that follows may be shut out of the root
    // (x = 3 theta^2 - 2 theta^3 at t = 1 - 6e-16 landed 5 % of 1 - theta away).
    const double noise = 1e-15 * (1.0 + std::fabs(g.a.hi) + std::fabs(g.b.hi) + std::fabs(g.c.hi) +
                                  std::fabs(g.d.hi));
    for (int i = 0; i < 300; ++i) {
        double f;
        if (precise) {
            const DD value_dd = evaluate_dd(g, delta);
            f = value_dd.hi + value_dd.lo;
        } else {
            f = evaluate_double(g, delta);
        }
        if (precise ? f == 0.0 : std::fabs(f) <= noise) {
            if (precise) break;
            if (!allow_precise) {
                // Doubles can tell no more: one last Newton step, within the rounding bound the
                // caller checks.
                const double df = derivative(g, delta);
                const double next = delta - f / df;
                if (df > 0.0 && next > lo && next < hi) delta = next;
                break;
            }
            precise = true;
            continue;
        }
        if (f < 0.0)
            lo = delta;
        else
            hi = delta;
        const double df = derivative(g, delta);
        double next = delta - f / df;
        const double step = std::fabs(next - delta);
        // Converged (checked before the bracket test, since delta itself has just become one end
        // of the bracket): in doubles, hand over to double-double; there, stop.
        if (df > 0.0 && step <= (precise ? 4.5e-16 : 1e-12) * std::fabs(delta)) {
            if (precise || !allow_precise) {
                if (next > lo && next < hi)
                    delta = next;
                else if (off) // the root is between delta and the bracket's end beyond it
                    *off = std::min(step, hi - lo);
                break;
            }
            precise = true;
            if (next > lo && next < hi) delta = next;
            step_before = hi - lo;
            continue;
        }
        // Newton when it stays inside the bracket and at least halves the step of the iteration
        // before; bisection otherwise (a triple root makes Newton converge only linearly).
        if (!(df > 0.0) || !(next > lo && next < hi) || step > 0.5 * step_before)
            next = lo + 0.5 * (hi - lo);
        step_before = std::fabs(next - delta);
        if (next == delta) {
            if (precise || !allow_precise) break;
            precise = true;
        }
        delta = next;
        if (i == 299 && off) *off = hi - lo;
    }
    return delta;
}

// The cubic in plain doubles (lo parts 0), for the fast path.
Cubic power_basis_double(double p1, double p2) {
    return {{1.0 + 3.0 * p1 - 3.0 * p2, 0.0}, {3.0 * p2 - 6.0 * p1, 0.0}, {3.0 * p1, 0.0}};
}

Shifted shift_double(const Cubic& k, double theta0) {
    const double a = k.a.hi, b = k.b.hi, c = k.c.hi;
    Shifted s;
    s.a = {a, 0.0};
    s.b = {3.0 * a * theta0 + b, 0.0};
    s.c = {(3.0 * a * theta0 + 2.0 * b) * theta0 + c, 0.0};
    s.d = {((a * theta0 + b) * theta0 + c) * theta0, 0.0};
    return s;
}

// A bound on the rounding of one coordinate's cubic evaluated in doubles (a few ulps of its terms).
double rounding_bound(const Cubic& k) {
    constexpr double eps = 1.2e-16;
    return 8.0 * eps * (1.0 + std::fabs(k.a.hi) + std::fabs(k.b.hi) + std::fabs(k.c.hi));
}

// Whether doubles are enough at a root: the rounding of x(theta) - t moves theta by error_theta
// (its bound over x'), and s by y' times that plus y's own rounding (error_y); both must be small.
bool doubles_suffice(double error_theta, double dy, double error_y) {
    return error_theta < 1e-10 && std::fabs(dy) * error_theta + error_y < 2e-13;
}

TimingSample slopes(double s, const Shifted& gx, const Shifted& gy, double delta) {
    const double dx = derivative(gx, delta);
    const double dy = derivative(gy, delta);
    const double ddx = second_derivative(gx, delta);
    const double ddy = second_derivative(gy, delta);
    if (!(dx > 0.0)) {
        const double inf = std::numeric_limits<double>::infinity();
        // x' = 0 inside: where y' = 0 too the slope is the ratio of the second derivatives.
        if (dy == 0.0) return {s, ddx != 0.0 ? ddy / ddx : 0.0, 0.0};
        return {s, std::copysign(inf, dy), 0.0};
    }
    return {s, dy / dx, (ddy * dx - dy * ddx) / (dx * dx * dx)};
}

// theta* of t in (0, 1) from x re-expanded around theta0 in double-double (shift(), with t not
// yet taken off).
double exact_theta(const Shifted& around_theta0, double theta0, double t) {
    Shifted g = around_theta0;
    g.d = g.d + (-t);
    return std::clamp(theta0 + solve_delta(g, theta0), 0.0, 1.0);
}

} // namespace

double cubic_bezier_theta(const CubicBezierProfile& p, double t) {
    t = clamp_unit(t);
    if (t == 0.0 || t == 1.0) return t;
    const Cubic x = power_basis(p.x1, p.x2);
    const double theta0 = flattest_theta(x);
    return exact_theta(shift(x, theta0), theta0, t);
}

TimingSample evaluate(const CubicBezierProfile& p, double t) {
    t = clamp_unit(t);
    if (t == 0.0) {
        const double v = start_slope(p);
        return {0.0, v, 0.0};
    }
    if (t == 1.0) {
        const double v = start_slope({1.0 - p.x2, 1.0 - p.y2, 1.0 - p.x1, 1.0 - p.y1});
        return {1.0, v, 0.0};
    }
    // Fast path in doubles: good enough when the rounding of x(theta) - t (a few ulps of its
    // terms) moves s by less than 2e-13, i.e. x' is not small and the slope y'/x' not large.
    {
        const Cubic xd = power_basis_double(p.x1, p.x2);
        const Cubic yd = power_basis_double(p.y1, p.y2);
        const double theta0 = flattest_theta(xd);
        Shifted gx = shift_double(xd, theta0);
        gx.d.hi -= t;
        double off = 0.0;
        const double delta = solve_delta(gx, theta0, false, &off);
        const Shifted gy = shift_double(yd, theta0);
        const double dx = derivative(gx, delta);
        const double error_theta = dx > 0.0 ? rounding_bound(xd) / dx + off : 1.0;
        if (doubles_suffice(error_theta, derivative(gy, delta), rounding_bound(yd)))
            return slopes(evaluate_double(gy, delta), gx, gy, delta);
    }
    // Exact path: the re-expansion in double-double.
    const Cubic x = power_basis(p.x1, p.x2);
    const Cubic y = power_basis(p.y1, p.y2);
    const double theta0 = flattest_theta(x);
    Shifted gx = shift(x, theta0);
    gx.d = gx.d + (-t);
    const double delta = solve_delta(gx, theta0);
    // y(theta) in double-double around the same theta0, so s keeps its last bits.
    const Shifted gy = shift(y, theta0);
    const DD s_dd = evaluate_dd(gy, delta);
    return slopes(s_dd.hi + s_dd.lo, gx, gy, delta);
}

// ---------------------------------------------------------------------------------------------
// CubicBezierSolver (timing_cubic_bezier.hpp)

CubicBezierSolver::CubicBezierSolver()
    : CubicBezierSolver(CubicBezierProfile{}.x1, CubicBezierProfile{}.x2) {}

CubicBezierSolver::CubicBezierSolver(double x1, double x2) : m_x1(x1), m_x2(x2) {
    // The same numbers as evaluate()'s fast path computes on every call.
    const Cubic x = power_basis_double(x1, x2);
    m_theta0 = flattest_theta(x);
    const Shifted g = shift_double(x, m_theta0);
    m_a = g.a.hi;
    m_b = g.b.hi;
    m_c = g.c.hi;
    m_d0 = g.d.hi;
    m_error_f = rounding_bound(x);

    // theta and dtheta/dt = 1 / x' at the cells' ends (t = j / cells is exact in binary), theta
    // as cubic_bezier_theta() finds it, from one double-double re-expansion for all of them.
    const Cubic exact = power_basis(x1, x2);
    const double exact_theta0 = flattest_theta(exact);
    const Shifted around = shift(exact, exact_theta0);
    // The slopes are per cell (in w): theta' = 1 / x' and theta'' = -x'' / x'^3, times the
    // cell's width and its square.
    std::array<double, cells + 1> theta{}, rate{}, bend{};
    for (int j = 0; j <= cells; ++j) {
        const auto k = static_cast<std::size_t>(j);
        theta[k] = j == 0       ? 0.0
                   : j == cells ? 1.0
                                : exact_theta(around, exact_theta0, static_cast<double>(j) / cells);
        const double dx = slope(x, theta[k]);
        const double ddx = second_slope(x, theta[k]);
        rate[k] = dx > 0.0 ? 1.0 / (dx * cells) : std::numeric_limits<double>::infinity();
        bend[k] = -ddx * rate[k] * rate[k] * rate[k] * cells;
    }
    for (int j = 0; j < cells; ++j) {
        const auto k = static_cast<std::size_t>(j);
        const double rise = theta[k + 1] - theta[k]; // > 0: x is increasing
        const double m0 = rate[k], m1 = rate[k + 1], n0 = bend[k], n1 = bend[k + 1];
        // Next to a point where x' = 0, theta(t) has a vertical tangent: there the cell is the
        // cubic Hermite with tangents at most 3 times the chord's slope (Fritsch and Carlson's
        // limit, which keeps it monotone), a usable if poorer guess that refine() improves on.
        if (!(m0 <= 3.0 * rise && m1 <= 3.0 * rise && std::isfinite(n0) && std::isfinite(n1))) {
            const double c0 = std::min(m0, 3.0 * rise), c1 = std::min(m1, 3.0 * rise);
            m_cells[k] = {theta[k], c0, 3.0 * rise - 2.0 * c0 - c1, c0 + c1 - 2.0 * rise, 0.0, 0.0};
            continue;
        }
        // Elsewhere the quintic Hermite matching theta, theta' and theta'' at both ends.
        m_cells[k] = {theta[k],
                      m0,
                      0.5 * n0,
                      10.0 * rise - 6.0 * m0 - 4.0 * m1 - 1.5 * n0 + 0.5 * n1,
                      -15.0 * rise + 8.0 * m0 + 7.0 * m1 + 1.5 * n0 - n1,
                      6.0 * rise - 3.0 * m0 - 3.0 * m1 - 0.5 * n0 + 0.5 * n1};
    }
}

TimingSample CubicBezierSolver::evaluate(const CubicBezierProfile& p, double t) const {
    assert(p.x1 == m_x1 && p.x2 == m_x2 && "the profile's time handles are the solver's");
    // The ends (exact, with one-sided slopes), t outside (0, 1) and NaN are evaluate()'s.
    if (!(t > 0.0 && t < 1.0)) return mp::evaluate(p, t);
    const double scaled = t * cells;
    const int j = std::min(static_cast<int>(scaled), cells - 1);
    const double w = scaled - j;
    const Cell& cell = m_cells[static_cast<std::size_t>(j)];
    const double delta =
        (cell.c0 + w * (cell.c1 + w * (cell.c2 + w * (cell.c3 + w * (cell.c4 + w * cell.c5))))) -
        m_theta0;

    // One Newton step on g(delta) = x(theta0 + delta) - t, rounded as evaluate()'s fast path
    // rounds it. The root is delta + h - (p / 2) h^2 + (p^2 / 2 - q / 6) h^3 + O(h^4) with
    // h = -g / g', p = g'' / g' and q = g''' / g' (solve_exact's series, arc_length.cpp). Where
    // (p^2 + |q|) h^2 <= 2^-32 the terms after h^2 shrink by 2^-16 or more each, so the step
    // leaves less than (|p| + |q h|) h^2, which must be below 1e-17. On an ordinary cell the
    // guess is 1e-13 .. 1e-10 off, and what the step leaves below 1e-19.
    const Shifted gx{{m_a, 0.0}, {m_b, 0.0}, {m_c, 0.0}, {m_d0 - t, 0.0}};
    const double g = evaluate_double(gx, delta);
    const double g1 = derivative(gx, delta);
    const double g2 = second_derivative(gx, delta);
    const double inv = 1.0 / g1;
    const double h = -g * inv;
    const double pr = g2 * inv, q = 6.0 * m_a * inv, hh = h * h;
    // !(... <= ...) also sends g' <= 0 (a guess at or past a flat point) and NaN the slow way.
    if (!(g1 > 0.0 && (pr * pr + std::fabs(q)) * hh <= 0x1p-32 &&
          (std::fabs(pr) + std::fabs(q * h)) * hh <= 1e-17))
        return refine(p, t, delta);

    // y and its slopes at the root in the power basis (evaluate()'s rounding bound is for it).
    const Cubic yd = power_basis_double(p.y1, p.y2);
    const double root = delta + h;
    const double theta = m_theta0 + root;
    const double dy = slope(yd, theta);
    if (!doubles_suffice(m_error_f * inv, dy, rounding_bound(yd))) return mp::evaluate(p, t);
    const double s = ((yd.a.hi * theta + yd.b.hi) * theta + yd.c.hi) * theta;
    const double ddy = second_slope(yd, theta);
    const double dx = derivative(gx, root);
    const double ddx = second_derivative(gx, root);
    const double r = 1.0 / dx;
    const double v = dy * r;
    return {s, v, (ddy - v * ddx) * (r * r)};
}

// A guess too far off for one Newton step (in the cells next to a point where x' = 0, ease-in's
// end and ease-out's start, it can be 1e-4 off): up to three steps of the third-order series.
TimingSample CubicBezierSolver::refine(const CubicBezierProfile& p, double t, double delta) const {
    const Shifted gx{{m_a, 0.0}, {m_b, 0.0}, {m_c, 0.0}, {m_d0 - t, 0.0}};
    const Cubic yd = power_basis_double(p.y1, p.y2);
    const Shifted gy = shift_double(yd, m_theta0);
    // The root is delta + h - (p / 2) h^2 + (p^2 / 2 - q / 6) h^3 + O(h^4) with h = -g / g',
    // p = g'' / g' and q = g''' / g'. Its next term is about (k h)^3 h with k = |p| + sqrt|q|,
    // doubled to cover the coefficients.
    for (int iteration = 0; iteration < 3; ++iteration) {
        const double g = evaluate_double(gx, delta);
        const double g1 = derivative(gx, delta);
        const double g2 = second_derivative(gx, delta);
        if (!(g1 > 0.0)) break; // also turns away the NaN of a vertical tangent's guess
        const double inv = 1.0 / g1;
        const double h = -g * inv;
        const double pr = g2 * inv;
        const double q = 6.0 * m_a * inv;
        const double kh = 2.0 * (std::fabs(pr) + std::sqrt(std::fabs(q))) * std::fabs(h);
        if (!(kh < 1.0)) break; // beyond the series' reach: evaluate()'s bracketed search
        const double step = h * (1.0 - (0.5 * pr) * h + (0.5 * pr * pr - q * (1.0 / 6.0)) * h * h);
        // Not yet: step again. kh <= 2^-16 also makes the reciprocal below exact to rounding.
        if (!(kh <= 0x1p-16 && kh * kh * kh * std::fabs(h) <= 1e-17)) {
            delta += step;
            continue;
        }
        // The rounding bound of evaluate()'s fast path, with x' and y' at delta (the root is
        // within 2^-16 relative of it for x', which the bound's margin takes).
        const double dy = derivative(gy, delta);
        if (!doubles_suffice(m_error_f * inv, dy, rounding_bound(yd))) break;
        // x and y at the root delta + step by their Taylor series at delta, which end at the
        // third derivative: no second evaluation, and 1 / x' there from 1 / x' at delta, whose
        // relative change e is below 2^-16, to e^3.
        const double y2 = second_derivative(gy, delta);
        const double y3 = 6.0 * gy.a.hi;
        const double s = evaluate_double(gy, delta) +
                         step * (dy + step * (0.5 * y2 + step * (y3 * (1.0 / 6.0))));
        const double dy_root = dy + step * (y2 + step * (0.5 * y3));
        const double ddy_root = y2 + step * y3;
        const double dx_change = step * (g2 + step * (3.0 * m_a));
        const double dx_root = g1 + dx_change;
        const double ddx_root = g2 + step * (6.0 * m_a);
        const double e = dx_change * inv;
        const double inv_root = inv * (1.0 - e + e * e);
        return {s, dy_root * inv_root,
                (ddy_root * dx_root - dy_root * ddx_root) * (inv_root * inv_root * inv_root)};
    }
    return mp::evaluate(p, t);
}

void CubicBezierSolverSet::reset(int spans) {
    m_solvers.clear();
    m_index.clear();
    m_spans.assign(static_cast<std::size_t>(spans), Entry{});
}

void CubicBezierSolverSet::assign(int span, const CubicBezierProfile& p) {
    auto found = m_index.find({p.x1, p.x2});
    if (found == m_index.end()) {
        // A handle dragged in the editor makes a solver a frame: past twice the spans (and a
        // few), the ones no span uses go.
        if (solver_count() >= 2 * static_cast<int>(m_spans.size()) + 8) drop_unused();
        found = m_index.emplace(std::pair{p.x1, p.x2}, solver_count()).first;
        m_solvers.emplace_back(p.x1, p.x2);
    }
    m_spans[static_cast<std::size_t>(span)] = {found->second, p.y1, p.y2};
}

void CubicBezierSolverSet::drop_unused() {
    std::vector<int> renumbered(m_solvers.size(), -1);
    std::vector<CubicBezierSolver> kept;
    for (Entry& entry : m_spans) {
        if (entry.solver < 0) continue;
        int& now = renumbered[static_cast<std::size_t>(entry.solver)];
        if (now < 0) {
            now = static_cast<int>(kept.size());
            kept.push_back(m_solvers[static_cast<std::size_t>(entry.solver)]);
        }
        entry.solver = now;
    }
    m_solvers = std::move(kept);
    m_index.clear();
    for (int i = 0; i < solver_count(); ++i) {
        const CubicBezierSolver& solver = m_solvers[static_cast<std::size_t>(i)];
        m_index.emplace(std::pair{solver.x1(), solver.x2()}, i);
    }
}

void CubicBezierSolverSet::set_heights(int span, double y1, double y2) {
    Entry& entry = m_spans[static_cast<std::size_t>(span)];
    assert(entry.solver >= 0 && "set_heights on a span without a profile");
    entry.y1 = y1;
    entry.y2 = y2;
}

void CubicBezierSolverSet::clear(int span) {
    m_spans[static_cast<std::size_t>(span)] = Entry{};
}

bool CubicBezierSolverSet::operator==(const CubicBezierSolverSet& other) const {
    if (m_spans.size() != other.m_spans.size()) return false;
    for (std::size_t i = 0; i < m_spans.size(); ++i) {
        const Entry &mine = m_spans[i], &theirs = other.m_spans[i];
        if ((mine.solver < 0) != (theirs.solver < 0)) return false;
        if (mine.solver < 0) continue;
        if (mine.y1 != theirs.y1 || mine.y2 != theirs.y2 ||
            !(m_solvers[static_cast<std::size_t>(mine.solver)] ==
              other.m_solvers[static_cast<std::size_t>(theirs.solver)]))
            return false;
    }
    return true;
}

} // namespace mp
