#include "spacing_panel.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include "core/format_number.hpp"
#include "core/frame_spacing.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

constexpr ImU32 chart_line = theme::rgba(120, 125, 138);
constexpr ImU32 chart_key = theme::rgba(255, 211, 74); // the key markers' yellow
constexpr ImU32 chart_tick = theme::rgba(245, 245, 204);
constexpr ImU32 chart_active = theme::rgba(250, 64, 115);

void frame_step_buttons(SpacingPanelContext& ctx) {
    static const char* const labels[] = {"Smooth", "1s", "2s", "3s"};
    static const char* const names[] = {"smooth", "on ones", "on twos", "on threes"};
    static const char* const tips[] = {
        "Play at the clock's exact time (between frames too).",
        "On ones: show and play every output frame (the motion's fps).",
        "On twos: show and play every second frame, each drawing held for two.",
        "On threes: show and play every third frame."};
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Frames");
    for (int i = 0; i <= Playback::max_frame_step; ++i) {
        ImGui::SameLine(i == 0 ? ImGui::GetFontSize() * 5.0f : 0.0f);
        if (ImGui::RadioButton(labels[i], ctx.playback.frame_step() == i)) {
            ctx.playback.set_frame_step(i);
            ctx.say(info_message(std::string("Frames: ") + names[i]));
        }
        tooltip(tips[i]);
    }
}

// The chart of the selected span: its keys at the ends of a line, a tick per in-between at its
// place within the span; a tick can be dragged along the line.
void spacing_chart(SpacingPanelContext& ctx) {
    const Motion* m = ctx.motion;
    const float fs = ImGui::GetFontSize();
    const float w = ImGui::GetContentRegionAvail().x;
    const float h = fs * 3.0f;
    const ImVec2 lo = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##spacing_chart", ImVec2(std::max(1.0f, w), h));
    const bool active = ImGui::IsItemActive();
    const bool activated = ImGui::IsItemActivated();
    const bool released = ImGui::IsItemDeactivated();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(lo, ImVec2(lo.x + w, lo.y + h), theme::plot_background, 3.0f);
    if (m == nullptr || m->curve().segment_count() == 0) {
        if (ctx.drag.dragging()) ctx.drag.cancel();
        return;
    }
    const int span = std::clamp(ctx.selected_span, 0, m->timing().span_count() - 1);
    const SpanChart chart = span_chart(*m, span, m->fps(), std::max(1, ctx.playback.frame_step()));
    const float x0 = lo.x + fs * 0.8f, x1 = lo.x + w - fs * 0.8f;
    const float y = lo.y + h * 0.42f;
    ctx.chart = {true, span, x0, x1, y};
    auto to_x = [&](double local) { return x0 + static_cast<float>(local) * (x1 - x0); };
    dl->AddLine(ImVec2(x0, y), ImVec2(x1, y), chart_line, 1.5f);
    for (const float x : {x0, x1})
        dl->AddLine(ImVec2(x, y - fs * 0.8f), ImVec2(x, y + fs * 0.8f), chart_key, 2.5f);

    const ImVec2 mouse = ImGui::GetIO().MousePos;
    int nearest = -1;
    float best = fs * 0.5f;
    for (std::size_t i = 0; i < chart.ticks.size(); ++i) {
        const float d = std::abs(to_x(chart.ticks[i].local) - mouse.x);
        if (d < best && std::abs(mouse.y - y) < h * 0.5f) best = d, nearest = static_cast<int>(i);
    }
    if (activated && nearest >= 0) {
        if (auto refused = ctx.drag.begin(ctx.doc, *m, span,
                                          chart.ticks[static_cast<std::size_t>(nearest)].frame))
            ctx.say(std::move(*refused));
    }
    if (ctx.drag.dragging()) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
            ctx.drag.cancel();
            ctx.say(info_message("Drag cancelled"));
        } else if (active) {
            ctx.say(ctx.drag.drag_to((mouse.x - x0) / std::max(1.0f, x1 - x0)));
        } else if (released || !active) {
            ctx.committed = ctx.drag.end() || ctx.committed;
        }
    }
    for (std::size_t i = 0; i < chart.ticks.size(); ++i) {
        const ChartTick& t = chart.ticks[i];
        const float x = to_x(t.local);
        const bool hot = (ctx.drag.dragging() && t.frame == ctx.drag.frame()) ||
                         (!ctx.drag.dragging() && static_cast<int>(i) == nearest);
        dl->AddLine(ImVec2(x, y - fs * 0.45f), ImVec2(x, y + fs * 0.45f),
                    hot ? chart_active : chart_tick, hot ? 2.5f : 1.25f);
        if (hot || (ctx.settings.label_every > 0 && t.frame % ctx.settings.label_every == 0)) {
            const std::string label = std::to_string(t.frame);
            const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
            dl->AddText(ImVec2(x - ts.x * 0.5f, y + fs * 0.55f),
                        hot ? chart_active : theme::plot_text, label.c_str());
        }
    }
    if (ImGui::IsItemHovered() && !ctx.drag.dragging())
        tooltip("The in-betweens of the selected span between its two keys (the chart on a key "
                "drawing). Drag a tick to move that frame along the path: the span's ease is "
                "re-fitted through it and the other ticks follow. Escape cancels.");
}

} // namespace

void draw_spacing_panel(SpacingPanelContext& ctx) {
    SpacingSettings& s = ctx.settings;
    ImGui::Checkbox("Frame dots (J)", &s.show_dots);
    tooltip("A dot on the path at every frame the motion is delivered at (its fps): their "
            "spacing is the timing. Key frames are ringed.");
    ImGui::SameLine();
    ImGui::Checkbox("By speed", &s.colour_by_speed);
    tooltip("Colour the dots from blue (slow) to red (fast).");
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Numbers");
    ImGui::SameLine(ImGui::GetFontSize() * 5.0f);
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::SliderInt("##label_every", &s.label_every, 0, 48,
                     s.label_every == 0 ? "none" : "every %d");
    tooltip("Write the frame number beside every N-th dot (0: none).");
    frame_step_buttons(ctx);

    ImGui::Checkbox("Onion skin (Shift+O)", &s.onion);
    tooltip("Ghosts of the ball at the frames before (red) and after (green) the one shown, "
            "fading with distance.");
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Ghosts");
    ImGui::SameLine(ImGui::GetFontSize() * 5.0f);
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::SliderInt("##onion_count", &s.onion_count, 1, max_onion_count, "%d each side");
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Every");
    ImGui::SameLine(ImGui::GetFontSize() * 5.0f);
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::SliderInt("##onion_step", &s.onion_step, 1, max_onion_step, "%d frames");
    s.onion_count = std::clamp(s.onion_count, 1, max_onion_count);
    s.onion_step = std::clamp(s.onion_step, 1, max_onion_step);
    s.label_every = std::clamp(s.label_every, 0, 1000);

    ImGui::PushStyleColor(ImGuiCol_Text, theme::dim_text);
    ImGui::Text("Spacing chart, span %d", ctx.selected_span);
    ImGui::PopStyleColor();
    spacing_chart(ctx);
}

void spacing_shortcuts(SpacingSettings& settings, StatusBar& status, double now) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl || io.KeyAlt) return;
    if (ImGui::IsKeyPressed('J', false)) {
        settings.show_dots = !settings.show_dots;
        status.set(info_message(settings.show_dots ? "Frame dots on" : "Frame dots off"), now);
    }
    // Shift+O: plain O sets the playback range's out point (editor_keys.cpp), as I sets its in.
    if (io.KeyShift && ImGui::IsKeyPressed('O', false)) {
        settings.onion = !settings.onion;
        status.set(info_message(settings.onion ? "Onion skin on" : "Onion skin off"), now);
    }
}

} // namespace mp
