// Cubic Bezier maths the exporters and the format evaluators share: evaluation, arc length, the
// point at a fraction of the arc length (how Lottie, CSS offset-path and SVG animateMotion move
// along a path), and the CSS/Lottie/SMIL cubic-bezier easing function.
#pragma once

#include <glm/vec2.hpp>

#include <vector>

namespace mp::exporting {

struct Bezier {
    glm::dvec2 p0{0.0}, p1{0.0}, p2{0.0}, p3{0.0};

    glm::dvec2 position(double w) const;   // w in [0, 1]
    glm::dvec2 derivative(double w) const; // dB/dw
};

// Arc length of b over [0, w], w in [0, 1]: 16 sub-intervals of an 8-point Gauss-Legendre rule,
// each halved until its halves agree to 1e-13 of it (near-cusps included).
double arc_length(const Bezier& b, double w = 1.0);
// The w in [0, 1] where arc_length(b, w) = f arc_length(b) (f clamped to [0, 1]); a zero-length
// curve gives w = f. Bisection safeguarded Newton, to 1e-13 of the length.
double param_at_length_fraction(const Bezier& b, double f);

// A path: cubic pieces end to end (lines are cubics with handles at the thirds).
struct BezierPath {
    std::vector<Bezier> pieces;
    double length() const;
};

// A path with the distance at the start of each piece, measured once: points at a fraction of
// the whole length cost one binary search and one piece's inversion.
class MeasuredPath {
public:
    explicit MeasuredPath(BezierPath path);
    double length() const { return m_total; }
    // The point at distance fraction f of the whole path (f clamped to [0, 1]); (0, 0) when the
    // path has no piece.
    glm::dvec2 point_at_length_fraction(double f) const;

private:
    BezierPath m_path;
    std::vector<double> m_start; // distance at the start of each piece, then the total
    double m_total = 0.0;
};

// The cubic-bezier(x1, y1, x2, y2) timing function of CSS Easing Level 1 (also Lottie's i/o and
// SMIL's keySplines): the curve from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2),
// read as y at abscissa x. x clamped to [0, 1], x1, x2 in [0, 1]. Solved to 1e-14 in x.
double cubic_bezier_ease(double x1, double y1, double x2, double y2, double x);

} // namespace mp::exporting
