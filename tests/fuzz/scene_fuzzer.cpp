// libFuzzer target: the scene reader, and the motion built from whatever it accepts.
//
// Rejected input must come back as an Error that names the file and says something. Accepted
// input must round-trip through scene_to_json, and the Motion built from it must be defined at
// every t: finite, near its control points (a bound per curve kind, below), monotone along the
// path, consistent with its own arc-length table and ending bitwise on the last point. Any
// violation abort()s with a message so libFuzzer keeps the input as a crash artifact.
#include "core/motion.hpp"
#include "core/motion_plot.hpp"
#include "core/scene_json.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <span>
#include <string_view>

namespace {

constexpr std::string_view fuzz_file_name = "fuzz.json";

[[noreturn]] void fail(const char* what, double t) {
    std::fprintf(stderr, "scene_fuzzer: %s (t = %.17g)\n", what, t);
    std::abort();
}

void check(bool ok, const char* what, double t = std::numeric_limits<double>::quiet_NaN()) {
    if (!ok) fail(what, t);
}

bool finite(glm::dvec2 p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}
bool same_bits(glm::dvec2 a, glm::dvec2 b) {
    return a.x == b.x && a.y == b.y;
}

// An axis-aligned box the curve can not leave, derived only from the spec (not from the code
// under test):
//   linear, bezier: the box of the control points that take part in complete segments (a Bezier
//     segment lies in the convex hull of its four points; pending points are excluded).
//   hermite: P(u) = h00 P0 + h01 P1 + h10 T0 + h11 T1 with h00 + h01 = 1, both in [0, 1], and
//     |h10|, |h11| <= 4/27, so each axis leaves the points' box by at most 8/27 max |T|.
//   catmull-rom: a Hermite segment whose tangents (Barry-Goldman, any alpha in [0, 1], scaled to
//     the unit interval) are at most 4 times the longest chord D, phantom end chords included
//     (they equal the end chords); the overshoot is then <= 8/27 * 4 D < 1.2 D. 1.5 D is used.
// Plus a rounding allowance relative to the coordinates' magnitude.
struct Bound {
    glm::dvec2 lo{0.0}, hi{0.0};
    glm::dvec2 margin{0.0};

    bool contains(glm::dvec2 p) const {
        return p.x >= lo.x - margin.x && p.x <= hi.x + margin.x && p.y >= lo.y - margin.y &&
               p.y <= hi.y + margin.y;
    }
};

Bound bound_of(const mp::CurveSpec& spec) {
    Bound b;
    std::size_t used = spec.points.size();
    if (spec.kind == mp::CurveKind::bezier && mp::segment_count(spec) > 0)
        used = static_cast<std::size_t>(3 * mp::segment_count(spec) + 1);
    if (used == 0) return b; // the curve sits at (0, 0)
    const std::span<const glm::dvec2> points(spec.points.data(), used);
    b.lo = b.hi = points[0];
    double scale = 0.0;
    double longest_chord = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        b.lo = glm::min(b.lo, points[i]);
        b.hi = glm::max(b.hi, points[i]);
        scale = std::max({scale, std::abs(points[i].x), std::abs(points[i].y)});
        // hypot: the squares of chords of 1e-300 underflow, and the bound would collapse.
        const glm::dvec2 d = i > 0 ? points[i] - points[i - 1] : glm::dvec2(0.0);
        longest_chord = std::max(longest_chord, std::hypot(d.x, d.y));
    }
    glm::dvec2 overshoot{0.0};
    if (spec.kind == mp::CurveKind::hermite) {
        glm::dvec2 largest{0.0};
        for (std::size_t i = 0; i < used && i < spec.tangents.size(); ++i)
            largest = glm::max(largest, glm::abs(spec.tangents[i]));
        overshoot = largest * (8.0 / 27.0);
        scale = std::max({scale, largest.x, largest.y});
    } else if (spec.kind == mp::CurveKind::catmull_rom) {
        overshoot = glm::dvec2(1.5 * longest_chord);
    }
    const double rounding = 1e-9 * (scale + longest_chord) + 1e-300;
    b.margin = overshoot + glm::dvec2(rounding);
    return b;
}

void check_rejection(const mp::Error& error) {
    check(error.file == fuzz_file_name, "error does not name the file");
    check(!error.message.empty(), "error has no message");
    check(error.field.empty() || error.field.front() == '/', "error field is not a JSON path");
    const std::string text = error.describe();
    check(text.find(fuzz_file_name) != std::string::npos, "describe() drops the file name");
    check(text.find(error.message) != std::string::npos, "describe() drops the message");
}

// A motion of one span from the path's start to its end with one of the paper's profiles (every
// version 1 scene): forward only, finite speed, s(0) = 0 and s(1) = 1. Keyed motions (version 2)
// may go back, rest, jump (hold) or have an infinite speed at a vertical profile end.
bool is_classic(const mp::MotionSpec& m) {
    if (m.keys.size() != 2 || m.keys[0].place.point || m.keys[1].place.point) return false;
    if (m.keys[0].place.fraction != 0.0 || m.keys[1].place.fraction != 1.0) return false;
    const mp::ProfileKind k = m.spans.front().kind;
    return k == mp::ProfileKind::linear || k == mp::ProfileKind::sine ||
           k == mp::ProfileKind::sine_constant || k == mp::ProfileKind::trapezoid;
}

void check_sample(const mp::Motion& motion, const Bound& bound, const mp::MotionSample& sample,
                  double t, bool classic = true) {
    const double length = motion.length();
    const int n = motion.curve().segment_count();
    check(finite(sample.position), "position is not finite", t);
    check(bound.contains(sample.position), "position leaves the control points' bound", t);
    if (classic)
        check(std::isfinite(sample.v) && sample.v >= -1e-12, "velocity is negative or not finite",
              t);
    else
        check(!std::isnan(sample.v), "velocity is NaN", t);
    check(sample.s >= 0.0 && sample.s <= 1.0, "s outside [0, 1]", t);
    check(sample.t >= 0.0 && sample.t <= 1.0, "sample t outside [0, 1]", t);
    check(sample.param.u >= 0.0 && sample.param.u <= 1.0, "local u outside [0, 1]", t);
    if (n == 0) {
        check(sample.param.segment == 0, "segment index on a curve without segments", t);
        check(same_bits(sample.position, motion.curve().first_point()),
              "a curve without segments moves", t);
        return;
    }
    check(sample.param.segment >= 0 && sample.param.segment < n, "segment index out of range", t);
    check(same_bits(sample.position, motion.curve().position(sample.param)),
          "position differs from the curve at the sample's parameter", t);
    const double travelled = motion.arc_length().distance_at_param(sample.param);
    check(std::isfinite(travelled), "distance at the sample's parameter is not finite", t);
    check(std::abs(travelled - sample.s * length) <= 1e-9 * length,
          "arc length at the sample's parameter differs from s * L", t);
}

void check_motion(const mp::Scene& scene) {
    const mp::Motion motion(scene);
    const bool classic = is_classic(scene.motion);
    const mp::Curve& curve = motion.curve();
    const Bound bound = bound_of(scene.curve);
    const int n = curve.segment_count();

    check(n == mp::segment_count(scene.curve), "curve and spec disagree on the segment count");
    check(std::isfinite(motion.length()) && motion.length() >= 0.0, "length not finite");
    check(motion.curve().joint_continuity().size() == static_cast<std::size_t>(std::max(n - 1, 0)),
          "continuity report has the wrong number of joints");
    if (scene.curve.points.empty()) {
        check(same_bits(curve.first_point(), glm::dvec2(0.0)), "empty curve is not at (0, 0)");
    } else {
        check(same_bits(curve.first_point(), scene.curve.points.front()),
              "first point is not the first control point");
        if (n > 0) {
            const std::size_t last = scene.curve.kind == mp::CurveKind::bezier
                                         ? static_cast<std::size_t>(3 * n)
                                         : scene.curve.points.size() - 1;
            check(same_bits(curve.last_point(), scene.curve.points[last]),
                  "last point is not the last control point of a complete segment");
        }
    }

    constexpr int steps = 64;
    double previous_s = 0.0;
    double previous_distance = 0.0;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const mp::MotionSample sample = motion.at(t);
        check_sample(motion, bound, sample, t, classic);
        if (classic) check(sample.s >= previous_s - 1e-12, "s decreases as t grows", t);
        if (n > 0 && classic) {
            const double distance = motion.arc_length().distance_at_param(sample.param);
            check(distance >= previous_distance - 1e-9 * motion.length(),
                  "the ball moves backwards along the path", t);
            previous_distance = distance;
        }
        previous_s = sample.s;
    }

    const mp::MotionSample start = motion.at(0.0);
    const mp::MotionSample end = motion.at(1.0);
    const mp::KeyedTiming& keyed = motion.timing();
    check(start.s == keyed.key(0).place, "s(0) is not the first key's place");
    check(end.s == keyed.key(keyed.key_count() - 1).place, "s(1) is not the last key's place");
    if (classic) {
        check(same_bits(start.position, curve.first_point()), "at(0) is not the first point", 0.0);
        check(same_bits(end.position, curve.last_point()), "at(1) is not the last point", 1.0);
        check(end.s == 1.0 && start.s == 0.0, "s(0) != 0 or s(1) != 1");
    }

    // Outside [0, 1] t is clamped; just inside it the sample is still defined.
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (double t : {-inf, -1.0, -0.0, 1e-300, std::nextafter(1.0, 0.0), 1.0 + 1e-15, 2.0, inf}) {
        const mp::MotionSample sample = motion.at(t);
        check_sample(motion, bound, sample, t, classic);
        if (t <= 0.0) check(same_bits(sample.position, start.position), "at(t < 0) != at(0)", t);
        if (t > 1.0) check(same_bits(sample.position, end.position), "at(t > 1) != at(1)", t);
    }

    // Playback far from the start stays defined (time is taken modulo the duration).
    const double duration = motion.duration();
    for (double seconds : {0.0, 0.5 * duration, duration, 1e3 * duration + 0.25, 1e9}) {
        for (auto mode : {mp::Motion::Playback::once, mp::Motion::Playback::loop,
                          mp::Motion::Playback::ping_pong})
            check_sample(motion, bound, motion.at_time(seconds, mode), seconds, classic);
    }
    check(same_bits(motion.at_time(0.0, mp::Motion::Playback::loop).position, start.position),
          "loop playback does not start at the first point", 0.0);

    mp::MotionStepper stepper(motion, 7);
    mp::MotionSample last_step;
    int count = 0;
    while (!stepper.done()) {
        last_step = stepper.next();
        check_sample(motion, bound, last_step, last_step.t, classic);
        ++count;
    }
    check(count == 8, "stepper with 7 steps does not give 8 samples");
    check(last_step.t == 1.0 && same_bits(last_step.position, end.position),
          "stepper stops short of the end", last_step.t);

    constexpr int plot_points = 32;
    for (const auto& series : {mp::profile_velocity_series(motion.timing(), plot_points),
                               mp::profile_distance_series(motion.timing(), plot_points),
                               mp::measured_velocity_series(motion, plot_points)}) {
        for (const glm::dvec2& point : series)
            check(finite(point), "plot series not finite");
    }
    check(!classic || std::isfinite(mp::max_velocity_deviation(motion, plot_points)),
          "velocity deviation not finite");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const mp::Expected<mp::Scene> scene = mp::parse_scene(text, fuzz_file_name);
    if (!scene) {
        check_rejection(scene.error());
        return 0;
    }
    check(mp::validate(*scene).is_ok(), "parse_scene accepted a scene validate() refuses");

    const mp::Expected<mp::Scene> again =
        mp::parse_scene(mp::scene_to_json(*scene), fuzz_file_name);
    check(again.has_value(), "scene_to_json output does not parse back");
    check(*again == *scene, "scene round trip is not exact");

    check_motion(*scene);
    return 0;
}
