#include "spacing_overlay.hpp"

#include "bitmap_font.hpp"
#include "painter.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

void set_ticks(SpacingOverlay& out, const FrameSpacing& spacing, long label_every) {
    out.ticks.clear();
    out.ticks.reserve(spacing.marks.size());
    const double top = spacing.max_speed;
    for (const FrameMark& m : spacing.marks) {
        SpacingTick t;
        t.position = m.sample.position;
        t.frame = m.frame;
        t.speed = top > 0.0 ? static_cast<float>(std::min(1.0, std::abs(m.speed) / top)) : 0.0f;
        t.key = m.key;
        t.label = label_every > 0 && m.frame % label_every == 0;
        out.ticks.push_back(t);
    }
}

glm::vec4 tick_colour(const SpacingOverlay& overlay, const SpacingTick& tick) {
    if (!overlay.colour_by_speed) return overlay.dot;
    const float f = std::clamp(tick.speed, 0.0f, 1.0f);
    return glm::mix(overlay.slow, overlay.fast, f);
}

void draw_spacing_overlay(Painter& painter, const SpacingOverlay& overlay,
                          const ViewTransform& view) {
    const double pad = overlay.key_ring_radius_px + 40.0; // a label may stick out of the canvas
    // Rings first, so a key frame's dot sits inside its ring.
    for (const SpacingTick& t : overlay.ticks) {
        if (!t.key) continue;
        const glm::dvec2 p = view.to_pixels(t.position);
        if (view.on_canvas(p, pad))
            painter.disc(
                {glm::vec2(p), overlay.key_ring_radius_px, 2.0f, 0.0f, overlay.key_ring, {}});
    }
    for (const SpacingTick& t : overlay.ticks) {
        const glm::dvec2 p = view.to_pixels(t.position);
        if (!view.on_canvas(p, pad)) continue;
        painter.disc(
            {glm::vec2(p), overlay.dot_radius_px, 0.0f, 0.0f, tick_colour(overlay, t), {}});
    }
    // Labels above and right of their dot, clear of the ring.
    const int scale = std::max(1, overlay.label_scale);
    const float off = overlay.key_ring_radius_px + 2.0f;
    for (const SpacingTick& t : overlay.ticks) {
        if (!t.label) continue;
        const glm::dvec2 p = view.to_pixels(t.position);
        if (!view.on_canvas(p, pad)) continue;
        draw_text(painter, glm::vec2(p) + glm::vec2(off, -off - float(glyph_height * scale)),
                  std::to_string(t.frame), scale, overlay.label_colour);
    }
}

} // namespace mp
