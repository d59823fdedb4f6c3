// Placeholder until the sample command lands; replaced by its implementation.
#include "cli.hpp"

#include <ostream>

namespace mp::cli {

int sample_command(std::span<const std::string_view>, std::ostream&, std::ostream& err) {
    err << "motionpath sample: not built yet\n";
    return exit_internal_error;
}

} // namespace mp::cli
