#include "object_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mp {

HeadingOptions heading_options(const MovingObject& object) {
    return {object.angle_offset_deg * std::numbers::pi / 180.0, object.corner_turn_frames};
}

ObjectDrawing object_drawing(const MovingObject& object, const HeadingTrack& track,
                             const Motion& motion, const MotionSample& sample, ImagePixels sprite) {
    ObjectDrawing d;
    d.shape = object.shape;
    if (object.shape != ObjectShape::ball) d.heading = heading_at(track, motion, sample).angle;
    d.sprite = sprite;
    return d;
}

glm::vec2 heading_direction_px(double heading) {
    // Scene y is up, pixel y down: the y component changes sign.
    return {static_cast<float>(std::cos(heading)), static_cast<float>(-std::sin(heading))};
}

ArrowGeometry arrow_geometry(glm::vec2 center, double heading, float length) {
    const glm::vec2 dir = heading_direction_px(heading);
    const glm::vec2 left{dir.y, -dir.x}; // the heading's left on screen (a quarter turn ccw)
    ArrowGeometry a;
    a.tail = center - 0.5f * length * dir;
    a.tip = center + 0.5f * length * dir;
    const glm::vec2 back = a.tip - 0.35f * length * dir;
    a.barb_left = back + 0.25f * length * left;
    a.barb_right = back - 0.25f * length * left;
    return a;
}

void record_arrow(Painter& painter, const ArrowGeometry& a, float width, glm::vec4 color) {
    const glm::vec2 endpoints[6] = {a.tail, a.tip, a.tip, a.barb_left, a.tip, a.barb_right};
    painter.segments(endpoints, width, color);
}

std::array<glm::vec2, 4> sprite_corners(glm::vec2 center, double heading, int columns, int rows,
                                        float size) {
    const float longer = static_cast<float>(std::max(std::max(columns, rows), 1));
    const float w = size * static_cast<float>(columns) / longer;
    const float h = size * static_cast<float>(rows) / longer;
    const glm::vec2 dir = heading_direction_px(heading);
    const glm::vec2 up{dir.y, -dir.x};
    const glm::vec2 half_w = 0.5f * w * dir, half_h = 0.5f * h * up;
    return {center - half_w + half_h, center + half_w + half_h, center - half_w - half_h,
            center + half_w - half_h};
}

} // namespace mp
