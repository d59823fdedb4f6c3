// `motionpath sample SCENE [--steps N | --fps F] [--method exact|table] [--resolution R]`: the
// motion as CSV, one row per fixed time step (the paper's steps 1-5 with t = i / N) or per frame
// (frame n at n / F seconds, n = 0 .. floor(duration F)).
#include "cli.hpp"
#include "command_args.hpp"

#include "core/motion.hpp"
#include "core/sample_csv.hpp"
#include "io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <thread>

namespace mp::cli {

namespace {

constexpr std::string_view usage =
    R"(usage: motionpath sample SCENE [--steps N | --fps F] [--method exact|table] [--resolution R]
  Prints CSV "t,s,u,x,y,v": N + 1 rows at t = i / N (t normalized time, s normalized distance,
  u the curve parameter U in [0, segments], (x, y) the position, v = ds/dt), each number in
  the shortest form that reads back as the same double.
  --steps N        number of time steps, 1 to 10000000 (default 100)
  --fps F          one row per frame instead: "frame,seconds,t,s,u,x,y,v", frame n at n / F
                   seconds, n = 0 .. floor(duration x F); F in (0, 1000]
  --method M       arc-length method, exact or table (default: the scene's)
  --resolution R   table method u step, 0.0001 to 1 (default: the scene's)
)";

constexpr long long max_steps = 10'000'000;

} // namespace

int sample_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    static constexpr std::array<OptionSpec, 5> options{
        {{"--steps"}, {"--fps"}, {"--method"}, {"--resolution"}, {"--help", false}}};
    const Expected<ParsedArgs> parsed = parse_args(args, options);
    if (!parsed) return usage_error(err, "sample", parsed.error(), usage);
    if (parsed->has("--help")) {
        out << usage;
        return exit_ok;
    }
    const Expected<std::string_view> path = scene_argument(*parsed);
    if (!path) return usage_error(err, "sample", path.error(), usage);
    long long steps = 100;
    if (const auto text = parsed->value("--steps")) {
        const Expected<long long> n = parse_integer("--steps", *text, 1, max_steps);
        if (!n) return usage_error(err, "sample", n.error(), usage);
        steps = *n;
    }
    std::optional<double> fps;
    if (const auto text = parsed->value("--fps")) {
        if (parsed->has("--steps"))
            return usage_error(err, "sample",
                               Error{"", "--fps", "give --steps N or --fps F, not both"}, usage);
        const Expected<double> f = parse_real("--fps", *text, 1e-9, max_fps);
        if (!f) return usage_error(err, "sample", f.error(), usage);
        fps = *f;
    }
    const Expected<ArcLengthOverrides> overrides = parse_arc_length_overrides(*parsed);
    if (!overrides) return usage_error(err, "sample", overrides.error(), usage);

    Expected<Scene> scene = read_scene_file(std::string(*path));
    if (!scene) {
        err << "motionpath sample: " << scene.error().describe() << "\n";
        return exit_bad_input;
    }
    Scene s = std::move(scene).value();
    s.motion.arc_length = overrides->applied_to(s.motion.arc_length);

    const Motion motion(s);
    if (fps) {
        if (std::floor(s.motion.duration() * *fps) > static_cast<double>(max_steps)) {
            err << "motionpath sample: --fps: " << s.motion.duration() << " s x " << *fps
                << " fps is more than " << max_steps << " frames\n";
            return exit_bad_input;
        }
        write_frame_csv(motion, *fps, out);
    } else {
        // Rows are computed and formatted on every core; the text is the same as on one.
        const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        write_sample_csv(motion, static_cast<int>(steps), out, threads);
    }
    out.flush();
    if (!out) {
        err << "motionpath sample: cannot write the output\n";
        return exit_internal_error;
    }
    return exit_ok;
}

} // namespace mp::cli
