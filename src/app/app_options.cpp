#include "app_options.hpp"

#include "cli/command_args.hpp"

#include <array>
#include <string>
#include <vector>

namespace mp::app {

std::string_view app_usage() {
    return "usage: motionpath [SCENE] [--window-size WxH] [--frames N [--report-frame-time] "
           "[--drag-test]]\n"
           "       motionpath sample|info|render|export|import ... (headless, see README)\n"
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
    // -h is the one short spelling; the shared tokenizer (cli/command_args.hpp) reads the rest.
    std::vector<std::string_view> words;
    for (std::string_view a : args)
        words.push_back(a == "-h" ? std::string_view("--help") : a);
    static constexpr std::array<cli::OptionSpec, 5> options{{{"--window-size"},
                                                             {"--frames"},
                                                             {"--report-frame-time", false},
                                                             {"--drag-test", false},
                                                             {"--help", false}}};
    const Expected<cli::ParsedArgs> parsed = cli::parse_args(words, options);
    if (!parsed) {
        *error = parsed.error().describe();
        return std::nullopt;
    }
    o.help = parsed->has("--help");
    o.report_frame_time = parsed->has("--report-frame-time");
    o.drag_test = parsed->has("--drag-test");
    if (auto v = parsed->value("--window-size")) {
        const Expected<cli::PixelSize> size = cli::parse_size("--window-size", *v, 16384);
        if (!size || size->width < 200 || size->height < 200) {
            *error = "--window-size: expected WxH with 200 <= W, H <= 16384, got '" +
                     std::string(*v) + "'";
            return std::nullopt;
        }
        o.width = size->width;
        o.height = size->height;
    }
    if (auto v = parsed->value("--frames")) {
        const Expected<long long> n = cli::parse_integer("--frames", *v, 1, 100000000);
        if (!n) {
            *error = n.error().describe();
            return std::nullopt;
        }
        o.frames = static_cast<int>(*n);
    }
    if (parsed->positional.size() > 1) {
        *error = "more than one scene given ('" + std::string(parsed->positional[0]) + "' and '" +
                 std::string(parsed->positional[1]) + "')";
        return std::nullopt;
    }
    if (!parsed->positional.empty()) {
        o.scene = std::string(parsed->positional[0]);
        o.scene_given = true;
    }
    if ((o.report_frame_time || o.drag_test) && o.frames == 0) {
        *error = "--report-frame-time and --drag-test need --frames N";
        return std::nullopt;
    }
    return o;
}

} // namespace mp::app
