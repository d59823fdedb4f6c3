// The reference image as the renderer draws it: pixels and their place in scene units, so it
// pans and zooms with the view (CanvasFrame::reference). Drawn over the background and grid,
// under everything of the path.
#pragma once

#include "image_quad.hpp"

#include <core/reference_image_spec.hpp>
#include <view/view_transform.hpp>

#include <glm/vec2.hpp>

#include <array>

namespace mp {

struct ReferenceLayer {
    ImagePixels pixels;
    glm::dvec2 lo{0.0}, hi{0.0}; // scene box: lo the image's lower-left corner, hi its upper-right
    float opacity = 0.5f;
};

// The layer of `spec` for its decoded pixels (placement: reference_image_placement).
ReferenceLayer reference_layer(const ReferenceImageSpec& spec, ImagePixels pixels);

// The layer's corners in canvas pixels in ImageQuad::draw's order (top-left, top-right,
// bottom-left, bottom-right of the image).
std::array<glm::vec2, 4> reference_corners(const ReferenceLayer& layer, const ViewTransform& view);

} // namespace mp
