#include "reference_layer.hpp"

namespace mp {

ReferenceLayer reference_layer(const ReferenceImageSpec& spec, ImagePixels pixels) {
    const ReferenceImagePlacement place =
        reference_image_placement(spec, pixels.width, pixels.height);
    return {pixels, place.lo, place.hi, static_cast<float>(spec.opacity)};
}

std::array<glm::vec2, 4> reference_corners(const ReferenceLayer& layer, const ViewTransform& view) {
    // The image's top row is at the box's upper edge (scene y up).
    return {glm::vec2(view.to_pixels({layer.lo.x, layer.hi.y})),
            glm::vec2(view.to_pixels({layer.hi.x, layer.hi.y})),
            glm::vec2(view.to_pixels({layer.lo.x, layer.lo.y})),
            glm::vec2(view.to_pixels({layer.hi.x, layer.lo.y}))};
}

} // namespace mp
