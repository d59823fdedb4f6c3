#include "reference_image_spec.hpp"

#include "curve_spec.hpp"
#include "format_number.hpp"

#include <cmath>

namespace mp {

Status validate_reference_image(const ReferenceImageSpec& image) {
    if (image.path.empty()) return Error{"", "/reference_image/path", "must name an image file"};
    if (!std::isfinite(image.opacity) || image.opacity < 0.0 || image.opacity > 1.0)
        return Error{"", "/reference_image/opacity",
                     "must be between 0 and 1, got " + format_number(image.opacity)};
    for (int axis = 0; axis < 2; ++axis) {
        const double x = image.origin[axis];
        if (!std::isfinite(x) || std::fabs(x) > max_coordinate)
            return Error{"", "/reference_image/origin/" + std::to_string(axis),
                         "must be a finite number within +-" + format_number(max_coordinate) +
                             ", got " + format_number(x)};
    }
    if (!std::isfinite(image.width) || image.width <= 0.0 || image.width > max_coordinate)
        return Error{"", "/reference_image/width",
                     "must be more than 0 and at most " + format_number(max_coordinate) +
                         " scene units, got " + format_number(image.width)};
    return Status::ok();
}

ReferenceImagePlacement reference_image_placement(const ReferenceImageSpec& image, int columns,
                                                  int rows) {
    const double aspect =
        columns > 0 && rows > 0 ? static_cast<double>(rows) / static_cast<double>(columns) : 1.0;
    return {image.origin, image.origin + glm::dvec2(image.width, image.width * aspect)};
}

} // namespace mp
