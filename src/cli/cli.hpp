// The headless commands of `motionpath`: sample, info, render. Each returns the process exit code:
// 0 success, 2 bad input or usage (message on `err`), 1 internal error.
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace mp {
class Motion;
}

namespace mp::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_internal_error = 1;
inline constexpr int exit_bad_input = 2;

// True when `name` is one of the headless commands.
bool is_command(std::string_view name);

// args[0] is the command name ("sample"), the rest its arguments.
int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// The commands, one file each (sample_command.cpp, info_command.cpp, render_command.cpp).
// `args` excludes the command name.
int sample_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int info_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int render_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// The body of `sample`: the CSV header "t,s,u,x,y,v" and steps + 1 rows at t = i / steps (the last
// exactly 1), every number as printf's %.17g. steps >= 1. Exposed for bench/sample_bench.cpp.
void write_sample_csv(const Motion& motion, int steps, std::ostream& out);
// One row per frame: "frame,seconds,t,s,u,x,y,v", frame n at n / fps seconds, n = 0 ..
// floor(duration fps).
void write_frame_csv(const Motion& motion, double fps, std::ostream& out);

} // namespace mp::cli
