// Validation of the scene document: the one place that knows every limit a file or the editor can
// break. The JSON reader reports shape errors itself (missing, mistyped) and defers to this.
#include "scene.hpp"

#include "format_number.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

std::string num(double x) {
    return format_number(x);
}

Status check_vectors(const std::vector<glm::dvec2>& values, const std::string& field) {
    if (values.size() > max_control_points)
        return Error{"", field,
                     "has " + std::to_string(values.size()) + " entries, more than the limit of " +
                         std::to_string(max_control_points)};
    for (std::size_t i = 0; i < values.size(); ++i) {
        for (int axis = 0; axis < 2; ++axis) {
            const double x = values[i][axis];
            const std::string path = field + "/" + std::to_string(i) + "/" + std::to_string(axis);
            if (!std::isfinite(x)) return Error{"", path, "must be a finite number, got " + num(x)};
            if (std::fabs(x) > max_coordinate)
                return Error{"", path,
                             num(x) + " is outside the coordinate limit of +-" +
                                 num(max_coordinate)};
        }
    }
    return Status::ok();
}

} // namespace

Status validate(const Scene& scene) {
    const CurveSpec& curve = scene.curve;
    if (Status s = check_vectors(curve.points, "/curve/points"); !s) return s;
    if (Status s = check_vectors(curve.tangents, "/curve/tangents"); !s) return s;
    if (curve.kind == CurveKind::hermite && curve.tangents.size() != curve.points.size())
        return Error{
            "", "/curve/tangents",
            "a hermite curve needs one tangent per point: " + std::to_string(curve.points.size()) +
                " points but " + std::to_string(curve.tangents.size()) + " tangents"};
    if (!std::isfinite(curve.alpha) || curve.alpha < 0.0 || curve.alpha > 1.0)
        return Error{"", "/curve/alpha",
                     "must be between 0 (uniform) and 1 (chordal), got " + num(curve.alpha)};

    const MotionSpec& motion = scene.motion;
    if (!std::isfinite(motion.duration) || motion.duration < min_duration ||
        motion.duration > max_duration)
        return Error{"", "/motion/duration",
                     "must be at least " + num(min_duration) + " and at most " + num(max_duration) +
                         " seconds, got " + num(motion.duration)};
    const double resolution = motion.arc_length.resolution;
    if (!std::isfinite(resolution) || resolution < min_resolution || resolution > max_resolution)
        return Error{"", "/motion/arc_length/resolution",
                     "must be between " + num(min_resolution) + " and " + num(max_resolution) +
                         ", got " + num(resolution)};
    if (motion.arc_length.method == ArcLengthMethod::table) {
        // The arc-length table's size (arc_length.cpp: ceil(1 / resolution) intervals a segment).
        const double steps = std::max(1.0, std::ceil(1.0 / resolution - 1e-9));
        const double samples = static_cast<double>(segment_count(curve)) * (steps + 1.0);
        if (samples > max_table_samples)
            return Error{"", "/motion/arc_length/resolution",
                         num(resolution) + " makes a table of " + num(samples) + " samples for " +
                             std::to_string(segment_count(curve)) + " segments, more than the " +
                             "limit of " + num(max_table_samples) +
                             "; use a coarser resolution or the exact method"};
    }
    if (Status s = validate(motion.timing); !s) {
        Error e = s.error();
        e.field = "/motion/" + e.field;
        return e;
    }
    return Status::ok();
}

Status check_curve_complete(const CurveSpec& curve) {
    const std::size_t needed = curve.kind == CurveKind::bezier ? 4 : 2;
    if (curve.points.size() < needed)
        return Error{"", "/curve/points",
                     "a " + std::string(to_string(curve.kind)) + " curve needs at least " +
                         std::to_string(needed) + " points, got " +
                         std::to_string(curve.points.size())};
    return Status::ok();
}

} // namespace mp
