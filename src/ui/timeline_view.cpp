#include "timeline_view.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include "core/format_number.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace mp {

double TimelineScale::x_of(double frame) const {
    if (last_frame <= 0) return x0;
    return x0 + (x1 - x0) * frame / static_cast<double>(last_frame);
}

long TimelineScale::frame_at(double x) const {
    if (last_frame <= 0 || !(x1 > x0)) return 0;
    const double f = (x - x0) / (x1 - x0) * static_cast<double>(last_frame);
    return std::clamp(std::lround(f), 0L, last_frame);
}

namespace {

constexpr ImU32 key_colour =
    theme::rgba((key_marker_rgb >> 16) & 0xff, (key_marker_rgb >> 8) & 0xff, key_marker_rgb & 0xff);
constexpr ImU32 jump_colour = theme::rgba(255, 90, 90);
constexpr ImU32 span_colour = theme::rgba(45, 60, 82);
constexpr ImU32 span_selected = theme::rgba(50, 100, 170);
constexpr ImU32 range_colour = theme::rgba(120, 220, 140);
constexpr ImU32 range_outside = theme::rgba(0, 0, 0, 120);

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 fill, ImU32 outline) {
    dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r),
                      ImVec2(c.x - r, c.y), fill);
    dl->AddQuad(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r),
                ImVec2(c.x - r, c.y), outline, 1.5f);
}

// A tick every `step` frames with a label every `label_step`, so labels stay apart.
long nice_step(double pixels_per_frame, double min_pixels) {
    for (long s : {1L, 2L, 5L, 10L, 12L, 24L, 48L, 60L, 120L, 240L, 600L, 1200L, 2400L, 6000L})
        if (s * pixels_per_frame >= min_pixels) return s;
    return 12000;
}

} // namespace

bool draw_timeline(TimelineContext& ctx, glm::dvec2 origin, glm::dvec2 size) {
    const MotionSpec& spec = ctx.doc.scene().motion;
    ctx.timeline.keep_valid(spec);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(origin.x), static_cast<float>(origin.y)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(size.x), static_cast<float>(size.y)));
    ImGui::Begin("##timeline", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoScrollWithMouse);
    const float fs = ImGui::GetFontSize();
    const ImVec2 lo = ImGui::GetCursorScreenPos();
    const float width = std::max(1.0f, ImGui::GetContentRegionAvail().x);
    const float height = std::max(1.0f, ImGui::GetContentRegionAvail().y);
    ImGui::InvisibleButton("##track", ImVec2(width, height));
    const bool hovered = ImGui::IsItemHovered();
    const bool active = ImGui::IsItemActive();
    const bool pressed = ImGui::IsItemActivated();

    TimelineScale scale;
    scale.x0 = lo.x + fs * 0.8;
    scale.x1 = lo.x + width - fs * 0.8;
    scale.last_frame = std::max(1L, spec.last_frame());
    const double fps = spec.fps;
    const float track_top = lo.y + fs * 1.3f;
    const float track_bottom = lo.y + height - fs * 0.3f;
    const float key_y = (track_top + track_bottom) * 0.5f;
    const float key_r = fs * 0.45f;

    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(lo, ImVec2(lo.x + width, lo.y + height), theme::plot_background);

    // Spans: the selected one lit; a click on one selects it.
    const int keys = static_cast<int>(spec.keys.size());
    for (int i = 0; i + 1 < keys; ++i) {
        const auto a =
            static_cast<float>(scale.x_of(spec.keys[static_cast<std::size_t>(i)].time * fps));
        const auto b =
            static_cast<float>(scale.x_of(spec.keys[static_cast<std::size_t>(i + 1)].time * fps));
        dl->AddRectFilled(ImVec2(a, track_top), ImVec2(b, track_bottom),
                          i == ctx.timeline.selected_span() ? span_selected : span_colour);
        const std::string name(to_string(spec.spans[static_cast<std::size_t>(i)].kind));
        if (ImGui::CalcTextSize(name.c_str()).x < b - a - key_r * 3.0f)
            dl->AddText(ImVec2(a + key_r * 1.5f, track_top + 1.0f), theme::plot_text, name.c_str());
    }

    // The read-out of the current frame, top right; frame labels stop short of it.
    const long frame = KeyTimeline::current_frame(spec, ctx.shown_time);
    const std::string read_out =
        "frame " + std::to_string(frame) + " / " + std::to_string(spec.last_frame()) + "  (" +
        format_readable(frame_time(frame, fps), 4) + " s, " + format_readable(fps, 4) + " fps)";
    const ImVec2 ts = ImGui::CalcTextSize(read_out.c_str());
    const float read_out_x = lo.x + width - ts.x - fs * 0.5f;

    // Frame ticks and labels.
    const double ppf = (scale.x1 - scale.x0) / static_cast<double>(scale.last_frame);
    const long tick = nice_step(ppf, 6.0);
    const long label = nice_step(ppf, fs * 3.5);
    for (long f = 0; f <= scale.last_frame; f += tick) {
        const auto x = static_cast<float>(scale.x_of(static_cast<double>(f)));
        const bool labelled = f % label == 0;
        dl->AddLine(ImVec2(x, track_top - (labelled ? fs * 0.35f : fs * 0.15f)),
                    ImVec2(x, track_top), theme::plot_axis);
        if (labelled && x + fs * 2.5f < read_out_x) {
            const std::string t = std::to_string(f);
            dl->AddText(ImVec2(x + 2.0f, lo.y), theme::plot_text, t.c_str());
        }
    }

    // The marker under the pointer, if any (the nearest within the marker's radius).
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    int hovered_key = -1;
    double best = key_r * 1.6;
    for (int i = 0; i < keys; ++i) {
        const double x = scale.x_of(spec.keys[static_cast<std::size_t>(i)].time * fps);
        const double d = std::abs(mouse.x - x);
        if (hovered && d <= best && std::abs(mouse.y - key_y) <= key_r * 2.5) {
            best = d;
            hovered_key = i;
        }
    }

    // The playback range's handles, in the band above the track (keys take precedence).
    PlaybackRange& range = ctx.timeline.range();
    std::optional<PlaybackRange::End> hovered_end;
    if (range.active() && hovered && hovered_key < 0 && mouse.y < track_top) {
        const double din = std::abs(mouse.x - scale.x_of(static_cast<double>(range.in_frame())));
        const double dout = std::abs(mouse.x - scale.x_of(static_cast<double>(range.out_frame())));
        if (std::min(din, dout) <= key_r * 1.6)
            hovered_end = din <= dout ? PlaybackRange::End::in : PlaybackRange::End::out;
    }

    bool committed = false;
    const long pointer_frame = scale.frame_at(mouse.x);
    if (pressed && hovered_end) {
        range.begin_drag(*hovered_end);
    } else if (pressed) {
        if (hovered_key >= 0) {
            ctx.timeline.begin_retime(ctx.doc, hovered_key);
            const Key& k = spec.keys[static_cast<std::size_t>(hovered_key)];
            ctx.status.set(info_message("Key " + std::to_string(hovered_key) + " at " +
                                            frame_label(k.time, fps),
                                        hovered_key == 0 ? "The first key stays at frame 0"
                                                         : "Drag to retime it; Delete removes it"),
                           ctx.now);
        } else {
            ctx.timeline.clear_key();
            ctx.timeline.select_span(spec, span_at_time(spec, frame_time(pointer_frame, fps)));
        }
    }
    if (active && range.dragging()) {
        if (auto m = range.drag_to(spec, pointer_frame)) ctx.status.set(*m, ctx.now);
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    } else if (active && ctx.timeline.retiming()) {
        if (auto m = ctx.timeline.drag_retime(ctx.doc, pointer_frame)) ctx.status.set(*m, ctx.now);
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    } else if (active) {
        KeyTimeline::go_to_frame(ctx.playback, ctx.now, spec, pointer_frame);
    }
    if (ImGui::IsItemDeactivated() && ctx.timeline.retiming()) committed = ctx.timeline.end_drag();
    if (ImGui::IsItemDeactivated()) range.end_drag();
    if (hovered_key >= 0 || hovered_end) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

    // The playback range: the frames outside it dimmed, a bracket at each end.
    if (range.active()) {
        const auto xi = static_cast<float>(scale.x_of(static_cast<double>(range.in_frame())));
        const auto xo = static_cast<float>(scale.x_of(static_cast<double>(range.out_frame())));
        const auto left = static_cast<float>(scale.x0), right = static_cast<float>(scale.x1);
        if (xi > left)
            dl->AddRectFilled(ImVec2(left, track_top), ImVec2(xi, track_bottom), range_outside);
        if (xo < right)
            dl->AddRectFilled(ImVec2(xo, track_top), ImVec2(right, track_bottom), range_outside);
        const float top = track_top - fs * 0.75f, h = fs * 0.6f;
        dl->AddLine(ImVec2(xi, top), ImVec2(xi, track_bottom), range_colour, 2.0f);
        dl->AddTriangleFilled(ImVec2(xi, top), ImVec2(xi + h, top + h * 0.5f), ImVec2(xi, top + h),
                              range_colour);
        dl->AddLine(ImVec2(xo, top), ImVec2(xo, track_bottom), range_colour, 2.0f);
        dl->AddTriangleFilled(ImVec2(xo, top), ImVec2(xo - h, top + h * 0.5f), ImVec2(xo, top + h),
                              range_colour);
    }

    // Key markers: lit when selected, red-outlined where the speed jumps.
    const MotionSpec& now = ctx.doc.scene().motion; // after this frame's retime
    const Motion* motion = ctx.motion;
    for (int i = 0; i < static_cast<int>(now.keys.size()); ++i) {
        const Key& k = now.keys[static_cast<std::size_t>(i)];
        const auto x = static_cast<float>(scale.x_of(k.time * fps));
        const bool selected = i == ctx.timeline.selected_key();
        const bool jump = motion != nullptr && i < motion->timing().key_count() &&
                          motion->timing().speeds(i).jump;
        diamond(dl, ImVec2(x, key_y), selected ? key_r * 1.3f : key_r, key_colour,
                jump ? jump_colour
                     : (selected ? theme::rgba(255, 255, 255) : theme::rgba(0, 0, 0)));
        if (k.smooth) dl->AddCircle(ImVec2(x, key_y), key_r * 1.7f, key_colour, 12, 1.0f);
    }

    // The playhead on the current frame (as this frame's scrub left it).
    const long head = active && !ctx.timeline.retiming()
                          ? pointer_frame
                          : KeyTimeline::current_frame(now, ctx.shown_time);
    const auto px = static_cast<float>(scale.x_of(static_cast<double>(head)));
    dl->AddLine(ImVec2(px, lo.y + fs * 1.0f), ImVec2(px, track_bottom), theme::cursor, 2.0f);
    dl->AddText(ImVec2(read_out_x, lo.y), theme::cursor, read_out.c_str());

    if (hovered && hovered_key >= 0 && !active) {
        const Key& k = now.keys[static_cast<std::size_t>(hovered_key)];
        std::string tip = "Key " + std::to_string(hovered_key) + ": " + frame_label(k.time, fps);
        if (motion != nullptr && hovered_key < motion->timing().key_count()) {
            const KeySpeeds sp = motion->timing().speeds(hovered_key);
            tip += "\nspeed before " + format_readable(sp.before * motion->length(), 4) +
                   ", after " + format_readable(sp.after * motion->length(), 4) + " units/s" +
                   (sp.jump ? "  (jump)" : "") + "\n" + std::string(to_string(sp.continuity));
        }
        tooltip(tip.c_str());
    }
    ImGui::End();
    return committed;
}

} // namespace mp
