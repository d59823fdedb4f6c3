#include "moving_object.hpp"

#include "format_number.hpp"

#include <cmath>

namespace mp {

std::string_view to_string(ObjectShape shape) {
    switch (shape) {
    case ObjectShape::ball:
        return "ball";
    case ObjectShape::arrow:
        return "arrow";
    case ObjectShape::sprite:
        return "sprite";
    }
    return "ball";
}

std::optional<ObjectShape> object_shape_from_string(std::string_view name) {
    for (ObjectShape s : {ObjectShape::ball, ObjectShape::arrow, ObjectShape::sprite})
        if (to_string(s) == name) return s;
    return std::nullopt;
}

Status validate_moving_object(const MovingObject& object) {
    const double a = object.angle_offset_deg;
    if (!std::isfinite(a) || std::fabs(a) > max_angle_offset_deg)
        return Error{"", "/object/angle_offset_deg",
                     "must be a finite angle within +-" + format_number(max_angle_offset_deg) +
                         " degrees, got " + format_number(a)};
    if (object.corner_turn_frames < 0 || object.corner_turn_frames > max_corner_turn_frames)
        return Error{"", "/object/corner_turn_frames",
                     "must be a whole number of frames from 0 to " +
                         std::to_string(max_corner_turn_frames) + ", got " +
                         std::to_string(object.corner_turn_frames)};
    if (object.shape == ObjectShape::sprite && object.sprite.empty())
        return Error{"", "/object/sprite", "a sprite object needs the path of its image"};
    return Status::ok();
}

} // namespace mp
