#include "expected.hpp"

namespace mp {

std::string Error::describe() const {
    std::string out;
    if (!file.empty()) out += file + ": ";
    if (!field.empty()) out += field + ": ";
    out += message;
    return out;
}

} // namespace mp
