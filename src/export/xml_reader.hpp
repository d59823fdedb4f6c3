// A small XML reader for SVG import and the SVG evaluator: elements and attributes with their
// line and column; text, comments, processing instructions and CDATA are skipped.
// Entities: the five predefined ones, numeric character references, and the plain-text internal
// entities a DOCTYPE declares (<!ENTITY ns_svg "http://www.w3.org/2000/svg">, as old Illustrator
// files do), expanded in attribute values. Refused with the line and column: external (SYSTEM,
// PUBLIC) and parameter (%) entities, and entity values holding '&', '%' or '<' (so nothing is
// expanded twice: no "billion laughs"); expansion is capped at 16 MiB per file. The external DTD
// is never read; other declarations are skipped. No namespaces beyond keeping prefixes in names.
#pragma once

#include <core/expected.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace mp::exporting {

struct XmlPosition {
    int line = 1, column = 1; // 1-based; column counts bytes
};

struct XmlAttribute {
    std::string name;
    std::string value;       // entities replaced
    XmlPosition value_start; // of the first character inside the quotes
};

struct XmlElement {
    std::string name;
    XmlPosition position; // of the '<'
    std::vector<XmlAttribute> attributes;
    std::vector<XmlElement> children;

    const XmlAttribute* attribute(std::string_view name) const; // nullptr when absent
};

// The root element. Errors: field "line L, column C", message says what was expected, e.g.
// "expected '>' to close <path>, found 'x'". `file_name` labels the error. Nesting is limited
// to 256 levels.
Expected<XmlElement> parse_xml(std::string_view text, std::string_view file_name = "");

// "line L, column C" of `offset` characters into an attribute value that starts at `start`
// (counting newlines inside the value).
std::string describe_position(XmlPosition start, std::string_view value, std::size_t offset);

} // namespace mp::exporting
