#include "panels.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include "core/format_number.hpp"

#include <imgui.h>

#include <string>

namespace mp {

void draw_playback_panel(PanelContext& ctx, double shown_time) {
    const float w = ImGui::GetContentRegionAvail().x;
    const float half = (w - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    const bool playing = ctx.playback.playing();
    if (playing) {
        ImGui::PushStyleColor(ImGuiCol_Button,
                              ImVec4(theme::accent.x, theme::accent.y, theme::accent.z, 0.65f));
    }
    if (ImGui::Button(playing ? "Pause" : "Play", ImVec2(half, 0))) {
        ctx.playback.toggle(ctx.now);
        ctx.say(info_message(ctx.playback.playing() ? "Playing" : "Paused"));
    }
    if (playing) ImGui::PopStyleColor();
    tooltip("Start or pause the ball (Space).");
    ImGui::SameLine();
    if (ImGui::Button("Rewind", ImVec2(half, 0))) {
        ctx.playback.rewind(ctx.now);
        ctx.say(info_message("Rewound to t = 0"));
    }
    tooltip("Back to the first point (Home).");

    const struct {
        Motion::Playback mode;
        const char* label;
        const char* tip;
    } modes[] = {{Motion::Playback::once, "Once", "Play to the end and stop on the last point."},
                 {Motion::Playback::loop, "Loop", "Start over from the first point at the end."},
                 {Motion::Playback::ping_pong, "Ping-pong", "Play forwards, then backwards."}};
    for (int i = 0; i < 3; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(modes[i].label, ctx.playback.mode() == modes[i].mode)) {
            ctx.playback.set_mode(modes[i].mode);
            ctx.say(info_message(std::string("Playback: ") + modes[i].label));
        }
        tooltip(modes[i].tip);
    }

    double speed = ctx.playback.speed();
    const double lo = Playback::min_speed, hi = Playback::max_speed;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Speed");
    ImGui::SameLine(ImGui::GetFontSize() * 5.5f);
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderScalar("##speed", ImGuiDataType_Double, &speed, &lo, &hi, "x %.2f",
                            ImGuiSliderFlags_Logarithmic)) {
        const double kept = ctx.playback.set_speed(speed, ctx.now);
        if (kept != speed)
            ctx.say(warning_message("Playback speed must be between x0.05 and x8 — clamped"));
    }
    tooltip("Playback rate (1 = real time). Changes how fast the clock runs, not the motion.");

    // The ball's own time on the motion (wrapped in loop and ping-pong), not the clock's.
    const double duration = ctx.scene.motion.duration();
    const std::string readout =
        "Time " + format_readable(shown_time, 3) + " s of " + format_readable(duration) + " s";
    ImGui::PushStyleColor(ImGuiCol_Text, theme::dim_text);
    ImGui::TextUnformatted(readout.c_str());
    ImGui::PopStyleColor();
}

} // namespace mp
