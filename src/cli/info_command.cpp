// Placeholder until the info command lands; replaced by its implementation.
#include "cli.hpp"

#include <ostream>

namespace mp::cli {

int info_command(std::span<const std::string_view>, std::ostream&, std::ostream& err) {
    err << "motionpath info: not built yet\n";
    return exit_internal_error;
}

} // namespace mp::cli
