// The scene document: what a file holds and what the editor edits.
#pragma once

#include "arc_length.hpp"
#include "curve_spec.hpp"
#include "timing.hpp"

namespace mp {

inline constexpr int scene_format_version = 1;

struct MotionSpec {
    TimingFunction timing;
    double duration = 3.0; // seconds of playback, > 0
    ArcLengthOptions arc_length;
    bool operator==(const MotionSpec&) const = default;
};

struct Scene {
    CurveSpec curve;
    MotionSpec motion;
    bool operator==(const Scene&) const = default;
};

// Checks everything a file or the editor could get wrong: finite coordinates within
// max_coordinate, point count <= max_control_points, tangent count for hermite, alpha in [0, 1],
// duration in (0, 1e6], resolution in [1e-4, 1], timing validate(). Error fields are JSON paths
// ("/curve/points/3/0", "/motion/k1").
Status validate(const Scene& scene);

} // namespace mp
