// How the moving object is drawn at the ball's place: the ball (CanvasRenderer's disc), an arrow
// pointing along the heading, or a sprite image turned to it. The geometry is a free function of
// the ball's pixel and the heading, so tests compute the same pixels the renderer draws.
#pragma once

#include "image_quad.hpp"
#include "painter.hpp"

#include <core/heading.hpp>
#include <core/moving_object.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <array>

namespace mp {

// What CanvasFrame::object points at.
struct ObjectDrawing {
    ObjectShape shape = ObjectShape::ball;
    double heading = 0.0; // radians, counter-clockwise in scene units (y up), offset included
    // The sprite's pixels (shape == sprite); empty (not loaded) draws the arrow instead.
    ImagePixels sprite;
};

// The drawing of `object` at `sample`: its shape, the heading from `track` plus nothing else (the
// track holds the offset), and `sprite`'s pixels.
ObjectDrawing object_drawing(const MovingObject& object, const HeadingTrack& track,
                             const Motion& motion, const MotionSample& sample,
                             ImagePixels sprite = {});
// The heading options of `object` (degrees to radians, the corner frames).
HeadingOptions heading_options(const MovingObject& object);

// On-screen sizes follow the ball's radius so all shapes read alike at any zoom.
inline constexpr float arrow_length_per_ball_radius = 4.0f;
inline constexpr float arrow_line_width_px = 3.0f;
inline constexpr float sprite_size_per_ball_radius = 5.0f; // the sprite's longer side

// The heading as a unit direction in canvas pixels (y down).
glm::vec2 heading_direction_px(double heading);

// An arrow of `length` pixels centred on `center`: a shaft from tail to tip and two barbs from
// the tip back at 0.35 length, 0.25 length to each side.
struct ArrowGeometry {
    glm::vec2 tail{0.0f}, tip{0.0f}, barb_left{0.0f}, barb_right{0.0f};
};
ArrowGeometry arrow_geometry(glm::vec2 center, double heading, float length);
void record_arrow(Painter& painter, const ArrowGeometry& arrow, float width, glm::vec4 color);

// The sprite's corners (top-left, top-right, bottom-left, bottom-right of the image, as
// ImageQuad::draw takes them) for an image of columns x rows whose longer side is `size` pixels,
// its +x along the heading and its top to the heading's left.
std::array<glm::vec2, 4> sprite_corners(glm::vec2 center, double heading, int columns, int rows,
                                        float size);

} // namespace mp
