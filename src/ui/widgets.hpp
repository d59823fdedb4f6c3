// Small helpers every panel uses: tooltips, and tying a widget's edit to one undo step.
#pragma once

#include "document.hpp"

#include <imgui.h>

namespace mp {

// A tooltip for the last item (every control has one, as the paper's section 4 asks).
inline void tooltip(const char* text) {
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

// Call right after a continuous widget (slider, drag, typed field): the document edit opens when
// the widget becomes active and closes when it is released, so one drag is one undo step.
inline void track_widget_edit(Document& doc, const char* label) {
    if (ImGui::IsItemActivated()) doc.begin_edit(label);
}
inline void finish_widget_edit(Document& doc, bool* committed) {
    if (ImGui::IsItemDeactivated() && doc.editing()) {
        if (doc.end_edit() && committed != nullptr) *committed = true;
    }
}

} // namespace mp
