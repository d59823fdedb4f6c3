// The box a scene occupies, which the CLI frames and the editor fits its view to. GL-free.
#pragma once

#include <core/curve.hpp>
#include <core/scene.hpp>

#include <glm/vec2.hpp>

namespace mp {

// Control points, Hermite tangent arrow tips (P + T tangent_scale) and the curve itself (16
// samples per segment; Catmull-Rom and Hermite can leave the points' box). No points: lo > hi (an
// empty box, which ViewTransform::fit maps to the default view). Cost: O(points + 16 segments).
struct SceneBounds {
    glm::dvec2 lo{0.0}, hi{-1.0};
};
SceneBounds scene_bounds(const Scene& scene, const Curve& curve, double tangent_scale = 1.0 / 3.0);

} // namespace mp
