#include "point_role.hpp"

namespace mp {

PointRole point_role(const CurveSpec& spec, int i) {
    if (spec.kind != CurveKind::bezier || i < 0 || i >= static_cast<int>(spec.points.size()))
        return PointRole::point;
    const int segments = segment_count(spec);
    if (segments == 0 || i > 3 * segments) return PointRole::pending;
    return i % 3 == 0 ? PointRole::anchor : PointRole::handle;
}

} // namespace mp
