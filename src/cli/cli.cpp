#include "cli.hpp"

#include <array>
#include <exception>
#include <ostream>

namespace mp::cli {

namespace {

struct Command {
    std::string_view name;
    int (*run)(std::span<const std::string_view>, std::ostream&, std::ostream&);
};

constexpr std::array commands{
    Command{"sample", sample_command},
    Command{"info", info_command},
    Command{"render", render_command},
    Command{"export", export_command},
    Command{"import", import_command},
};

} // namespace

bool is_command(std::string_view name) {
    for (const Command& c : commands)
        if (c.name == name) return true;
    return false;
}

int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << "usage: motionpath [SCENE] | motionpath sample|info|render|export SCENE [options] | motionpath import SVG --out SCENE\n";
        return exit_bad_input;
    }
    for (const Command& c : commands) {
        if (c.name != args[0]) continue;
        // Bad input is reported as a status by the commands; an exception here is our bug.
        try {
            return c.run(args.subspan(1), out, err);
        } catch (const std::exception& e) {
            err << "motionpath " << c.name << ": internal error: " << e.what() << "\n";
            return exit_internal_error;
        }
    }
    err << "motionpath: unknown command '" << args[0] << "' (expected sample, info, render, export or import)\n";
    return exit_bad_input;
}

} // namespace mp::cli
