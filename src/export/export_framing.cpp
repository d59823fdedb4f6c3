#include "export_framing.hpp"

#include <view/canvas_style.hpp>
#include <view/scene_bounds.hpp>

#include <cassert>
#include <cmath>

namespace mp::exporting {

ExportStyle renderer_style() {
    const CanvasStyle c;
    ExportStyle s;
    s.ball_radius_px = c.ball_radius_px;
    s.ball_rgb = glm::dvec3(c.ball.r, c.ball.g, c.ball.b);
    s.curve_width_px = c.curve_width_px;
    s.curve_rgb = glm::dvec3(c.curve.r, c.curve.g, c.curve.b);
    s.background_rgb = glm::dvec3(c.background.r, c.background.g, c.background.b);
    return s;
}

long ExportFraming::last_frame() const {
    return last_frame_of(duration, fps);
}

ExportFraming frame_export(const Scene& scene, const Motion& motion, int width, int height,
                           double fps) {
    assert(width >= 1 && height >= 1 && fps > 0.0 && "frame_export: bad size or fps");
    ExportFraming f;
    f.width = width;
    f.height = height;
    f.fps = fps;
    f.duration = motion.duration();
    // Exactly what render_command.cpp does for a canvas without plots.
    const CanvasStyle style;
    const SceneBounds box = scene_bounds(scene, motion.curve(), style.tangent_scale);
    f.view = ViewTransform::fit(box.lo, box.hi, glm::dvec2(width, height));
    return f;
}

std::vector<glm::dvec2> core_frame_positions(const Motion& motion, const ExportFraming& framing) {
    std::vector<glm::dvec2> out;
    const long last = framing.last_frame();
    out.reserve(static_cast<std::size_t>(last + 1));
    for (long n = 0; n <= last; ++n)
        out.push_back(framing.to_pixels(
            motion.at_time(framing.frame_seconds(n), Motion::Playback::once).position));
    return out;
}

} // namespace mp::exporting
