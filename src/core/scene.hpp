// The scene document: what a file holds and what the editor edits.
#pragma once

#include "arc_length.hpp"
#include "curve_spec.hpp"
#include "timing.hpp"

namespace mp {

inline constexpr int scene_format_version = 1;

// Limits validate() enforces (besides max_control_points and max_coordinate of curve_spec.hpp).
inline constexpr double max_duration = 1e6; // seconds
// Shorter durations make speeds (length / duration) overflow a double for large curves; a
// microsecond is far below one displayed frame.
inline constexpr double min_duration = 1e-6;   // seconds
inline constexpr double min_resolution = 1e-4; // table method u step
inline constexpr double max_resolution = 1.0;
// The table method stores one distance per sample: segments x (ceil(1 / resolution) + 1) doubles.
// Capped so that every valid scene costs a bounded amount (2^22 samples = 32 MiB); without it
// 100 000 points at resolution 1e-4 would ask for 8 GB.
inline constexpr double max_table_samples = 4194304.0;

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
// duration in [1e-6, 1e6], resolution in [1e-4, 1], a table of at most max_table_samples
// samples, timing validate(). Error fields are JSON paths
// ("/curve/points/3/0", "/motion/k1").
// Degenerate curves (0 or 1 points, a Bezier with fewer than 4) pass: the editor builds them point
// by point and Motion handles them. Error fields are as above; the file name is left empty.
Status validate(const Scene& scene);

// What a scene file must have on top of validate(): a curve with at least one segment, i.e. at
// least 2 points (bezier: 4). Field "/curve/points". The reader applies it unless told otherwise
// (scene_json.hpp, SceneReadOptions).
Status check_curve_complete(const CurveSpec& curve);

} // namespace mp
