// The spacing display and the onion skin as the editor shows them: view settings (not in the
// scene file: they are how this user looks at the motion, like the grid, not what the motion is)
// and the overlay and ghosts built from the motion for the renderer (CanvasFrame::spacing,
// CanvasFrame::onion). No ImGui.
#pragma once

#include "core/motion.hpp"
#include "render/onion_skin.hpp"
#include "render/spacing_overlay.hpp"

#include <cstdint>

namespace mp {

struct SpacingSettings {
    bool show_dots = false;       // a dot per shown frame along the path (J)
    bool colour_by_speed = false; // dots from blue (slow) to red (fast)
    int label_every = 12;         // frame numbers every N frames; 0: none
    bool onion = false;           // ghosts of the neighbouring frames (O)
    int onion_count = 3;          // N ghosts before and N after
    int onion_step = 1;           // frames between ghosts
    bool operator==(const SpacingSettings&) const = default;
};
inline constexpr int max_onion_count = 10;
inline constexpr int max_onion_step = 12;

class SpacingView {
public:
    // Brings the overlay and the ghosts up to date for this frame. The dots are rebuilt only when
    // the motion (its document revision), the settings, the frame step or the scale changed
    // (O(frames) evaluations); the ghosts follow the shown frame (2 N evaluations).
    //   frame_step: the playback's (0 smooth: dots on ones; 1-3 on ones/twos/threes)
    //   shown_seconds: the ball's motion time; pixel_scale: framebuffer pixels per logical pixel
    void update(const SpacingSettings& settings, const Motion* motion, std::uint64_t revision,
                int frame_step, double shown_seconds, float ball_radius_px, float pixel_scale);

    // Null when off or without a motion.
    const SpacingOverlay* overlay() const { return m_dots_on ? &m_overlay : nullptr; }
    const OnionSkin* onion() const { return m_onion_on ? &m_onion : nullptr; }
    // The frame the ghosts are around: the shown one (nearest frame when playback is smooth).
    long current_frame() const { return m_current; }

private:
    SpacingOverlay m_overlay;
    OnionSkin m_onion;
    bool m_dots_on = false, m_onion_on = false;
    long m_current = 0;
    // What the dots were built from.
    bool m_built = false;
    std::uint64_t m_revision = 0;
    SpacingSettings m_settings;
    int m_step = 0;
    float m_scale = 0.0f;
    const Motion* m_motion = nullptr;
};

// The frame shown at `shown_seconds` for the frame step (frame_on_step when stepping, else the
// nearest frame), within [0, last frame].
long shown_frame(double shown_seconds, double fps, double duration, int frame_step);

} // namespace mp
