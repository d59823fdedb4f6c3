#include "bezier_math.hpp"

#include <core/gauss_legendre.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace mp::exporting {

namespace {

constexpr int length_intervals = 16;

double speed(const Bezier& b, double w) {
    return glm::length(b.derivative(w));
}

double length_between(const Bezier& b, double w0, double w1) {
    static constexpr auto rule = gauss_legendre::half_rule<double, 8>();
    const double half = 0.5 * (w1 - w0), mid = 0.5 * (w0 + w1);
    double sum = 0.0;
    for (std::size_t j = 0; j < rule.x.size(); ++j)
        sum += rule.w[j] * (speed(b, mid + half * rule.x[j]) + speed(b, mid - half * rule.x[j]));
    return sum * half;
}

// Adaptive: halves an interval until the two halves agree with the whole to 1e-13 of it, so
// near-cusps (a speed close to zero, where a fixed rule converges slowly) stay accurate.
double adaptive_length(const Bezier& b, double w0, double w1, double whole, int depth) {
    const double mid = 0.5 * (w0 + w1);
    const double left = length_between(b, w0, mid), right = length_between(b, mid, w1);
    if (depth >= 24 || std::abs(left + right - whole) <= 1e-13 * std::max(whole, 1e-300))
        return left + right;
    return adaptive_length(b, w0, mid, left, depth + 1) +
           adaptive_length(b, mid, w1, right, depth + 1);
}

} // namespace

glm::dvec2 Bezier::position(double w) const {
    const double m = 1.0 - w;
    return m * m * m * p0 + 3.0 * m * m * w * p1 + 3.0 * m * w * w * p2 + w * w * w * p3;
}

glm::dvec2 Bezier::derivative(double w) const {
    const double m = 1.0 - w;
    return 3.0 * m * m * (p1 - p0) + 6.0 * m * w * (p2 - p1) + 3.0 * w * w * (p3 - p2);
}

double arc_length(const Bezier& b, double w) {
    w = std::clamp(w, 0.0, 1.0);
    double sum = 0.0;
    const double step = 1.0 / length_intervals;
    for (int k = 0; k < length_intervals; ++k) {
        const double a = k * step;
        if (a >= w) break;
        const double e = std::min(a + step, w);
        sum += adaptive_length(b, a, e, length_between(b, a, e), 0);
    }
    return sum;
}

double param_at_length_fraction(const Bezier& b, double f) {
    f = std::clamp(f, 0.0, 1.0);
    const double total = arc_length(b);
    if (!(total > 0.0)) return f;
    const double target = f * total;
    double lo = 0.0, hi = 1.0, w = f;
    for (int i = 0; i < 100; ++i) {
        const double g = arc_length(b, w) - target;
        if (std::abs(g) <= 1e-13 * total) break;
        if (g > 0.0)
            hi = w;
        else
            lo = w;
        const double d = speed(b, w);
        double next = d > 0.0 ? w - g / d : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        w = next;
        if (hi - lo < 1e-16) break;
    }
    return w;
}

double BezierPath::length() const {
    double sum = 0.0;
    for (const Bezier& b : pieces)
        sum += arc_length(b);
    return sum;
}

MeasuredPath::MeasuredPath(BezierPath path) : m_path(std::move(path)) {
    m_start.reserve(m_path.pieces.size() + 1);
    for (const Bezier& b : m_path.pieces) {
        m_start.push_back(m_total);
        m_total += arc_length(b);
    }
    m_start.push_back(m_total);
}

glm::dvec2 MeasuredPath::point_at_length_fraction(double f) const {
    if (m_path.pieces.empty()) return glm::dvec2(0.0);
    const double target = std::clamp(f, 0.0, 1.0) * m_total;
    // The last piece starting at or before the target (zero-length pieces are passed over).
    const auto after = std::upper_bound(m_start.begin(), m_start.end() - 1, target);
    const std::size_t i =
        after == m_start.begin() ? 0 : static_cast<std::size_t>(after - m_start.begin()) - 1;
    const Bezier& b = m_path.pieces[std::min(i, m_path.pieces.size() - 1)];
    const double l = m_start[i + 1] - m_start[i];
    const double local = l > 0.0 ? (target - m_start[i]) / l : 0.0;
    return b.position(param_at_length_fraction(b, local));
}

double cubic_bezier_ease(double x1, double y1, double x2, double y2, double x) {
    x = std::clamp(x, 0.0, 1.0);
    // B(w) = 3 m^2 w c1 + 3 m w^2 c2 + w^3 with m = 1 - w: monotone in x for x1, x2 in [0, 1].
    auto bez = [](double c1, double c2, double w) {
        const double m = 1.0 - w;
        return 3.0 * m * m * w * c1 + 3.0 * m * w * w * c2 + w * w * w;
    };
    double lo = 0.0, hi = 1.0, w = x;
    for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
        const double g = bez(x1, x2, w) - x;
        if (std::abs(g) <= 1e-15) break;
        if (g > 0.0)
            hi = w;
        else
            lo = w;
        w = 0.5 * (lo + hi);
    }
    return bez(y1, y2, w);
}

} // namespace mp::exporting
