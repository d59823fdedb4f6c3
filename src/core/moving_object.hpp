// What moves along the path and how it is drawn: the ball (the default), an arrow, or a sprite
// image, the latter two turned with the path's heading (heading.hpp). Scene data only; the
// renderer draws it and the image is read by io/ (core does no I/O).
#pragma once

#include "expected.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace mp {

enum class ObjectShape { ball, arrow, sprite };
std::string_view to_string(ObjectShape shape); // "ball", "arrow", "sprite"
std::optional<ObjectShape> object_shape_from_string(std::string_view name);

// Limits validate_moving_object() enforces.
inline constexpr double max_angle_offset_deg = 360.0;
inline constexpr int max_corner_turn_frames = 1000;
inline constexpr int default_corner_turn_frames = 6;

struct MovingObject {
    ObjectShape shape = ObjectShape::ball;
    // PNG or JPEG, relative to the scene file's folder (or absolute); used when shape == sprite.
    // The sprite's right-pointing direction (+x of the image) is the heading.
    std::string sprite;
    // Added to the path's heading, degrees, counter-clockwise (scene y up), in [-360, 360].
    double angle_offset_deg = 0.0;
    // At a corner of the path (the tangent direction jumps) the object turns over this many
    // frames of the motion's fps, centred on the moment it passes the corner; 0 snaps.
    int corner_turn_frames = default_corner_turn_frames;
    bool operator==(const MovingObject&) const = default;
};

// Fields under "/object": angle_offset_deg finite within +-360, corner_turn_frames in
// [0, 1000], a sprite shape names a sprite file.
Status validate_moving_object(const MovingObject& object);

} // namespace mp
