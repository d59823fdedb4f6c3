// `motionpath sample SCENE [--steps N] [--method exact|table] [--resolution R]`: the motion as
// CSV, one row per fixed time step (the paper's steps 1-5 with t = i / N).
#include "cli.hpp"
#include "command_args.hpp"

#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <array>
#include <charconv>
#include <ostream>
#include <string>

namespace mp::cli {

namespace {

constexpr std::string_view usage =
    R"(usage: motionpath sample SCENE [--steps N] [--method exact|table] [--resolution R]
  Prints CSV "t,s,u,x,y,v": N + 1 rows at t = i / N (t normalized time, s normalized distance,
  u the curve parameter U in [0, segments], (x, y) the position, v = ds/dt), %.17g precision.
  --steps N        number of time steps, 1 to 10000000 (default 100)
  --method M       arc-length method, exact or table (default: the scene's)
  --resolution R   table method u step, 0.0001 to 1 (default: the scene's)
)";

constexpr long long max_steps = 10'000'000;

// One number as %.17g would print it (to_chars with a precision is specified to match printf),
// followed by `separator`.
char* put(char* p, char* end, double x, char separator) {
    p = std::to_chars(p, end, x, std::chars_format::general, 17).ptr;
    *p++ = separator;
    return p;
}

} // namespace

void write_sample_csv(const Motion& motion, int steps, std::ostream& out) {
    out << "t,s,u,x,y,v\n";
    // Six numbers of at most 24 characters (sign, 17 digits, point, "e-308") and separators.
    std::array<char, 6 * 26> row;
    MotionStepper stepper(motion, steps);
    while (!stepper.done()) {
        const MotionSample m = stepper.next();
        char* const end = row.data() + row.size();
        char* p = row.data();
        p = put(p, end, m.t, ',');
        p = put(p, end, m.s, ',');
        p = put(p, end, m.param.global(), ',');
        p = put(p, end, m.position.x, ',');
        p = put(p, end, m.position.y, ',');
        p = put(p, end, m.v, '\n');
        out.write(row.data(), p - row.data());
    }
}

int sample_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    static constexpr std::array<OptionSpec, 4> options{
        {{"--steps"}, {"--method"}, {"--resolution"}, {"--help", false}}};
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
    write_sample_csv(motion, static_cast<int>(steps), out);
    out.flush();
    if (!out) {
        err << "motionpath sample: cannot write the output\n";
        return exit_internal_error;
    }
    return exit_ok;
}

} // namespace mp::cli
