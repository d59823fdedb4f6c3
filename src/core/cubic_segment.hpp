// One segment of any of the four curve kinds: a cubic in power basis,
//   P(u) = a u^3 + b u^2 + c u + d,  u in [0, 1],
// which is the paper's U^T M P with the coefficient vector M P precomputed. Linear segments have
// a = b = 0; Catmull-Rom segments (any alpha) are cubics too, after mapping their knot interval
// onto [0, 1].
#pragma once

#include <glm/vec2.hpp>

namespace mp {

struct CubicSegment {
    glm::dvec2 a{0.0}, b{0.0}, c{0.0}, d{0.0};
    // The exact end points, so that P(0) and P(1) return the control points bitwise (a + b + c + d
    // rounds; the paper's ball stopping short of the end point is not repeated here).
    glm::dvec2 start{0.0}, end{0.0};

    // u outside [0, 1] extrapolates the cubic; u == 0 and u == 1 return start / end exactly.
    glm::dvec2 position(double u) const;
    glm::dvec2 derivative(double u) const;        // dP/du
    glm::dvec2 second_derivative(double u) const; // d2P/du2
};

// Power-basis coefficients from the four Bezier control points: M_B (P0 P1 P2 P3)^T.
CubicSegment bezier_segment(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 p3);
// Power-basis coefficients from Hermite data: M_H (P0 P1 T0 T1)^T, tangents as dP/du.
CubicSegment hermite_segment(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 t0, glm::dvec2 t1);
// A straight segment from p0 to p1 (a = b = 0, c = p1 - p0).
CubicSegment line_segment(glm::dvec2 p0, glm::dvec2 p1);

} // namespace mp
