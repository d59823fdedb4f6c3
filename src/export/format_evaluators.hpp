// Our own players of the export formats, written from each format's specification and separate
// from the writers: they read only the file text, so a writer's mistake shows up as an error
// against the core. Each returns the ball centre (export pixels) at the given times.
//   Lottie: bodymovin 5.x position keyframes (t, s, h, o/i easing, to/ti spatial tangents) of the
//           layer named "ball", plus the ellipse's offset inside the layer.
//   CSS:    @keyframes on offset-distance with cubic-bezier() timing functions along path().
//   SVG:    <animateMotion> with keyTimes, keyPoints, keySplines (calcMode spline) along path.
//   AE keys, CSV: the rows as written.
// Errors name the format and what was missing or malformed (field: a JSON path, a CSS property
// or an SVG attribute).
#pragma once

#include <core/expected.hpp>

#include <glm/vec2.hpp>

#include <span>
#include <string_view>
#include <vector>

namespace mp::exporting {

using Positions = std::vector<glm::dvec2>;

// At frames 0 .. frame_count - 1 (frame n at time n / fr).
Expected<Positions> evaluate_lottie(std::string_view json_text, long frame_count);
Expected<Positions> evaluate_css_page(std::string_view html, std::span<const double> seconds);
Expected<Positions> evaluate_svg_animation(std::string_view svg, std::span<const double> seconds);
// Every row, in order.
Expected<Positions> evaluate_ae_keys(std::string_view text);
Expected<Positions> evaluate_frame_csv(std::string_view text);

} // namespace mp::exporting
