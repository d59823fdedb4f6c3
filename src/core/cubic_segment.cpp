#include "cubic_segment.hpp"

namespace mp {

glm::dvec2 CubicSegment::position(double u) const {
    if (u == 0.0) return start;
    if (u == 1.0) return end;
    return ((a * u + b) * u + c) * u + d;
}

glm::dvec2 CubicSegment::derivative(double u) const {
    return (3.0 * a * u + 2.0 * b) * u + c;
}

glm::dvec2 CubicSegment::second_derivative(double u) const {
    return 6.0 * a * u + 2.0 * b;
}

// Section 1, P(u) = U^T M_B P with
//   M_B = [-1 3 -3 1; 3 -6 3 0; -3 3 0 0; 1 0 0 0].
// The rows are written as differences of control points (a = (P3 - P0) + 3 (P1 - P2), ...), the
// same sums regrouped, so that curves far from the origin do not lose digits to cancellation.
CubicSegment bezier_segment(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 p3) {
    CubicSegment s;
    s.a = (p3 - p0) + 3.0 * (p1 - p2);
    s.b = 3.0 * ((p2 - p1) - (p1 - p0));
    s.c = 3.0 * (p1 - p0);
    s.d = p0;
    s.start = p0;
    s.end = p3;
    return s;
}

// Section 1, P(u) = U^T M_H (P0 P1 t0 t1)^T with
//   M_H = [2 -2 1 1; -3 3 -2 -1; 0 0 1 0; 1 0 0 0],
// again regrouped around the chord P1 - P0.
CubicSegment hermite_segment(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 t0, glm::dvec2 t1) {
    const glm::dvec2 chord = p1 - p0;
    CubicSegment s;
    s.a = (t0 + t1) - 2.0 * chord;
    s.b = 3.0 * chord - 2.0 * t0 - t1;
    s.c = t0;
    s.d = p0;
    s.start = p0;
    s.end = p1;
    return s;
}

CubicSegment line_segment(glm::dvec2 p0, glm::dvec2 p1) {
    CubicSegment s;
    s.c = p1 - p0;
    s.d = p0;
    s.start = p0;
    s.end = p1;
    return s;
}

} // namespace mp
