// The scene document: what a file holds and what the editor edits.
#pragma once

#include "arc_length.hpp"
#include "curve_spec.hpp"
#include "moving_object.hpp"
#include "reference_image_spec.hpp"
#include "timing.hpp"

#include <optional>
#include <vector>

namespace mp {

// The version the writer writes. The reader reads 1 (one profile over the whole path, read as one
// span from place 0 at time 0 to place 1 at the duration) and 2 (keys and spans).
inline constexpr int scene_format_version = 2;

// Limits validate() enforces (besides max_control_points and max_coordinate of curve_spec.hpp).
inline constexpr double max_duration = 1e6; // seconds
// Shorter durations make speeds (length / duration) overflow a double for large curves; a
// microsecond is far below one displayed frame.
inline constexpr double min_duration = 1e-6;   // seconds
inline constexpr double min_resolution = 1e-4; // table method u step
inline constexpr double max_resolution = 1.0;
inline constexpr double default_fps = 24.0;
inline constexpr double max_fps = 1000.0;
// The table method stores one distance per sample: segments x (ceil(1 / resolution) + 1) doubles.
// Capped so that every valid scene costs a bounded amount (2^22 samples = 32 MiB); without it
// 100 000 points at resolution 1e-4 would ask for 8 GB.
inline constexpr double max_table_samples = 4194304.0;

// Where a key pins the motion: a fraction of the path length in [0, 1], or a control point (the
// key then follows that point when the path is edited; for a Bezier only anchors, 0, 3, 6, ...).
struct KeyPlace {
    double fraction = 0.0;    // used when point is empty
    std::optional<int> point; // control point index
    static KeyPlace at_fraction(double f) { return {f, std::nullopt}; }
    static KeyPlace at_point(int index) { return {0.0, index}; }
    bool operator==(const KeyPlace&) const = default;
};

struct Key {
    double time = 0.0; // seconds; the first key is at 0, the last at the duration
    KeyPlace place;
    bool smooth = false; // the same speed on both sides (keyed_timing.hpp)
    bool operator==(const Key&) const = default;
};

// The motion: keys K0..Km (m >= 1) with one profile per span between them (keyed_timing.hpp),
// frames at fps, and the arc-length method. The default is one sine span over 3 s from the path's
// start to its end, which is what a version 1 file with the sine profile means.
struct MotionSpec {
    // (0 s, place 0) and (duration, place 1): the keys of a version 1 motion.
    static std::vector<Key> two_keys(double duration);
    double fps = default_fps; // frame n is at n / fps seconds, n = 0 .. floor(duration * fps)
    std::vector<Key> keys = two_keys(3.0);
    std::vector<TimingFunction> spans = std::vector<TimingFunction>(1);
    ArcLengthOptions arc_length;

    // The last key's time (0 without keys).
    double duration() const { return keys.empty() ? 0.0 : keys.back().time; }
    // Scales every key time by seconds / duration(), so the keys keep their share of the motion
    // (the editor's duration field). With fewer than 2 keys or a duration <= 0, the keys become
    // (0, place 0) and (seconds, place 1).
    void set_duration(double seconds);
    // Frame count minus one: last_frame_of(duration(), fps).
    long last_frame() const;
    bool operator==(const MotionSpec&) const = default;
};

// The seconds of frame n: n / fps exactly (one division).
inline double frame_time(long n, double fps) {
    return static_cast<double>(n) / fps;
}
// The last frame of a motion of `duration` seconds: the largest n with frame_time(n, fps) <=
// duration, i.e. floor(duration fps) as the frames themselves compute it, so 0.7 s at 30 fps
// (20.999999999999996 as a product of doubles) has its frame 21 at 21 / 30 = 0.7 s. 0 when either
// is not positive. The one frame rule of sample --fps, render --out-dir, videos and exports.
long last_frame_of(double duration, double fps);

struct Scene {
    CurveSpec curve;
    MotionSpec motion;
    MovingObject object{};                               // "/object", written when not the ball
    std::optional<ReferenceImageSpec> reference_image{}; // "/reference_image", when there is one
    bool operator==(const Scene&) const = default;
};

// Checks everything a file or the editor could get wrong: finite coordinates within
// max_coordinate, point count <= max_control_points, tangent count for hermite, alpha in [0, 1],
// fps in (0, 1000], the keys and spans (validate_keys of keyed_timing.hpp; a point key names an
// existing point, for a Bezier an anchor), duration in [1e-6, 1e6], resolution in [1e-4, 1], a
// table of at most max_table_samples samples. Error fields are JSON paths ("/curve/points/3/0",
// "/motion/keys/2/time", "/motion/spans/0/k1").
// Degenerate curves (0 or 1 points, a Bezier with fewer than 4) pass: the editor builds them point
// by point and Motion handles them. Error fields are as above; the file name is left empty.
Status validate(const Scene& scene);

// What a scene file must have on top of validate(): a curve with at least one segment, i.e. at
// least 2 points (bezier: 4). Field "/curve/points". The reader applies it unless told otherwise
// (scene_json.hpp, SceneReadOptions).
Status check_curve_complete(const CurveSpec& curve);

} // namespace mp
