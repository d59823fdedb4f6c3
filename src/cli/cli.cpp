#include "cli.hpp"

#include "core/message_text.hpp"

#include <algorithm>
#include <array>
#include <exception>
#include <filesystem>
#include <ostream>
#include <system_error>
#include <vector>

namespace mp::cli {

namespace {

struct Command {
    std::string_view name;
    int (*run)(std::span<const std::string_view>, std::ostream&, std::ostream&);
};

constexpr std::array commands{
    Command{"sample", sample_command}, Command{"info", info_command},
    Command{"render", render_command}, Command{"export", export_command},
    Command{"import", import_command},
};

// Optimal string alignment distance (insertions, deletions, substitutions, adjacent swaps):
// "smaple" is one swap from "sample".
std::size_t typo_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i)
        d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j)
        d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[a.size()][b.size()];
}

// "sample, info, render, export or import": the table's names, for the messages.
std::string command_names() {
    std::string names;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        if (i > 0) names += i + 1 == commands.size() ? " or " : ", ";
        names += commands[i].name;
    }
    return names;
}

} // namespace

bool is_command(std::string_view name) {
    for (const Command& c : commands)
        if (c.name == name) return true;
    return false;
}

std::optional<std::string> unknown_command_message(std::string_view word) {
    if (word.empty() || word.front() == '-' || is_command(word)) return std::nullopt;
    if (word.find_first_of("./") != std::string_view::npos) return std::nullopt;
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::path(word), ec)) return std::nullopt;
    // Long words are refused without comparing them (a distance table is length squared).
    std::string_view nearest;
    std::size_t best = 3;
    if (word.size() <= 32) {
        for (const Command& c : commands) {
            const std::size_t d = typo_distance(word, c.name);
            if (d < best) best = d, nearest = c.name;
        }
    }
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
    std::string message = "unknown command ";
    if (word.size() <= max_quoted_chars) {
        message += '\'';
        message += printable_text(word);
        message += '\'';
    } else {
        message += quoted_text(word);
    }
    if (nearest.empty()) {
        message += " (the commands are ";
        message += command_names();
        message += "; a scene file name has an extension, e.g. scene.json)";
    } else {
        message += " (did you mean " + std::string(nearest) + "?)";
    }
    return message;
}

int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << "usage: motionpath [SCENE] | motionpath sample|info|render|export SCENE [options] | "
               "motionpath import SVG --out SCENE\n";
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
    err << "motionpath: unknown command " << quoted_text(args[0]) << " (expected "
        << command_names() << ")\n";
    return exit_bad_input;
}

} // namespace mp::cli
