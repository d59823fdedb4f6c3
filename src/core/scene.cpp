// Validation of the scene document: the one place that knows every limit a file or the editor can
// break. The JSON reader reports shape errors itself (missing, mistyped) and defers to this.
#include "scene.hpp"

#include "format_number.hpp"
#include "keyed_timing.hpp"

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
    if (Status s = check_vectors(curve.tangents_in, "/curve/tangents_in"); !s) return s;
    if (!curve.tangents_in.empty() && curve.tangents_in.size() != curve.points.size())
        return Error{
            "", "/curve/tangents_in",
            "when given, one in tangent per point: " + std::to_string(curve.points.size()) +
                " points but " + std::to_string(curve.tangents_in.size()) + " in tangents"};
    if (!curve.handle_types.empty() && curve.handle_types.size() != curve.points.size())
        return Error{
            "", "/curve/handle_types",
            "when given, one handle type per point: " + std::to_string(curve.points.size()) +
                " points but " + std::to_string(curve.handle_types.size()) + " handle types"};
    if (!std::isfinite(curve.alpha) || curve.alpha < 0.0 || curve.alpha > 1.0)
        return Error{"", "/curve/alpha",
                     "must be between 0 (uniform) and 1 (chordal), got " + num(curve.alpha)};

    const MotionSpec& motion = scene.motion;
    if (!std::isfinite(motion.fps) || motion.fps <= 0.0 || motion.fps > max_fps)
        return Error{"", "/motion/fps",
                     "must be more than 0 and at most " + num(max_fps) +
                         " frames per second, got " + num(motion.fps)};
    const double duration = motion.duration();
    // Zero or negative durations are left to the key checks below, which name the key at fault.
    if (!motion.keys.empty() && (!std::isfinite(duration) || duration > max_duration ||
                                 (duration > 0.0 && duration < min_duration)))
        return Error{"", "/motion/duration",
                     "must be at least " + num(min_duration) + " and at most " + num(max_duration) +
                         " seconds, got " + num(duration)};
    // The places as fractions for validate_keys; point keys are checked here, against the curve.
    std::vector<ResolvedKey> resolved;
    resolved.reserve(motion.keys.size());
    for (std::size_t i = 0; i < motion.keys.size(); ++i) {
        const Key& k = motion.keys[i];
        double place = k.place.fraction;
        if (k.place.point) {
            const int p = *k.place.point;
            const std::string path = "/motion/keys/" + std::to_string(i) + "/at/point";
            if (p < 0 || static_cast<std::size_t>(p) >= curve.points.size())
                return Error{"", path,
                             "no control point " + std::to_string(p) + " (the curve has " +
                                 std::to_string(curve.points.size()) + " points)"};
            if (curve.kind == CurveKind::bezier && p % 3 != 0)
                return Error{"", path,
                             "point " + std::to_string(p) +
                                 " is a Bezier handle; only anchors (0, 3, 6, ...) can be keyed"};
            place = 0.0; // resolved by the motion; any fraction passes validate_keys
        }
        resolved.push_back({k.time, place, k.smooth});
    }
    if (Status s = validate_keys(resolved, motion.spans); !s) {
        Error e = s.error();
        e.field = "/motion/" + e.field;
        return e;
    }
    const double resolution = motion.arc_length.resolution;
    if (!std::isfinite(resolution) || resolution < min_resolution || resolution > max_resolution)
        return Error{"", "/motion/arc_length/resolution",
                     "must be between " + num(min_resolution) + " and " + num(max_resolution) +
                         ", got " + num(resolution)};
    if (motion.arc_length.method == ArcLengthMethod::table) {
        // The arc-length table's size: arc_length_table_steps + 1 samples a segment.
        const double steps = arc_length_table_steps(resolution);
        const double samples = static_cast<double>(segment_count(curve)) * (steps + 1.0);
        if (samples > max_table_samples)
            return Error{"", "/motion/arc_length/resolution",
                         num(resolution) + " makes a table of " + num(samples) + " samples for " +
                             std::to_string(segment_count(curve)) + " segments, more than the " +
                             "limit of " + num(max_table_samples) +
                             "; use a coarser resolution or the exact method"};
    }
    if (Status s = validate_moving_object(scene.object); !s) return s;
    if (scene.reference_image)
        if (Status s = validate_reference_image(*scene.reference_image); !s) return s;
    return Status::ok();
}

std::vector<Key> MotionSpec::two_keys(double duration) {
    std::vector<Key> keys(2);
    keys[1].time = duration;
    keys[1].place.fraction = 1.0;
    return keys;
}

void MotionSpec::set_duration(double seconds) {
    const double now = duration();
    if (keys.size() < 2 || !(now > 0.0)) {
        keys = two_keys(seconds);
        spans.resize(1);
        return;
    }
    const double scale = seconds / now;
    for (Key& k : keys)
        k.time *= scale;
    keys.front().time = 0.0;    // 0 * inf would be NaN
    keys.back().time = seconds; // exactly, whatever the product rounds to
}

long last_frame_of(double duration, double fps) {
    if (!(duration > 0.0) || !(fps > 0.0) || !std::isfinite(duration * fps)) return 0;
    auto n = static_cast<long>(std::floor(duration * fps));
    // The product rounds once; the frame times decide, one step either way at most.
    if (frame_time(n + 1, fps) <= duration)
        ++n;
    else if (n > 0 && frame_time(n, fps) > duration)
        --n;
    return n;
}

long MotionSpec::last_frame() const {
    return last_frame_of(duration(), fps);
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
