#include "panels.hpp"

#include "joint_readout.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace mp {

const char* curve_kind_label(CurveKind k) {
    switch (k) {
    case CurveKind::linear:
        return "Linear";
    case CurveKind::catmull_rom:
        return "Catmull-Rom";
    case CurveKind::bezier:
        return "Bezier";
    case CurveKind::hermite:
        return "Hermite";
    }
    return "";
}

namespace {

const char* kind_tooltip(CurveKind k) {
    switch (k) {
    case CurveKind::linear:
        return "Straight lines through every point (the paper's linear interpolation, fig. 1a). "
               "The ball turns sharply at each point. Shortcut: 1";
    case CurveKind::catmull_rom:
        return "A smooth curve through every point (fig. 1b). Alpha picks the knot spacing. "
               "Shortcut: 2";
    case CurveKind::bezier:
        return "Composite cubic Bezier (matrix M_B): anchors are passed through, handles pull the "
               "curve. Every 3 points after the first complete a segment. Click-drag places a "
               "smooth anchor. Shortcut: 3";
    case CurveKind::hermite:
        return "Composite cubic Hermite (matrix M_H): the curve passes through every point with "
               "the tangent you draw by dragging out from the point. Shortcut: 4";
    }
    return "";
}

// A selectable that looks like a toggle button.
bool kind_button(CurveKind k, bool active, float width) {
    if (active) {
        ImGui::PushStyleColor(ImGuiCol_Button,
                              ImVec4(theme::accent.x, theme::accent.y, theme::accent.z, 0.65f));
        ImGui::PushStyleColor(ImGuiCol_ButtonHovered, theme::accent);
    }
    const bool pressed = ImGui::Button(curve_kind_label(k), ImVec2(width, 0));
    if (active) ImGui::PopStyleColor(2);
    tooltip(kind_tooltip(k));
    return pressed;
}

bool finite_coordinate(double v) {
    return std::isfinite(v) && std::abs(v) <= max_edit_coordinate;
}

} // namespace

void PanelContext::end_if_released(const char* label) {
    if (ImGui::IsItemDeactivated()) edits.push_back({PanelEdit::Kind::end, label, std::nullopt});
}

StatusMessage curve_kind_message(const CurveSpec& c, CurveKind kind) {
    if (c.kind == kind)
        return info_message(std::string("Curve kind is already ") + curve_kind_label(kind));
    const bool made_tangents = kind == CurveKind::hermite && c.tangents.size() != c.points.size();
    std::string text = std::string("Curve kind: ") + curve_kind_label(kind) + " (points kept";
    if (made_tangents) text += "; default tangents from neighbouring points";
    if (kind == CurveKind::bezier) {
        // pending_point_count of the switched curve, from the count alone.
        const int n = static_cast<int>(c.points.size());
        const int pending = n >= 4 ? n - (3 * ((n - 1) / 3) + 1) : n;
        if (pending > 0) text += "; " + std::to_string(pending) + " pending";
    }
    text += ")";
    return info_message(text);
}

void draw_curve_panel(PanelContext& ctx) {
    const CurveSpec& c = ctx.scene.curve;
    const float w = ImGui::GetContentRegionAvail().x;
    const float half = (w - ImGui::GetStyle().ItemSpacing.x) * 0.5f;

    int column = 0;
    for (CurveKind k :
         {CurveKind::linear, CurveKind::catmull_rom, CurveKind::bezier, CurveKind::hermite}) {
        if (column == 1) ImGui::SameLine();
        if (kind_button(k, c.kind == k, half)) {
            ctx.say(curve_kind_message(c, k));
            if (c.kind != k)
                ctx.apply(std::string("Curve kind: ") + curve_kind_label(k), SetCurveKind{k});
        }
        column = 1 - column;
    }

    const CurveSpec& cur = ctx.scene.curve;
    if (cur.kind == CurveKind::catmull_rom) {
        double alpha = cur.alpha;
        const double lo = 0.0, hi = 1.0;
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted("Alpha");
        ImGui::SameLine(ImGui::GetFontSize() * 5.5f);
        ImGui::SetNextItemWidth(-1.0f);
        const bool changed =
            ImGui::SliderScalar("##alpha", ImGuiDataType_Double, &alpha, &lo, &hi, "%.2f");
        if (changed) {
            if (!std::isfinite(alpha)) {
                ctx.say(error_message("alpha must be a number between 0 and 1"));
            } else {
                const double a = std::clamp(alpha, 0.0, 1.0);
                if (a != alpha)
                    ctx.say(warning_message("alpha must be between 0 (uniform) and 1 (chordal) — "
                                            "clamped"));
                ctx.live("Catmull-Rom alpha", SetAlpha{a}, ImGui::IsItemActive());
            }
        }
        ctx.end_if_released("Catmull-Rom alpha");
        tooltip("Knot spacing exponent: 0 uniform, 0.5 centripetal (no cusps or self-loops inside "
                "a segment), 1 chordal. Ctrl+click to type a value.");
        const float third = (w - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
        ImGui::PushStyleVar(ImGuiStyleVar_FramePadding,
                            ImVec2(2.0f, ImGui::GetStyle().FramePadding.y));
        const struct {
            const char* label;
            double value;
            const char* tip;
        } presets[] = {{"Uniform", 0.0, "alpha = 0"},
                       {"Centripetal", 0.5, "alpha = 0.5 (default)"},
                       {"Chordal", 1.0, "alpha = 1"}};
        for (int i = 0; i < 3; ++i) {
            if (i > 0) ImGui::SameLine();
            if (ImGui::Button(presets[i].label, ImVec2(third, 0)) &&
                cur.alpha != presets[i].value) {
                ctx.apply("Catmull-Rom alpha", SetAlpha{presets[i].value});
                ctx.say(info_message(std::string("Catmull-Rom: ") + presets[i].label + " (" +
                                     presets[i].tip + ")"));
            }
            tooltip(presets[i].tip);
        }
        ImGui::PopStyleVar();
    } else if (cur.kind == CurveKind::hermite) {
        if (ImGui::Button("Reset tangents", ImVec2(w, 0)) && !cur.points.empty()) {
            ctx.apply("Reset tangents", ResetTangents{});
            ctx.say(info_message("Every point back to auto: tangents from the neighbours"));
        }
        tooltip("Every point back to the Auto handle type: its tangent is (P[i+1] - P[i-1]) / 2 "
                "(the chord at the ends), recomputed when a neighbour moves.");
    } else if (cur.kind == CurveKind::bezier) {
        const int pending = pending_point_count(cur);
        const int more = cur.points.empty() ? 1 : 3 - (static_cast<int>(cur.points.size()) - 1) % 3;
        ImGui::PushStyleColor(ImGuiCol_Text, theme::dim_text);
        ImGui::TextWrapped("%d pending; %d more point%s complete%s the next segment", pending, more,
                           more == 1 ? "" : "s", more == 1 ? "s" : "");
        ImGui::PopStyleColor();
        tooltip("A segment needs 3 points after the previous anchor: out handle, in handle, "
                "anchor. Pending points are drawn grey until their segment is complete.");
    }

    ImGui::Text("%zu points, %d segments", cur.points.size(), segment_count(cur));
    tooltip("Control points of the curve and the segments they make.");
    ImGui::SameLine(w - ImGui::CalcTextSize("Clear").x - ImGui::GetStyle().FramePadding.x);
    ImGui::BeginDisabled(cur.points.empty());
    if (ImGui::SmallButton("Clear")) {
        ctx.apply("Clear points", ClearPoints{});
        ctx.tools.select(-1);
        ctx.say(info_message("Cleared all points (Ctrl+Z brings them back)"));
    }
    ImGui::EndDisabled();
    tooltip("Remove every point (undoable).");
    if (!ctx.continuity.empty()) {
        ImGui::TextColored(theme::dim_text, "Joints: %.*s", static_cast<int>(ctx.continuity.size()),
                           ctx.continuity.data());
        tooltip("Continuity at each joint between segments, measured from the derivatives "
                "(section 1, fig. 3): C0 positions meet, G1 directions agree, C1 first "
                "derivatives agree, C2 second derivatives too.");
    }
    if (const std::string jumps = speed_jump_readout(cur, ctx.joints); !jumps.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, theme::warning_text);
        ImGui::TextWrapped("%s", jumps.c_str());
        ImGui::PopStyleColor();
        tooltip("At a corner (C0) the direction turns at once: the ball's velocity jumps there "
                "whatever the timing. At a G1 joint only dP/du jumps in length: the exact "
                "arc-length motion keeps the profile's speed through it, but a table lookup (or "
                "anything moving by the curve parameter) shows a speed jump. Select the point "
                "and press V: Auto or Mirrored makes it C1.");
    }

    // The selected point, for exact values.
    const int sel = ctx.tools.selected_point();
    if (sel < 0 || sel >= static_cast<int>(cur.points.size())) return;
    ImGui::Spacing();
    const char* role = "";
    if (cur.kind == CurveKind::bezier) {
        if (sel > 3 * segment_count(cur) && segment_count(cur) > 0)
            role = " (pending)";
        else if (bezier_role(sel) == BezierRole::anchor)
            role = " (anchor)";
        else
            role = " (handle)";
    }
    ImGui::Text("Point %d%s", sel, role);
    if (has_handle_types(cur) &&
        handle_type_owner(cur, sel) < static_cast<int>(cur.points.size())) {
        // The same choice as the V menu on the canvas.
        const HandleType type = handle_type(cur, sel);
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted("Handles");
        ImGui::SameLine(ImGui::GetFontSize() * 5.5f);
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::BeginCombo("##handle_type", handle_type_label(type))) {
            for (HandleType t : all_handle_types)
                if (ImGui::Selectable(handle_type_label(t), t == type) && t != type) {
                    ctx.apply(std::string("Handle type: ") + handle_type_label(t),
                              SetHandleTypes{{sel, sel}, t});
                    ctx.say(info_message(std::string(handle_type_label(t)) + " handles at point " +
                                         std::to_string(handle_type_owner(cur, sel))));
                }
            ImGui::EndCombo();
        }
        tooltip("Handle type of this point (Bezier: of its anchor): Free, Aligned (G1), Mirrored "
                "(C1), Auto (smooth through the neighbours) or Vector (pointing at them). "
                "Shortcut on the canvas: V. Alt-drag makes a point Free.");
    }
    // Typed values apply on Enter, as one undo step each.
    constexpr ImGuiInputTextFlags enter = ImGuiInputTextFlags_EnterReturnsTrue;
    glm::dvec2 p = cur.points[static_cast<std::size_t>(sel)];
    ImGui::SetNextItemWidth(w);
    if (ImGui::InputScalarN("##pos", ImGuiDataType_Double, &p.x, 2, nullptr, nullptr, "%.3f",
                            enter)) {
        if (finite_coordinate(p.x) && finite_coordinate(p.y)) {
            ctx.apply("Edit point " + std::to_string(sel), MovePoints{sel, {p}});
            ctx.say(info_message("Point " + std::to_string(sel) + " set"));
        } else {
            ctx.say(error_message("A coordinate must be a finite number within ±1e9 — refused"));
        }
    }
    tooltip("Position of the selected point (x, y in scene units, y up). Type a value and press "
            "Enter.");

    if (cur.kind == CurveKind::hermite && cur.tangents.size() == cur.points.size()) {
        ImGui::Text("Tangent dP/du");
        glm::dvec2 t = cur.tangents[static_cast<std::size_t>(sel)];
        ImGui::SetNextItemWidth(w);
        if (ImGui::InputScalarN("##tan", ImGuiDataType_Double, &t.x, 2, nullptr, nullptr, "%.3f",
                                enter)) {
            if (finite_coordinate(t.x) && finite_coordinate(t.y)) {
                ctx.apply("Edit tangent " + std::to_string(sel), SetTangent{sel, t});
                ctx.say(info_message("Tangent of point " + std::to_string(sel) + " set"));
            } else {
                ctx.say(error_message("A tangent must be finite and within ±1e9 — refused"));
            }
        }
        tooltip("The Hermite tangent at this point (the t vector of M_H), in scene units per "
                "segment. The arrow on the canvas shows a third of it. Enter applies.");
    }
}

} // namespace mp
