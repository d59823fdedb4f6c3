// The benchmarks' long path: a seeded random walk like a path clicked by hand (steps of 30..120
// units, the heading turning by up to +-1 rad per point, from (200, 300)). Hermite gets tangents
// of 80 units along the heading at each point; the tangents draw nothing from the generator, so a
// seed gives the same points for every kind.
#pragma once

#include "core/scene.hpp"

#include <cmath>
#include <cstdint>
#include <random>

namespace mp::bench {

inline Scene random_walk_scene(CurveKind kind, int points, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Scene scene;
    scene.curve.kind = kind;
    glm::dvec2 p{200.0, 300.0};
    double heading = 0.3;
    for (int i = 0; i < points; ++i) {
        scene.curve.points.push_back(p);
        if (kind == CurveKind::hermite)
            scene.curve.tangents.push_back(80.0 * glm::dvec2(std::cos(heading), std::sin(heading)));
        heading += 2.0 * (unit(rng) - 0.5);
        p += (30.0 + 90.0 * unit(rng)) * glm::dvec2(std::cos(heading), std::sin(heading));
    }
    return scene;
}

} // namespace mp::bench
