#include "spacing_view.hpp"

#include "core/frame_spacing.hpp"

#include <algorithm>
#include <cmath>

namespace mp {

long shown_frame(double shown_seconds, double fps, double duration, int frame_step) {
    const long last = last_frame_of(duration, fps);
    if (frame_step > 0) return std::min(last, frame_on_step(shown_seconds, fps, frame_step));
    const double n = std::round(shown_seconds * fps);
    if (!(n > 0.0)) return 0;
    return n >= static_cast<double>(last) ? last : static_cast<long>(n);
}

void SpacingView::update(const SpacingSettings& settings, const Motion* motion,
                         std::uint64_t revision, int frame_step, double shown_seconds,
                         float ball_radius_px, float pixel_scale) {
    const bool usable = motion != nullptr && motion->curve().segment_count() > 0;
    m_dots_on = usable && settings.show_dots;
    m_onion_on = usable && settings.onion && settings.onion_count > 0;
    if (!usable) {
        m_built = false;
        return;
    }
    const double fps = motion->fps();
    m_current = shown_frame(shown_seconds, fps, motion->duration(), frame_step);
    if (m_dots_on &&
        (!m_built || revision != m_revision || motion != m_motion || !(settings == m_settings) ||
         frame_step != m_step || pixel_scale != m_scale)) {
        m_overlay.colour_by_speed = settings.colour_by_speed;
        m_overlay.dot_radius_px = 2.5f * pixel_scale;
        m_overlay.key_ring_radius_px = 8.0f * pixel_scale;
        m_overlay.label_scale = std::max(1, static_cast<int>(std::lround(pixel_scale)));
        set_ticks(m_overlay, frame_spacing(*motion, fps, std::max(1, frame_step)),
                  settings.label_every);
        m_built = true;
        m_revision = revision;
        m_motion = motion;
        m_settings = settings;
        m_step = frame_step;
        m_scale = pixel_scale;
    }
    if (m_onion_on) {
        m_onion.radius_px = ball_radius_px;
        set_ghosts(m_onion, *motion, fps, m_current, settings.onion_count,
                   std::max(1, settings.onion_step));
    }
}

} // namespace mp
