#include "app_options.hpp"

#include <charconv>

namespace mp::app {

namespace {

bool parse_int(std::string_view s, int lo, int hi, int* out) {
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size() || v < lo || v > hi) return false;
    *out = v;
    return true;
}

} // namespace

std::string_view app_usage() {
    return "usage: motionpath [SCENE] [--window-size WxH] [--frames N [--report-frame-time] "
           "[--drag-test]]\n"
           "       motionpath sample|info|render SCENE [options]   (headless, see README)\n"
           "\n"
           "  SCENE                 scene file to open (default assets/scenes/demo.json); a file\n"
           "                        that does not exist yet is created by File > Save\n"
           "  --window-size WxH     initial window size in screen coordinates (default 1440x900)\n"
           "  --frames N            run N frames and exit (for measuring and scripted runs)\n"
           "  --report-frame-time   with --frames: print CPU and wall ms per frame (mean, p95)\n"
           "  --drag-test           with --frames: drag the middle control point every frame\n";
}

std::optional<AppOptions> parse_app_options(std::span<const std::string_view> args,
                                            std::string* error) {
    AppOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&](std::string_view name) -> std::optional<std::string_view> {
            if (i + 1 >= args.size()) {
                *error = std::string(name) + " needs a value";
                return std::nullopt;
            }
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            o.help = true;
        } else if (a == "--window-size") {
            auto v = value(a);
            if (!v) return std::nullopt;
            const std::size_t x = v->find('x');
            if (x == std::string_view::npos || !parse_int(v->substr(0, x), 200, 16384, &o.width) ||
                !parse_int(v->substr(x + 1), 200, 16384, &o.height)) {
                *error = "--window-size: expected WxH with 200 <= W, H <= 16384, got '" +
                         std::string(*v) + "'";
                return std::nullopt;
            }
        } else if (a == "--frames") {
            auto v = value(a);
            if (!v) return std::nullopt;
            if (!parse_int(*v, 1, 100000000, &o.frames)) {
                *error = "--frames: expected a whole number from 1 to 1e8, got '" +
                         std::string(*v) + "'";
                return std::nullopt;
            }
        } else if (a == "--report-frame-time") {
            o.report_frame_time = true;
        } else if (a == "--drag-test") {
            o.drag_test = true;
        } else if (!a.empty() && a[0] == '-') {
            *error = "unknown option '" + std::string(a) + "'";
            return std::nullopt;
        } else if (o.scene_given) {
            *error = "more than one scene given ('" + o.scene + "' and '" + std::string(a) + "')";
            return std::nullopt;
        } else {
            o.scene = std::string(a);
            o.scene_given = true;
        }
    }
    if ((o.report_frame_time || o.drag_test) && o.frames == 0) {
        *error = "--report-frame-time and --drag-test need --frames N";
        return std::nullopt;
    }
    return o;
}

} // namespace mp::app
