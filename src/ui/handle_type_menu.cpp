#include "handle_type_menu.hpp"

#include "theme.hpp"

#include <imgui.h>

#include <string>

namespace mp {

namespace {

constexpr const char* menu_id = "Handle type##canvas";

const char* type_tooltip(HandleType type) {
    switch (type) {
    case HandleType::free:
        return "The two sides move independently: a corner where they disagree (C0).";
    case HandleType::aligned:
        return "The two sides stay on one line, each with its own length: the direction is "
               "continuous (G1), the speed may jump.";
    case HandleType::mirrored:
        return "The two sides are mirror images: direction and length agree (C1).";
    case HandleType::automatic:
        return "Computed from the neighbouring points and recomputed when they move: the smooth "
               "curve through them (C1). Dragging a handle makes it aligned.";
    case HandleType::vector:
        return "Each side points at its neighbouring point: straight towards it, recomputed when "
               "it moves. Dragging a handle makes it free.";
    }
    return "";
}

} // namespace

HandleTypeMenuFrame draw_handle_type_menu(Document& doc, CanvasTools& tools, bool keys_free) {
    HandleTypeMenuFrame frame;
    const bool open = ImGui::IsPopupOpen(menu_id);
    const ImGuiIO& io = ImGui::GetIO();
    if (!open && keys_free && !tools.dragging() && !io.KeyCtrl && !io.KeyAlt &&
        ImGui::IsKeyPressed('V', false)) {
        frame.message = handle_type_refusal(doc.scene().curve, tools.selected_point());
        if (!frame.message) ImGui::OpenPopup(menu_id);
        frame.open = ImGui::IsPopupOpen(menu_id);
        return frame;
    }
    if (!ImGui::BeginPopup(menu_id)) return frame;
    const CurveSpec& c = doc.scene().curve;
    const int sel = tools.selected_point();
    const int owner = handle_type_owner(c, sel);
    if (owner < 0 || !has_handle_types(c)) { // undone or cleared while open
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return frame;
    }
    ImGui::TextColored(theme::dim_text, "Handle type of %s %d",
                       c.kind == CurveKind::bezier ? "anchor" : "point", owner);
    ImGui::Separator();
    const HandleType current = handle_type(c, sel);
    int number = 1;
    std::optional<HandleType> chosen;
    for (HandleType type : all_handle_types) {
        const std::string key = std::to_string(number);
        if (ImGui::MenuItem(handle_type_label(type), key.c_str(), type == current)) chosen = type;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", type_tooltip(type));
        if (ImGui::IsKeyPressed('0' + number, false)) chosen = type;
        ++number;
    }
    frame.open = true;
    if (chosen) {
        frame.message = tools.set_selected_handle_type(doc, *chosen);
        frame.edited = frame.message && frame.message->severity == Severity::info;
        frame.open = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return frame;
}

} // namespace mp
