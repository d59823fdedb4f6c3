// Small helpers every panel uses: tooltips.
#pragma once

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

} // namespace mp
