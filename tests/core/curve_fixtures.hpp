// Seeded curve fixtures shared by the curve and arc-length tests: asymmetric, away from the
// origin (STYLE), with one point per control-point slot of each kind.
#pragma once

#include "core/curve_spec.hpp"

#include <cmath>
#include <cstdint>
#include <random>

namespace mp::test {

// A path like one clicked by hand: a random walk with steps of 30..120 units and the heading
// turning by up to +-1 rad per point, starting at (200, 300). Hermite tangents are 60..160 units
// long, roughly along the path; Bezier gets 3 points per segment.
inline CurveSpec random_walk(CurveKind kind, int segments, std::uint64_t seed, double alpha = 0.5) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    CurveSpec spec;
    spec.kind = kind;
    spec.alpha = alpha;
    const int points = kind == CurveKind::bezier ? 3 * segments + 1 : segments + 1;
    glm::dvec2 p{200.0, 300.0};
    double heading = 0.3;
    for (int i = 0; i < points; ++i) {
        spec.points.push_back(p);
        const double tangent_length = 60.0 + 100.0 * unit(rng);
        const double tangent_angle = heading + 0.8 * (unit(rng) - 0.5);
        spec.tangents.push_back(tangent_length *
                                glm::dvec2(std::cos(tangent_angle), std::sin(tangent_angle)));
        heading += 2.0 * (unit(rng) - 0.5);
        const double step = 30.0 + 90.0 * unit(rng);
        p += step * glm::dvec2(std::cos(heading), std::sin(heading));
    }
    return spec;
}

inline constexpr CurveKind all_kinds[] = {CurveKind::linear, CurveKind::catmull_rom,
                                          CurveKind::bezier, CurveKind::hermite};

} // namespace mp::test
