// The editor's look: a dark theme and the UI font.
#pragma once

#include <imgui.h>

namespace mp {

// Colours shared by the panels and the plots (so the plot's cursor is visibly the ball).
namespace theme {
inline constexpr ImU32 rgba(int r, int g, int b, int a = 255) {
    return static_cast<ImU32>(r) | static_cast<ImU32>(g) << 8 | static_cast<ImU32>(b) << 16 |
           static_cast<ImU32>(a) << 24;
}
inline constexpr ImU32 profile_line = rgba(77, 191, 242);  // the canvas curve's blue
inline constexpr ImU32 measured_line = rgba(242, 140, 51); // the canvas trace's orange
inline constexpr ImU32 cursor = rgba(250, 64, 115);        // the ball's colour
inline constexpr ImU32 plot_background = rgba(27, 29, 34);
inline constexpr ImU32 plot_grid = rgba(52, 55, 63);
inline constexpr ImU32 plot_axis = rgba(120, 125, 138);
inline constexpr ImU32 plot_text = rgba(170, 175, 186);
inline const ImVec4 accent{0.26f, 0.59f, 0.98f, 1.0f};
inline const ImVec4 warning_text{0.98f, 0.78f, 0.35f, 1.0f};
inline const ImVec4 error_text{1.00f, 0.45f, 0.45f, 1.0f};
inline const ImVec4 dim_text{0.60f, 0.62f, 0.67f, 1.0f};
} // namespace theme

// Sets the dark style, with sizes multiplied by `ui_scale` (1 on a normal screen; the content
// scale divided by the framebuffer scale on a HiDPI one).
void apply_dark_theme(float ui_scale);

// Adds the UI font to the atlas: DejaVu Sans at `pixel_size` when the system has it, ImGui's
// built-in font otherwise. `rasterize_scale` > 1 rasterizes it sharper for HiDPI framebuffers and
// sets FontGlobalScale to compensate. Call before the atlas is built.
void load_ui_font(float pixel_size, float rasterize_scale);

} // namespace mp
