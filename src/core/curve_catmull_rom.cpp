#include "curve.hpp"

#include <cassert>
#include <cmath>

namespace mp {

namespace {

// Knot interval t_{j+1} - t_j = |P_{j+1} - P_j|^alpha for the chord `d` (non-uniform Catmull-Rom,
// Barry-Goldman). std::hypot keeps tiny chords from underflowing to a zero interval; alpha = 0 is
// the uniform spline, where every interval is 1 even for coincident points.
double knot_interval(glm::dvec2 d, double alpha) {
    if (alpha == 0.0) return 1.0;
    const double length = std::hypot(d.x, d.y);
    if (alpha == 0.5) return std::sqrt(length);
    if (alpha == 1.0) return length;
    return std::pow(length, alpha);
}

// d / dt, with a zero knot interval (coincident points) contributing nothing: the limit of
// d / |d|^alpha as |d| -> 0 for alpha < 1, and the choice that keeps alpha = 1 finite too.
glm::dvec2 chord_slope(glm::dvec2 d, double dt) {
    return dt > 0.0 ? d / dt : glm::dvec2(0.0);
}

// dP/dt at the middle point of three, from the chords before and after it and their knot
// intervals (the derivative of the Barry-Goldman pyramid at its middle knot):
//   m = d_prev / t_prev - (d_prev + d_next) / (t_prev + t_next) + d_next / t_next.
glm::dvec2 knot_tangent(glm::dvec2 d_prev, double t_prev, glm::dvec2 d_next, double t_next) {
    return chord_slope(d_prev, t_prev) - chord_slope(d_prev + d_next, t_prev + t_next) +
           chord_slope(d_next, t_next);
}

} // namespace

// Segment i from P_i to P_{i+1}, as a Hermite cubic in u on its knot interval [t_i, t_{i+1}]
// mapped onto [0, 1]: the tangents are dP/dt at both knots times the interval length. End segments
// read the phantom points P(-1) = 2 P0 - P1 and P(n+1) = 2 Pn - P(n-1); only their chords enter,
// and those equal the first and last chords exactly, so the phantoms are never rounded.
CubicSegment catmull_rom_segment(const CurveSpec& spec, int i) {
    const auto& p = spec.points;
    const int n = static_cast<int>(p.size()) - 1;
    assert(i >= 0 && i < n && "segment index in range");
    const auto k = static_cast<std::size_t>(i);
    const glm::dvec2 d_cur = p[k + 1] - p[k];
    const glm::dvec2 d_prev = i > 0 ? p[k] - p[k - 1] : d_cur;
    const glm::dvec2 d_next = i + 1 < n ? p[k + 2] - p[k + 1] : d_cur;
    const double alpha = spec.alpha;
    const double t_prev = knot_interval(d_prev, alpha);
    const double t_cur = knot_interval(d_cur, alpha);
    const double t_next = knot_interval(d_next, alpha);
    const glm::dvec2 t0 = knot_tangent(d_prev, t_prev, d_cur, t_cur) * t_cur;
    const glm::dvec2 t1 = knot_tangent(d_cur, t_cur, d_next, t_next) * t_cur;
    return hermite_segment(p[k], p[k + 1], t0, t1);
}

} // namespace mp
