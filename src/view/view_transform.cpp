#include "view_transform.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace mp {

namespace {

// Scene y is up, pixel y is down: the one sign flip between the two spaces.
constexpr glm::dvec2 flip_y{1.0, -1.0};

double clamp_zoom(double pixels_per_unit) {
    if (!std::isfinite(pixels_per_unit) || pixels_per_unit <= 0.0) return 1.0;
    return std::clamp(pixels_per_unit, min_pixels_per_unit, max_pixels_per_unit);
}

} // namespace

glm::dvec2 ViewTransform::to_pixels(glm::dvec2 scene) const {
    return canvas_size * 0.5 + (scene - center) * pixels_per_unit * flip_y;
}

glm::dvec2 ViewTransform::to_scene(glm::dvec2 pixels) const {
    return center + (pixels - canvas_size * 0.5) * flip_y / pixels_per_unit;
}

bool ViewTransform::on_canvas(glm::dvec2 pixels, double pad) const {
    return pixels.x >= -pad && pixels.y >= -pad && pixels.x <= canvas_size.x + pad &&
           pixels.y <= canvas_size.y + pad;
}

ViewTransform ViewTransform::zoomed_at(glm::dvec2 pixels, double factor) const {
    const glm::dvec2 anchor = to_scene(pixels);
    ViewTransform v = *this;
    v.pixels_per_unit = clamp_zoom(pixels_per_unit * factor);
    // Solve to_pixels'(anchor) == pixels for the new centre.
    v.center = anchor - (pixels - canvas_size * 0.5) * flip_y / v.pixels_per_unit;
    return v;
}

ViewTransform ViewTransform::panned(glm::dvec2 pixel_delta) const {
    ViewTransform v = *this;
    v.center = center - pixel_delta * flip_y / pixels_per_unit;
    return v;
}

ViewTransform ViewTransform::fit(glm::dvec2 lo, glm::dvec2 hi, glm::dvec2 canvas_size,
                                 double margin_pixels) {
    ViewTransform v;
    v.canvas_size = canvas_size;
    const bool finite =
        std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(hi.x) && std::isfinite(hi.y);
    if (!finite || lo.x > hi.x || lo.y > hi.y) return v; // no box: origin at the default zoom
    v.center = (lo + hi) * 0.5;
    const glm::dvec2 extent = hi - lo;
    // A margin never takes more than a quarter of the canvas, so a small canvas still shows the
    // box at a sensible zoom instead of a one-pixel one.
    const glm::dvec2 margin =
        glm::min(glm::dvec2(std::max(margin_pixels, 0.0)), canvas_size * 0.25);
    const glm::dvec2 room = glm::max(canvas_size - 2.0 * margin, glm::dvec2(1.0));
    const double zoom_x = extent.x > 0.0 ? room.x / extent.x : INFINITY;
    const double zoom_y = extent.y > 0.0 ? room.y / extent.y : INFINITY;
    const double zoom = std::min(zoom_x, zoom_y);
    // Both extents zero: a single point, centred at the default zoom.
    v.pixels_per_unit = std::isinf(zoom) ? 1.0 : clamp_zoom(zoom);
    return v;
}

} // namespace mp
