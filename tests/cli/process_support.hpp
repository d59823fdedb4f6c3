// Runs the built `motionpath` (MOTIONPATH_BINARY) as a child process and captures what it prints,
// so the CLI tests check the real program: arguments, stdout, stderr and the exit code.
#pragma once

#include <string>
#include <vector>

namespace mp::test {

struct ProcessResult {
    int exit_code = -1; // the exit status, or 128 + signal number when killed by a signal
    std::string out;
    std::string err;
};

// posix_spawn of MOTIONPATH_BINARY with `args` (not including the program name); stdin is
// /dev/null. Both pipes are drained together, so a large output cannot dead-lock the child.
ProcessResult run_motionpath(const std::vector<std::string>& args);

// A path in the source tree, from MOTIONPATH_SOURCE_DIR.
std::string source_path(const std::string& relative);

} // namespace mp::test
