// How an export frames the motion: the same pixels as `motionpath render --size WxH` (the
// ViewTransform fit of scene_bounds into the canvas, y down) and the same frames (frame n at
// n / fps seconds, n = 0 .. floor(duration fps)).
#pragma once

#include <core/motion.hpp>
#include <core/scene.hpp>
#include <view/view_transform.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace mp::exporting {

// The renderer's ball and curve stroke as plain numbers (from CanvasStyle by renderer_style()).
struct ExportStyle {
    double ball_radius_px = 9.0;
    glm::dvec3 ball_rgb{0.98, 0.25, 0.45};
    double curve_width_px = 2.5;
    glm::dvec3 curve_rgb{0.30, 0.75, 0.95};
    glm::dvec3 background_rgb{0.13, 0.14, 0.16};
};
ExportStyle renderer_style();

struct ExportFraming {
    ViewTransform view; // scene units -> export pixels (y down, origin top-left)
    int width = 800, height = 600;
    double fps = 60.0;
    double duration = 1.0; // seconds

    // last_frame_of(duration, fps) (core/scene.hpp): the frame rule of render and sample, so
    // 0.7 s at 30 fps (20.999999999999996 in doubles) has its frame 21.
    long last_frame() const;
    double frame_seconds(long n) const { return static_cast<double>(n) / fps; }
    glm::dvec2 to_pixels(glm::dvec2 scene) const { return view.to_pixels(scene); }
    // A scene-space direction (a derivative) in pixels: the same scale, y flipped.
    glm::dvec2 direction_to_pixels(glm::dvec2 d) const {
        return glm::dvec2(d.x, -d.y) * view.pixels_per_unit;
    }
    double length_to_pixels(double scene_length) const {
        return scene_length * view.pixels_per_unit;
    }
};

// Preconditions: width, height >= 1; fps > 0; the motion is built from the scene.
ExportFraming frame_export(const Scene& scene, const Motion& motion, int width, int height,
                           double fps);

// The core's ball position at every frame, in export pixels: the reference every evaluator is
// measured against. Size last_frame() + 1.
std::vector<glm::dvec2> core_frame_positions(const Motion& motion, const ExportFraming& framing);

} // namespace mp::exporting
