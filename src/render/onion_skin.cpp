#include "onion_skin.hpp"

#include "painter.hpp"

#include <core/frame_spacing.hpp>

#include <algorithm>
#include <cstdlib>

namespace mp {

void set_ghosts(OnionSkin& out, const Motion& motion, double fps, long current, int count,
                int step) {
    out.ghosts.clear();
    out.count = std::max(1, count);
    const long last = last_frame_of(motion.duration(), fps);
    for (const OnionFrame& f : onion_frames(current, count, step, last))
        out.ghosts.push_back({motion.at_frame(f.frame, fps).position, f.distance});
}

float ghost_alpha(const OnionSkin& skin, int distance) {
    const int n = std::max(1, skin.count);
    const int d = std::clamp(std::abs(distance), 1, n);
    return skin.nearest_alpha * static_cast<float>(n + 1 - d) / static_cast<float>(n);
}

void draw_onion_skin(Painter& painter, const OnionSkin& skin, const ViewTransform& view) {
    const double pad = skin.radius_px + 2.0;
    for (int d = std::max(1, skin.count); d >= 1; --d) {
        for (const OnionGhost& g : skin.ghosts) {
            if (std::abs(g.distance) != d) continue;
            const glm::dvec2 p = view.to_pixels(g.position);
            if (!view.on_canvas(p, pad)) continue;
            glm::vec4 c = g.distance < 0 ? skin.before : skin.after;
            c.a *= ghost_alpha(skin, g.distance);
            painter.disc({glm::vec2(p), skin.radius_px, 0.0f, 0.0f, c, {}});
        }
    }
}

} // namespace mp
