// motionpath: `motionpath [SCENE]` opens the editor; `motionpath sample|info|render ...` runs a
// headless command (no display needed).
#include "cli/cli.hpp"

#include <iostream>
#include <string_view>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (!args.empty() && mp::cli::is_command(args[0])) return mp::cli::run(args, std::cout, std::cerr);
    std::cerr << "motionpath: the editor is not built yet\n";
    return 1;
}
