#include "scene_bounds.hpp"

#include <glm/common.hpp>

#include <cmath>

namespace mp {

SceneBounds scene_bounds(const Scene& scene, const Curve& curve, double tangent_scale) {
    SceneBounds b;
    b.lo = glm::dvec2(INFINITY);
    b.hi = glm::dvec2(-INFINITY);
    auto grow = [&b](glm::dvec2 p) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    };
    const CurveSpec& spec = scene.curve;
    for (glm::dvec2 p : spec.points)
        grow(p);
    if (spec.kind == CurveKind::hermite && spec.tangents.size() == spec.points.size())
        for (std::size_t i = 0; i < spec.points.size(); ++i)
            grow(spec.points[i] + spec.tangents[i] * tangent_scale);
    constexpr int samples_per_segment = 16;
    for (const CubicSegment& s : curve.segments())
        for (int k = 1; k < samples_per_segment; ++k)
            grow(s.position(static_cast<double>(k) / samples_per_segment));
    if (spec.points.empty()) return SceneBounds{};
    return b;
}

} // namespace mp
