// The viewport transform an <svg> element establishes (SVG 1.1, section 7.7-7.8): its viewBox
// mapped onto its width and height with preserveAspectRatio, and its x, y. Import applies it so
// that the curve comes out in the drawing's own units (CSS pixels), the units Inkscape and
// Illustrator show, rather than in whatever user units the viewBox chose.
#pragma once

#include "svg_path.hpp"
#include "xml_reader.hpp"

#include <core/expected.hpp>

#include <optional>
#include <string_view>

namespace mp::exporting {

// A length attribute in CSS pixels: a number with no unit or px, pt, pc, mm, cm, in (96 px per
// inch). Percentages and em/ex need the surrounding layout: nothing (treated as absent). Errors
// (field empty) say what is wrong with the text.
Expected<std::optional<double>> parse_svg_length(std::string_view text);

// The transform from the element's user units (inside its viewBox) to its parent's: identity
// without a viewBox apart from the x, y offset; with one, the viewBox is scaled onto width x
// height (each defaulting to the viewBox's own size when absent or a percentage), uniformly and
// aligned as preserveAspectRatio says (default xMidYMid meet; "none" scales x and y apart; slice
// covers instead of fitting). Errors name the attribute in the field ("viewBox: ...").
Expected<Affine> svg_viewport_transform(const XmlElement& svg);

} // namespace mp::exporting
