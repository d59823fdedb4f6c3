// `motionpath info SCENE [--method exact|table] [--resolution R]`: one JSON object describing the
// curve (kind, points, segments, pending points, length, each joint's continuity) and the motion
// (fps; the keys with time, frame, place, distance and the speed on both sides, speed jumps
// flagged; the spans with their profiles and parameters; duration; arc-length method).
#include "cli.hpp"
#include "command_args.hpp"

#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <ostream>
#include <string>

namespace mp::cli {

namespace {

constexpr std::string_view usage =
    R"(usage: motionpath info SCENE [--method exact|table] [--resolution R]
  Prints one JSON object: kind, points, segments, pending_points, length, continuity (one entry
  per joint between segments i and i + 1), motion (the first span's profile and parameters, as
  version 1 described the whole motion), fps, keys (time, frame = time x fps, place, distance
  along the path, smooth, speed_before/speed_after in path units per second, continuity, jump),
  spans (profile and parameters, from and to key), speed_jumps (keys whose two speeds differ),
  duration, average_speed (length / duration) and arc_length (method, resolution).
  --method M       arc-length method used for the length, exact or table (default: the scene's)
  --resolution R   table method u step, 0.0001 to 1 (default: the scene's)
)";

nlohmann::ordered_json describe_motion(const TimingFunction& timing) {
    nlohmann::ordered_json m;
    m["profile"] = std::string(to_string(timing.kind));
    switch (timing.kind) {
    case ProfileKind::linear:
    case ProfileKind::sine:
        break;
    case ProfileKind::sine_constant:
        m["k1"] = timing.sine_constant.k1;
        m["k2"] = timing.sine_constant.k2;
        break;
    case ProfileKind::trapezoid:
        m["t1"] = timing.trapezoid.t1;
        m["t2"] = timing.trapezoid.t2;
        m["v"] = timing.trapezoid.v;
        m["derived"] = std::string(to_string(timing.derived));
        break;
    case ProfileKind::hold:
    case ProfileKind::min_jerk:
        break;
    case ProfileKind::cubic_bezier:
        m["x1"] = timing.cubic_bezier.x1;
        m["y1"] = timing.cubic_bezier.y1;
        m["x2"] = timing.cubic_bezier.x2;
        m["y2"] = timing.cubic_bezier.y2;
        break;
    case ProfileKind::preset:
        m["name"] = std::string(to_string(timing.preset));
        break;
    }
    return m;
}

// A speed for JSON: JSON has no infinity, so an infinite speed (a vertical profile end) is the
// string "infinite" (or "-infinite").
nlohmann::ordered_json speed_value(double v) {
    if (std::isfinite(v)) return v;
    return v > 0 ? "infinite" : "-infinite";
}

nlohmann::ordered_json describe_keys(const Scene& scene, const Motion& motion) {
    const KeyedTiming& timing = motion.timing();
    const double length = motion.length();
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (int i = 0; i < timing.key_count(); ++i) {
        const Key& given = scene.motion.keys[static_cast<std::size_t>(i)];
        const ResolvedKey& k = timing.key(i);
        const KeySpeeds speeds = timing.speeds(i);
        nlohmann::ordered_json j;
        j["time"] = k.time;
        j["frame"] = k.time * scene.motion.fps;
        if (given.place.point)
            j["place"] = {{"point", *given.place.point}, {"fraction", k.place}};
        else
            j["place"] = k.place;
        j["distance"] = k.place * length;
        j["smooth"] = k.smooth;
        j["speed_before"] = speed_value(speeds.before * length);
        j["speed_after"] = speed_value(speeds.after * length);
        j["continuity"] = std::string(to_string(speeds.continuity));
        j["jump"] = speeds.jump;
        keys.push_back(std::move(j));
    }
    return keys;
}

} // namespace

int info_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    static constexpr std::array<OptionSpec, 3> options{
        {{"--method"}, {"--resolution"}, {"--help", false}}};
    const Expected<ParsedArgs> parsed = parse_args(args, options);
    if (!parsed) return usage_error(err, "info", parsed.error(), usage);
    if (parsed->has("--help")) {
        out << usage;
        return exit_ok;
    }
    const Expected<std::string_view> scene_path = scene_argument(*parsed);
    if (!scene_path) return usage_error(err, "info", scene_path.error(), usage);
    const Expected<ArcLengthOverrides> overrides = parse_arc_length_overrides(*parsed);
    if (!overrides) return usage_error(err, "info", overrides.error(), usage);

    const std::string path(*scene_path);
    Expected<Scene> scene = read_scene_file(path);
    if (!scene) {
        err << "motionpath info: " << scene.error().describe() << "\n";
        return exit_bad_input;
    }
    Scene s = std::move(scene).value();
    s.motion.arc_length = overrides->applied_to(s.motion.arc_length);
    const Motion motion(s);

    nlohmann::ordered_json info;
    info["file"] = path;
    info["kind"] = std::string(to_string(s.curve.kind));
    info["points"] = s.curve.points.size();
    info["segments"] = motion.curve().segment_count();
    info["pending_points"] = pending_point_count(s.curve);
    if (s.curve.kind == CurveKind::catmull_rom) info["alpha"] = s.curve.alpha;
    info["length"] = motion.length();
    nlohmann::ordered_json continuity = nlohmann::ordered_json::array();
    for (Continuity c : motion.curve().joint_continuity())
        continuity.push_back(std::string(to_string(c)));
    info["continuity"] = std::move(continuity);
    info["motion"] = describe_motion(s.motion.spans.front());
    info["fps"] = s.motion.fps;
    info["keys"] = describe_keys(s, motion);
    nlohmann::ordered_json spans = nlohmann::ordered_json::array();
    for (int i = 0; i < motion.timing().span_count(); ++i) {
        nlohmann::ordered_json span = describe_motion(motion.timing().given_profile(i));
        span["from_key"] = i;
        span["to_key"] = i + 1;
        const TimingFunction& used = motion.timing().span_profile(i);
        if (!(used == motion.timing().given_profile(i))) // smooth keys moved its handles
            span["smoothed"] = describe_motion(used);
        spans.push_back(std::move(span));
    }
    info["spans"] = std::move(spans);
    int jumps = 0;
    for (int i = 0; i < motion.timing().key_count(); ++i)
        jumps += motion.timing().speeds(i).jump ? 1 : 0;
    info["speed_jumps"] = jumps;
    info["duration"] = s.motion.duration();
    info["average_speed"] = motion.length() / s.motion.duration();
    info["arc_length"] = {{"method", std::string(to_string(s.motion.arc_length.method))},
                          {"resolution", s.motion.arc_length.resolution}};
    // File names need not be UTF-8 on Linux; JSON output must be: bytes that are not UTF-8 are
    // printed as U+FFFD instead of making dump() throw.
    out << info.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    out.flush();
    if (!out) {
        err << "motionpath info: cannot write the output\n";
        return exit_internal_error;
    }
    return exit_ok;
}

} // namespace mp::cli
