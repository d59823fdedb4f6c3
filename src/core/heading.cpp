#include "heading.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mp {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;
// Samples per segment: start coarse, double until neighbours are < pi / 8 apart (so the branch
// picked against the linear interpolation between them is the right one), at most this many.
constexpr int min_pieces = 8;
constexpr int max_pieces = 4096;
constexpr double max_sample_step = pi / 8.0;

// x - y wrapped into (-pi, pi].
double wrapped_difference(double x, double y) {
    double d = std::remainder(x - y, two_pi);
    if (d <= -pi) d += two_pi;
    return d;
}

// |c| + |b| + |a|: the scale of a segment's derivative, 0 exactly when the segment is a point.
double derivative_scale(const CubicSegment& s) {
    return glm::length(s.c) + glm::length(s.b) + glm::length(s.a);
}

double raw_angle(const CubicSegment& s, double u) {
    const glm::dvec2 d = tangent_direction(s, u);
    return std::atan2(d.y, d.x);
}

// The sine ease of the corner turn over x in [0, 1] and its derivative in x.
double ease(double x) {
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    return 0.5 - 0.5 * std::cos(pi * x);
}
double ease_slope(double x) {
    if (x <= 0.0 || x >= 1.0) return 0.0;
    return 0.5 * pi * std::sin(pi * x);
}

// The first normalized time in [lo, 1] at which s(t) reaches `s_target` (s is non-decreasing;
// the timing alone, no arc-length lookup). Bisection until the bracket stops shrinking.
double time_at_place(const KeyedTiming& timing, double s_target, double lo) {
    double hi = 1.0;
    for (int i = 0; i < 64 && hi - lo > 0.0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (timing.evaluate(mid).s < s_target)
            lo = mid;
        else
            hi = mid;
    }
    return hi;
}

} // namespace

glm::dvec2 tangent_direction(const CubicSegment& segment, double u) {
    const glm::dvec2 d = segment.derivative(u);
    const double scale = derivative_scale(segment);
    if (scale == 0.0) return {1.0, 0.0};
    if (glm::length(d) > 1e-9 * scale) return glm::normalize(d);
    // A vanishing derivative (a handle on its anchor): the chord around u has the limit direction.
    constexpr double h = 1e-4;
    const glm::dvec2 chord =
        segment.position(std::min(u + h, 1.0)) - segment.position(std::max(u - h, 0.0));
    const double n = glm::length(chord);
    return n > 0.0 ? chord / n : glm::dvec2(1.0, 0.0);
}

HeadingTrack make_heading_track(const Motion& motion, HeadingOptions options) {
    HeadingTrack track;
    track.angle_offset = options.angle_offset;
    track.seconds_per_t = motion.duration();
    const Curve& curve = motion.curve();
    const int n = curve.segment_count();
    track.first.push_back(0);
    double previous_end = 0.0;
    bool have_previous = false;
    std::vector<double> raw;
    for (int i = 0; i < n; ++i) {
        const CubicSegment& s = curve.segment(i);
        int pieces = min_pieces;
        for (;;) {
            raw.clear();
            double step = 0.0;
            for (int j = 0; j <= pieces; ++j) {
                raw.push_back(raw_angle(s, static_cast<double>(j) / pieces));
                if (j > 0) step = std::max(step, std::fabs(wrapped_difference(raw[j], raw[j - 1])));
            }
            if (step < max_sample_step || pieces >= max_pieces) break;
            pieces *= 2;
        }
        // Unwrap: each sample on the branch nearest its predecessor; the segment's first sample
        // nearest the previous segment's end (a smooth joint continues, a corner steps by its
        // turn in (-pi, pi]).
        double value =
            have_previous ? previous_end + wrapped_difference(raw[0], previous_end) : raw[0];
        const bool zero_length = derivative_scale(s) == 0.0;
        if (zero_length && have_previous) value = previous_end; // a repeated point keeps heading
        if (have_previous && !zero_length) {
            const double turn = value - previous_end;
            if (std::fabs(turn) > heading_corner_angle)
                track.corners.push_back({i - 1, turn, 0.0, 0.0, 0.0});
        }
        for (int j = 0; j <= pieces; ++j) {
            if (j > 0 && !zero_length) value += wrapped_difference(raw[j], raw[j - 1]);
            track.samples.push_back(value);
        }
        track.first.push_back(static_cast<int>(track.samples.size()));
        previous_end = value;
        have_previous = have_previous || !zero_length;
    }
    // When the ball passes each corner, and the window of its eased turn.
    const double length = motion.length();
    const double duration = motion.duration();
    const double window = duration > 0.0 && motion.fps() > 0.0
                              ? options.corner_turn_frames / motion.fps() / duration
                              : 0.0;
    double after = 0.0; // corners come in path order: each is reached after the one before
    for (HeadingCorner& c : track.corners) {
        const double s_joint =
            length > 0.0 ? motion.arc_length().segment_start(c.segment + 1) / length : 0.0;
        c.t = time_at_place(motion.timing(), s_joint, after);
        after = c.t * (1.0 - 1e-15); // a hair before, so a corner at the same place finds it
        c.t0 = c.t - 0.5 * window;
        c.t1 = c.t + 0.5 * window;
    }
    return track;
}

double path_heading(const HeadingTrack& track, const Curve& curve, CurveParam p) {
    const int n = static_cast<int>(track.first.size()) - 1;
    if (n <= 0 || curve.segment_count() != n) return 0.0;
    const int i = std::clamp(p.segment, 0, n - 1);
    const double u = std::clamp(p.u, 0.0, 1.0);
    const int first = track.first[static_cast<std::size_t>(i)];
    const int pieces = track.first[static_cast<std::size_t>(i) + 1] - first - 1;
    const double x = u * pieces;
    const int j = std::min(static_cast<int>(x), pieces - 1);
    const double a0 = track.samples[static_cast<std::size_t>(first + j)];
    const double a1 = track.samples[static_cast<std::size_t>(first + j + 1)];
    const double guess = a0 + (a1 - a0) * (x - j);
    // A zero-length segment keeps the heading it was given (its own tangent is meaningless).
    const CubicSegment& s = curve.segment(i);
    if (derivative_scale(s) == 0.0) return a0;
    return guess + wrapped_difference(raw_angle(s, u), guess);
}

HeadingSample heading_at(const HeadingTrack& track, const Motion& motion,
                         const MotionSample& sample) {
    HeadingSample out;
    const Curve& curve = motion.curve();
    if (curve.segment_count() == 0) {
        out.angle = track.angle_offset;
        return out;
    }
    out.angle = path_heading(track, curve, sample.param) + track.angle_offset;
    // Within a segment: d angle / dt = curvature x speed, kappa = cross(P', P'') / |P'|^3.
    const CubicSegment& s =
        curve.segment(std::clamp(sample.param.segment, 0, curve.segment_count() - 1));
    const glm::dvec2 d1 = s.derivative(sample.param.u), d2 = s.second_derivative(sample.param.u);
    const double speed_du = glm::length(d1);
    const double seconds = track.seconds_per_t;
    if (speed_du > 0.0 && seconds > 0.0) {
        const double kappa = (d1.x * d2.y - d1.y * d2.x) / (speed_du * speed_du * speed_du);
        out.angular_speed = kappa * sample.v * motion.length() / seconds;
    }
    // Corners: the raw heading already holds the full turn once the ball is past the joint; the
    // eased share replaces that step by a sine ramp over [t0, t1]. Corners are in path order, so
    // their times (and windows, all of one width) increase: only those whose window holds t
    // contribute (found by binary search), plus a corner the ball is waiting at (a key on it),
    // whose turn is due but not in the raw heading yet.
    const auto& corners = track.corners;
    const double t = sample.t;
    auto first = std::upper_bound(corners.begin(), corners.end(), t,
                                  [](double x, const HeadingCorner& c) { return x < c.t1; });
    for (auto c = first; c != corners.end() && c->t0 < t; ++c) {
        const bool past = sample.param.segment > c->segment;
        const double width = c->t1 - c->t0;
        const double x = (t - c->t0) / width;
        out.angle += c->turn * (ease(x) - (past ? 1.0 : 0.0));
        if (seconds > 0.0) out.angular_speed += c->turn * ease_slope(x) / (width * seconds);
    }
    if (sample.param.u >= 1.0) {
        auto at_joint = std::lower_bound(
            corners.begin(), first, sample.param.segment,
            [](const HeadingCorner& c, int segment) { return c.segment < segment; });
        if (at_joint != first && at_joint->segment == sample.param.segment)
            out.angle += at_joint->turn;
    }
    return out;
}

HeadingSample heading_at(const HeadingTrack& track, const Motion& motion, double t) {
    return heading_at(track, motion, motion.at(t));
}

} // namespace mp
