// The heading of the moving object: the direction of the path's tangent at the ball, as an angle
// that is continuous (unwrapped: it goes past +-pi instead of jumping by 2 pi) along the whole
// path. At a true corner (a joint where the tangent direction jumps, e.g. every inner point of a
// linear path) the raw tangent jumps; there the heading turns over a set number of frames with a
// sine ease, centred on the moment the ball passes the corner, as an animator would draw it.
//
// HeadingTrack is derived data built from a Motion (rebuild it when the motion changes);
// heading_at() evaluates it at a time. Angles in radians, counter-clockwise, scene y up.
#pragma once

#include "motion.hpp"

#include <vector>

namespace mp {

// Joints whose tangent directions differ by more than this are corners (radians). Catmull-Rom
// and Hermite joints are C1 and differ by rounding only; a visible kink is far above it.
inline constexpr double heading_corner_angle = 1e-6;

struct HeadingOptions {
    double angle_offset = 0.0;  // radians, added to every heading
    int corner_turn_frames = 6; // frames at the motion's fps over which a corner turns; 0 snaps
};

// One corner: at the joint after segment `segment`, the raw heading steps by `turn` (in
// (-pi, pi]); the eased turn runs over normalized time [t0, t1] around t (when the ball is there).
struct HeadingCorner {
    int segment = 0;
    double turn = 0.0;
    double t = 0.0, t0 = 0.0, t1 = 0.0;
};

struct HeadingTrack {
    // Unwrapped raw heading sampled at u = j / n over each segment: segment i has samples
    // [first[i], first[i + 1]) (n = first[i + 1] - first[i] - 1 pieces). Samples are close enough
    // (< pi / 8 apart) that the exact atan2 at any u picks its 2 pi branch from them.
    std::vector<double> samples;
    std::vector<int> first;
    std::vector<HeadingCorner> corners;
    double angle_offset = 0.0;
    double seconds_per_t = 0.0; // the motion's duration
};

// Cost: O(segments x samples per segment) tangent evaluations plus one bisection on s(t) (about
// 60 motion evaluations) per corner. A motion without segments gives a track of heading 0.
HeadingTrack make_heading_track(const Motion& motion, HeadingOptions options);

struct HeadingSample {
    double angle = 0.0;         // radians, unwrapped, offset included
    double angular_speed = 0.0; // d angle / dt in radians per second (curvature x speed, plus the
                                // eased corner turns)
};

// The heading at a motion sample (motion.at(t)). Precondition: `track` was built from `motion`.
HeadingSample heading_at(const HeadingTrack& track, const Motion& motion,
                         const MotionSample& sample);
HeadingSample heading_at(const HeadingTrack& track, const Motion& motion, double t);

// The raw path heading at a curve parameter (unwrapped along the track, no corner easing, no
// offset). Precondition as above.
double path_heading(const HeadingTrack& track, const Curve& curve, CurveParam p);

// The tangent direction of a segment at u (unit length), taking the direction of the chord
// around u where the derivative vanishes (a Bezier handle on its anchor); {1, 0} for a point.
glm::dvec2 tangent_direction(const CubicSegment& segment, double u);

} // namespace mp
