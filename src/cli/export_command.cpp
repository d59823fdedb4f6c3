// `motionpath export SCENE --format lottie|css|svg|ae-keys|csv --out FILE [--fps F] [--size WxH]
// [--tolerance T]`: the motion in another tool's format (src/export, docs/export.md), framed as
// `render --size WxH` frames it. Prints one line to stderr: the format, the frames and the max
// position error of the file, read back by our own evaluator of the format, against the core.
#include "cli.hpp"
#include "command_args.hpp"

#include <core/scene_json.hpp>
#include <export/export_motion.hpp>
#include <io/scene_file.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <string>

namespace mp::cli {

namespace {

constexpr std::string_view usage =
    R"(usage: motionpath export SCENE --format lottie|css|svg|ae-keys|csv --out FILE [--fps F] [--size WxH]
  --format F      lottie (bodymovin JSON), css (HTML page, offset-path), svg (animateMotion),
                  ae-keys (After Effects keyframe data), csv (frame,seconds,x,y)
  --out FILE      written atomically (a temporary file renamed over FILE)
  --fps F         frames per second, in (0, 1000] (default 60); frame n is at n / F seconds,
                  frames 0 .. floor(duration x F)
  --size WxH      the frame in pixels, 1..8192 each (default 800x600), framed as render does
  --tolerance T   keyed formats: timing fit within T of the path length (default 1e-5)
)";

} // namespace

int export_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    static constexpr std::array<OptionSpec, 6> options{
        {{"--format"}, {"--out"}, {"--fps"}, {"--size"}, {"--tolerance"}, {"--help", false}}};
    const Expected<ParsedArgs> parsed = parse_args(args, options);
    if (!parsed) return usage_error(err, "export", parsed.error(), usage);
    if (parsed->has("--help")) {
        out << usage;
        return exit_ok;
    }
    const Expected<std::string_view> path = scene_argument(*parsed);
    if (!path) return usage_error(err, "export", path.error(), usage);

    exporting::ExportOptions o;
    const auto format_text = parsed->value("--format");
    if (!format_text)
        return usage_error(err, "export",
                           Error{"", "--format", "missing (lottie, css, svg, ae-keys or csv)"},
                           usage);
    const auto format = exporting::export_format_from_string(*format_text);
    if (!format)
        return usage_error(err, "export",
                           Error{"", "--format",
                                 "unknown format '" + std::string(*format_text) +
                                     "' (expected lottie, css, svg, ae-keys or csv)"},
                           usage);
    o.format = *format;
    const auto out_path = parsed->value("--out");
    if (!out_path) return usage_error(err, "export", Error{"", "--out", "missing"}, usage);
    if (const auto fps = parsed->value("--fps")) {
        const Expected<double> v = parse_real("--fps", *fps, 1e-9, exporting::max_export_fps);
        if (!v) return usage_error(err, "export", v.error(), usage);
        o.fps = *v;
    }
    if (const auto size = parsed->value("--size")) {
        const auto wh = parse_size("--size", *size, exporting::max_export_size);
        if (!wh) return usage_error(err, "export", wh.error(), usage);
        o.width = wh->width;
        o.height = wh->height;
    }
    if (const auto tol = parsed->value("--tolerance")) {
        const Expected<double> v = parse_real("--tolerance", *tol, 1e-12, 0.01);
        if (!v) return usage_error(err, "export", v.error(), usage);
        o.tolerance = *v;
    }

    const Expected<Scene> scene = read_scene_file(std::string(*path));
    if (!scene) {
        err << "motionpath export: " << scene.error().describe() << "\n";
        return exit_bad_input;
    }
    if (Status s = exporting::validate(o, scene->motion.duration()); !s) {
        err << "motionpath export: " << s.error().describe() << "\n";
        return exit_bad_input;
    }
    const auto start = std::chrono::steady_clock::now();
    const auto result = exporting::export_motion_file(*scene, o, std::string(*out_path));
    if (!result) {
        err << "motionpath export: " << result.error().describe() << "\n";
        return exit_bad_input;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.3f s", seconds);
    err << "export: " << result->summary() << "; wrote " << *out_path << " in " << took << "\n";
    return exit_ok;
}

} // namespace mp::cli
