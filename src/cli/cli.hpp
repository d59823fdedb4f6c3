// The headless commands of `motionpath`: sample, info, render, export, import. Each returns the
// process exit code: 0 success, 2 bad input or usage (message on `err`), 1 internal error.
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mp::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_internal_error = 1;
inline constexpr int exit_bad_input = 2;

// True when `name` is one of the headless commands.
bool is_command(std::string_view name);

// The first argument of `motionpath WORD ...` that is neither a command nor a scene: a word with
// no '/' and no '.' that names no existing file ("smaple"). Then the message for it, with the
// nearest command when one is within two typos: "unknown command 'smaple' (did you mean
// sample?)"; nothing otherwise (a scene name, existing or to be created).
std::optional<std::string> unknown_command_message(std::string_view word);

// args[0] is the command name ("sample"), the rest its arguments.
int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// The commands, one file each (sample_command.cpp, info_command.cpp, render_command.cpp,
// export_command.cpp, import_command.cpp).
// `args` excludes the command name.
int sample_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int info_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int render_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int export_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int import_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

} // namespace mp::cli
