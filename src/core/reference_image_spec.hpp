// A reference image under the path (an animator's layout drawing to trace): which file, how
// opaque, and where it lies in scene units, so it pans and zooms with the view. Scene data only;
// the pixels are read by io/ and drawn by the renderer.
#pragma once

#include "expected.hpp"

#include <string>

#include <glm/vec2.hpp>

namespace mp {

struct ReferenceImageSpec {
    std::string path;       // PNG or JPEG, relative to the scene file's folder (or absolute)
    double opacity = 0.5;   // in [0, 1]
    glm::dvec2 origin{0.0}; // scene position of the image's lower-left corner
    // Scene units across; the height follows the image's aspect ratio (width * rows / columns).
    double width = 100.0;
    bool operator==(const ReferenceImageSpec&) const = default;
};

// Fields under "/reference_image": a path, opacity in [0, 1], a finite origin within
// max_coordinate, width > 0 and <= max_coordinate.
Status validate_reference_image(const ReferenceImageSpec& image);

// The scene box [lo, hi] the image covers for an image of columns x rows pixels (rows, columns
// >= 1): lo = origin, hi = origin + (width, width * rows / columns).
struct ReferenceImagePlacement {
    glm::dvec2 lo{0.0}, hi{0.0};
};
ReferenceImagePlacement reference_image_placement(const ReferenceImageSpec& image, int columns,
                                                  int rows);

} // namespace mp
