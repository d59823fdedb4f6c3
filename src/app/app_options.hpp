// Command line of the editor (the headless commands are parsed by src/cli):
//   motionpath [SCENE] [--window-size WxH] [--frames N [--report-frame-time] [--drag-test]]
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mp::app {

struct AppOptions {
    std::string scene = "assets/scenes/demo.json";
    bool scene_given = false; // SCENE was on the command line
    int width = 1440, height = 900;
    // Frame-time mode: run this many frames, then exit (0: run until the user quits).
    int frames = 0;
    bool report_frame_time = false; // print CPU ms/frame statistics at the end
    bool drag_test = false;         // drag a control point in a circle every frame
    bool help = false;
};

// Returns the options, or the usage error to print (exit code 2).
std::optional<AppOptions> parse_app_options(std::span<const std::string_view> args,
                                            std::string* error);

// The usage text for --help.
std::string_view app_usage();

} // namespace mp::app
