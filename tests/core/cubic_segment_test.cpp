// CubicSegment: the matrix forms M_B and M_H (section 1) against de Casteljau and the
// Bernstein / Hermite basis functions, exact end points, derivatives.
#include "core/cubic_segment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace mp {
namespace {

// Asymmetric fixture away from the origin (STYLE: symmetric fixtures at (0, 0) hide sign errors).
constexpr std::array<glm::dvec2, 4> control = {glm::dvec2{103.25, 51.5}, glm::dvec2{131.0, 97.75},
                                               glm::dvec2{187.5, 88.125}, glm::dvec2{203.0, 40.25}};

glm::dvec2 de_casteljau(std::array<glm::dvec2, 4> p, double u) {
    for (int level = 3; level > 0; --level) {
        for (int i = 0; i < level; ++i) {
            p[static_cast<std::size_t>(i)] =
                (1.0 - u) * p[static_cast<std::size_t>(i)] + u * p[static_cast<std::size_t>(i) + 1];
        }
    }
    return p[0];
}

glm::dvec2 bernstein(const std::array<glm::dvec2, 4>& p, double u) {
    const double v = 1.0 - u;
    return v * v * v * p[0] + 3.0 * u * v * v * p[1] + 3.0 * u * u * v * p[2] + u * u * u * p[3];
}

// Hermite basis: h00 = 2u^3 - 3u^2 + 1, h01 = -2u^3 + 3u^2, h10 = u^3 - 2u^2 + u, h11 = u^3 - u^2.
glm::dvec2 hermite_basis(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 t0, glm::dvec2 t1, double u) {
    const double u2 = u * u;
    const double u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (-2 * u3 + 3 * u2) * p1 + (u3 - 2 * u2 + u) * t0 +
           (u3 - u2) * t1;
}

void expect_near(glm::dvec2 actual, glm::dvec2 expected, double tolerance, const char* what,
                 double u) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what << " x at u = " << u;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what << " y at u = " << u;
}

TEST(CubicSegment, BezierMatrixFormMatchesDeCasteljauAndBernstein) {
    const CubicSegment s = bezier_segment(control[0], control[1], control[2], control[3]);
    for (int i = 0; i <= 64; ++i) {
        const double u = i / 64.0;
        expect_near(s.position(u), de_casteljau(control, u), 1e-12, "de Casteljau", u);
        expect_near(s.position(u), bernstein(control, u), 1e-12, "Bernstein", u);
    }
}

TEST(CubicSegment, BezierCoefficientsAreMBTimesP) {
    // M_B rows: (-1 3 -3 1), (3 -6 3 0), (-3 3 0 0), (1 0 0 0).
    const CubicSegment s = bezier_segment(control[0], control[1], control[2], control[3]);
    const auto& p = control;
    const glm::dvec2 a = -p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3];
    const glm::dvec2 b = 3.0 * p[0] - 6.0 * p[1] + 3.0 * p[2];
    const glm::dvec2 c = -3.0 * p[0] + 3.0 * p[1];
    expect_near(s.a, a, 1e-12, "a", 0);
    expect_near(s.b, b, 1e-12, "b", 0);
    expect_near(s.c, c, 1e-12, "c", 0);
    EXPECT_EQ(s.d, p[0]);
    // Hand-computed: a = (-103.25 + 393 - 562.5 + 203, -51.5 + 293.25 - 264.375 + 40.25).
    expect_near(s.a, {-69.75, 17.625}, 1e-12, "a by hand", 0);
}

TEST(CubicSegment, BezierDerivativesMatchTheBernsteinDerivative) {
    const CubicSegment s = bezier_segment(control[0], control[1], control[2], control[3]);
    const auto& p = control;
    for (int i = 0; i <= 16; ++i) {
        const double u = i / 16.0;
        const double v = 1.0 - u;
        // dB/du = 3 [(1-u)^2 (P1-P0) + 2u(1-u)(P2-P1) + u^2 (P3-P2)].
        const glm::dvec2 d1 =
            3.0 * (v * v * (p[1] - p[0]) + 2.0 * u * v * (p[2] - p[1]) + u * u * (p[3] - p[2]));
        // d2B/du2 = 6 [(1-u)(P2 - 2P1 + P0) + u(P3 - 2P2 + P1)].
        const glm::dvec2 d2 =
            6.0 * (v * (p[2] - 2.0 * p[1] + p[0]) + u * (p[3] - 2.0 * p[2] + p[1]));
        expect_near(s.derivative(u), d1, 1e-11, "P'", u);
        expect_near(s.second_derivative(u), d2, 1e-11, "P''", u);
    }
}

TEST(CubicSegment, HermiteMatrixFormMatchesTheBasisFunctions) {
    const glm::dvec2 p0{-41.5, 220.25};
    const glm::dvec2 p1{77.0, 180.5};
    const glm::dvec2 t0{150.0, -35.5};
    const glm::dvec2 t1{-20.25, -90.0};
    const CubicSegment s = hermite_segment(p0, p1, t0, t1);
    for (int i = 0; i <= 64; ++i) {
        const double u = i / 64.0;
        expect_near(s.position(u), hermite_basis(p0, p1, t0, t1, u), 1e-12, "Hermite basis", u);
    }
    // Tangents are dP/du at the ends.
    expect_near(s.derivative(0.0), t0, 1e-12, "P'(0)", 0);
    expect_near(s.derivative(1.0), t1, 1e-12, "P'(1)", 1);
    // M_H rows: (2 -2 1 1), (-3 3 -2 -1), (0 0 1 0), (1 0 0 0).
    expect_near(s.a, 2.0 * p0 - 2.0 * p1 + t0 + t1, 1e-12, "a", 0);
    expect_near(s.b, -3.0 * p0 + 3.0 * p1 - 2.0 * t0 - t1, 1e-12, "b", 0);
    EXPECT_EQ(s.c, t0);
    EXPECT_EQ(s.d, p0);
}

TEST(CubicSegment, HermiteAndBezierAgreeUnderTheStandardConversion) {
    // Bezier handles P0 + T0/3 and P1 - T1/3 give the same cubic as Hermite (P0, P1, T0, T1).
    const glm::dvec2 p0{12.5, -7.25};
    const glm::dvec2 p1{-3.0, 44.0};
    const glm::dvec2 t0{9.0, 30.0};
    const glm::dvec2 t1{-60.0, 6.0};
    const CubicSegment h = hermite_segment(p0, p1, t0, t1);
    const CubicSegment b = bezier_segment(p0, p0 + t0 / 3.0, p1 - t1 / 3.0, p1);
    for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0;
        expect_near(h.position(u), b.position(u), 1e-12, "conversion", u);
    }
}

TEST(CubicSegment, EndPointsAreReturnedBitwise) {
    // Coordinates with many significant bits, where a + b + c + d rounds differently from P3.
    const glm::dvec2 p0{0.1, 1e6 + 0.3};
    const glm::dvec2 p1{1.0 / 3.0, 2e6 / 7.0};
    const glm::dvec2 p2{std::sqrt(2.0), -1e-3};
    const glm::dvec2 p3{1e5 + 0.7, std::acos(-1.0)};
    const CubicSegment b = bezier_segment(p0, p1, p2, p3);
    EXPECT_EQ(b.position(0.0), p0);
    EXPECT_EQ(b.position(1.0), p3);
    const CubicSegment h = hermite_segment(p0, p3, p1, p2);
    EXPECT_EQ(h.position(0.0), p0);
    EXPECT_EQ(h.position(1.0), p3);
    const CubicSegment l = line_segment(p1, p2);
    EXPECT_EQ(l.position(0.0), p1);
    EXPECT_EQ(l.position(1.0), p2);
}

TEST(CubicSegment, LineSegmentIsStraightAtConstantSpeed) {
    const glm::dvec2 p0{310.0, -12.5};
    const glm::dvec2 p1{250.0, 67.5};
    const CubicSegment s = line_segment(p0, p1);
    EXPECT_EQ(s.a, glm::dvec2(0.0));
    EXPECT_EQ(s.b, glm::dvec2(0.0));
    for (int i = 0; i <= 8; ++i) {
        const double u = i / 8.0;
        expect_near(s.position(u), p0 + u * (p1 - p0), 1e-12, "line", u);
        EXPECT_EQ(s.derivative(u), p1 - p0);
        EXPECT_EQ(s.second_derivative(u), glm::dvec2(0.0));
    }
}

TEST(CubicSegment, ExtrapolatesOutsideTheUnitInterval) {
    const CubicSegment s = bezier_segment(control[0], control[1], control[2], control[3]);
    expect_near(s.position(1.5), bernstein(control, 1.5), 1e-10, "u = 1.5", 1.5);
    expect_near(s.position(-0.25), bernstein(control, -0.25), 1e-10, "u = -0.25", -0.25);
}

} // namespace
} // namespace mp
