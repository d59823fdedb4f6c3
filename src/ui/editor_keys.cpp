// The Editor's keyed-timing wiring: K, the frame steps, the timeline window and the key diamonds
// on the canvas. The state and the edits are KeyTimeline's (timeline.hpp); this only routes input.
#include "editor.hpp"

#include "theme.hpp"
#include "timeline_view.hpp"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <cmath>
#include <string>

namespace mp {

namespace {

constexpr ImU32 diamond_colour =
    theme::rgba((key_marker_rgb >> 16) & 0xff, (key_marker_rgb >> 8) & 0xff, key_marker_rgb & 0xff);

// Where a key's place is on the path (scene units).
glm::dvec2 key_position(const Motion& motion, int key) {
    const double place = motion.timing().key(key).place;
    return motion.curve().position(motion.arc_length().param_at_distance(place * motion.length()));
}

} // namespace

void Editor::key_shortcuts() {
    const MotionSpec& spec = m_doc.scene().motion;
    if (ImGui::IsKeyPressed('K', false) && !ImGui::GetIO().KeyCtrl) {
        const StatusMessage m = m_timeline.add_key_at_ball(m_doc, motion(), m_model.shown_time());
        if (m.severity == Severity::info) on_edit_committed();
        say(m);
    }
    // The playback range's ends at the current frame; Alt+X clears it.
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.KeyCtrl && !io.KeyAlt && !io.KeyShift) { // Shift+O is the onion skin
        const long f = KeyTimeline::current_frame(spec, m_model.shown_time());
        if (ImGui::IsKeyPressed('I', false)) say(m_timeline.range().set_in(spec, f));
        if (ImGui::IsKeyPressed('O', false)) say(m_timeline.range().set_out(spec, f));
    }
    if (io.KeyAlt && !io.KeyCtrl && ImGui::IsKeyPressed('X', false) &&
        m_timeline.range().active()) {
        m_timeline.range().clear();
        say(info_message("Playback range cleared: play loops over the whole motion"));
    }
    // , and . step one frame (held: repeat), pausing playback.
    for (const auto& [key, delta] : {std::pair{',', -1}, std::pair{'.', 1}}) {
        if (!ImGui::IsKeyPressed(key, true)) continue;
        const long f =
            KeyTimeline::step(m_model.playback(), m_now, spec, m_model.shown_time(), delta);
        say(info_message("Frame " + std::to_string(f) + " of " + std::to_string(spec.last_frame()) +
                         " (" + frame_label(frame_time(f, spec.fps), spec.fps) + ")"));
    }
}

void Editor::draw_timeline_window() {
    TimelineContext ctx{m_timeline, m_doc, m_model.playback(),  m_model.status(),
                        motion(),   m_now, m_model.shown_time()};
    if (draw_timeline(ctx, m_timeline_min, m_timeline_size)) on_edit_committed();
}

// Diamonds sit this far above their place on the path (logical pixels), on a stem, so that they
// never cover a control point (the first and last keys sit on the path's end points).
static double diamond_lift(double ui_scale) {
    return 16.0 * ui_scale;
}

bool Editor::key_diamond_gesture(glm::dvec2 mouse_px, bool hovered) {
    const Motion* m = motion();
    const ImGuiIO& io = ImGui::GetIO();
    if (m_timeline.dragging() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
        m_timeline.cancel_drag();
        say(info_message("Key drag cancelled"));
        return true;
    }
    if (m_timeline.sliding()) {
        if (m != nullptr && io.MouseDown[0] && m_model.up_to_date()) {
            // The place under the pointer is below the diamond by the lift.
            const glm::dvec2 at =
                m_view.to_scene(mouse_px + glm::dvec2(0.0, diamond_lift(pixel_scale())));
            const double snap = 10.0 * pixel_scale() / m_view.pixels_per_unit;
            if (auto msg = m_timeline.drag_slide(m_doc, *m, at, snap)) say(*msg);
        }
        if (!io.MouseDown[0]) {
            if (m_timeline.end_drag()) on_edit_committed();
        }
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
        return true;
    }
    if (m == nullptr || !hovered || m->curve().segment_count() == 0 || !m_model.up_to_date())
        return false;
    const double r = 7.0 * pixel_scale();
    for (int i = 0; i < m->timing().key_count(); ++i) {
        const glm::dvec2 c =
            m_view.to_pixels(key_position(*m, i)) - glm::dvec2(0.0, diamond_lift(pixel_scale()));
        if (glm::length(c - mouse_px) > r) continue;
        ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
        if (io.MouseClicked[0]) {
            m_timeline.begin_slide(m_doc, i);
            const Key& k = m_doc.scene().motion.keys[static_cast<std::size_t>(i)];
            say(info_message("Key " + std::to_string(i) + " at " +
                                 frame_label(k.time, m_doc.scene().motion.fps),
                             "Drag along the path to move its place; near a control point it "
                             "snaps to it"));
            return true;
        }
        return false; // hovering only: the tools still show their hover
    }
    return false;
}

void Editor::draw_key_diamonds() {
    const Motion* m = motion();
    if (m == nullptr || m->curve().segment_count() == 0) return;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const auto lift = static_cast<float>(diamond_lift(m_options.ui_scale));
    const float r = 5.5f * m_options.ui_scale;
    for (int i = 0; i < m->timing().key_count(); ++i) {
        const glm::dvec2 p = scene_to_window(key_position(*m, i));
        const ImVec2 base(static_cast<float>(p.x), static_cast<float>(p.y));
        const ImVec2 c(base.x, base.y - lift);
        const bool selected = i == m_timeline.selected_key();
        const float s = selected ? r * 1.35f : r;
        dl->AddLine(base, ImVec2(c.x, c.y + s), diamond_colour, 1.0f);
        dl->AddQuadFilled(ImVec2(c.x, c.y - s), ImVec2(c.x + s, c.y), ImVec2(c.x, c.y + s),
                          ImVec2(c.x - s, c.y), diamond_colour);
        dl->AddQuad(ImVec2(c.x, c.y - s), ImVec2(c.x + s, c.y), ImVec2(c.x, c.y + s),
                    ImVec2(c.x - s, c.y),
                    selected ? theme::rgba(255, 255, 255) : theme::rgba(0, 0, 0), 1.5f);
    }
}

} // namespace mp
