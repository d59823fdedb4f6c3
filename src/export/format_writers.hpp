// The writers of each export format, from the keys (motion_keys.hpp) or the per-frame positions.
// Each returns the whole file as text; the caller writes it atomically (export_motion.hpp).
// Formats and their limits: docs/export.md.
#pragma once

#include "export_framing.hpp"
#include "motion_keys.hpp"

#include <glm/vec2.hpp>

#include <span>
#include <string>

namespace mp::exporting {

struct ExportInput {
    const MotionKeys& keys;
    const BezierPath& curve; // the whole path in export pixels
    const ExportFraming& framing;
    const ExportStyle& style;
    std::span<const glm::dvec2> frame_positions; // the core's ball per frame, export pixels
};

// Lottie (bodymovin 5.x JSON): layer "ball" (an ellipse) with its position keyed per MotionKey
// (spatial tangents to/ti, easing o/i, holds h = 1), layer "path" with the curve stroked.
std::string write_lottie(const ExportInput& in);
// A standalone HTML page: the path as inline SVG, the ball a div moved by offset-path with
// @keyframes on offset-distance, one cubic-bezier() timing function per key.
std::string write_css_page(const ExportInput& in);
// A standalone SVG: the path and a circle moved by <animateMotion> with keyTimes, keyPoints,
// calcMode="spline" and keySplines.
std::string write_svg_animation(const ExportInput& in);
// "Adobe After Effects 8.0 Keyframe Data" for Transform > Position, one key per frame.
std::string write_ae_keys(const ExportInput& in);
// "frame,seconds,x,y" per frame, export pixels, %.17g.
std::string write_frame_csv(const ExportInput& in);

// Shortest round-trip text of x, with |x| < 1e-12 written as 0 (no exponent the formats' number
// grammars might refuse for rounding noise).
std::string number_text(double x);
// SVG path data of `path` ("M x y C ..."), the syntax CSS path() shares.
std::string svg_path_data(const BezierPath& path);

} // namespace mp::exporting
