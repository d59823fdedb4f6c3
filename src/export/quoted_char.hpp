// A character as the import error messages quote it: 'c'. Shared by the SVG path-data parser and
// the XML reader, which both report what they found where they expected something else.
#pragma once

#include <string>

namespace mp::exporting {

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(1, c) + "'".
inline std::string quoted(char c) {
    std::string s = "'";
    s += c;
    s += '\'';
    return s;
}

} // namespace mp::exporting
