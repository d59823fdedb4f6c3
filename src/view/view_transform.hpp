// The one mapping between scene units and canvas pixels, shared by the renderer, the canvas tools
// and the tests (which compute the ball's pixel from the core's position through it).
// Scene: y up. Pixels: origin at the top-left of the canvas, y down, pixel centres at +0.5.
#pragma once

#include <glm/vec2.hpp>

namespace mp {

// Zoom limits: zoomed_at() and fit() clamp pixels_per_unit into this range, so the mapping stays
// invertible and finite for every coordinate a scene may hold (|x| <= max_coordinate = 1e12).
inline constexpr double min_pixels_per_unit = 1e-9;
inline constexpr double max_pixels_per_unit = 1e9;

struct ViewTransform {
    glm::dvec2 center{0.0};           // scene point shown at the canvas centre
    double pixels_per_unit = 1.0;     // zoom, > 0
    glm::dvec2 canvas_size{800, 600}; // in pixels (framebuffer pixels when rendering)

    glm::dvec2 to_pixels(glm::dvec2 scene) const;
    glm::dvec2 to_scene(glm::dvec2 pixels) const;
    // True when the canvas pixel lies on the canvas grown by `pad` pixels on every side: the
    // renderer's test for whether something drawn around it (radius, label) can be seen.
    bool on_canvas(glm::dvec2 pixels, double pad) const;

    // Zooms by `factor` keeping the scene point under `pixels` fixed (zoom at the cursor).
    ViewTransform zoomed_at(glm::dvec2 pixels, double factor) const;
    // Pans by a pixel delta (the scene moves with the mouse).
    ViewTransform panned(glm::dvec2 pixel_delta) const;
    // Fits the box [lo, hi] into the canvas with `margin_pixels` on each side; a degenerate box
    // (one point or none) is centred at the default zoom. A box with zero extent along one axis
    // is fitted along the other. An empty (lo > hi) or non-finite box gives the default view
    // (centre 0, zoom 1). A margin is capped at a quarter of the canvas on small canvases.
    static ViewTransform fit(glm::dvec2 lo, glm::dvec2 hi, glm::dvec2 canvas_size,
                             double margin_pixels = 40.0);
};

} // namespace mp
