#include "status_bar.hpp"

#include "theme.hpp"

#include <algorithm>

namespace mp {

void StatusBar::set(StatusMessage message, double now) {
    m_message = std::move(message);
    m_time = now;
}

const std::string& StatusBar::advice() const {
    return m_message.advice.empty() ? m_standing_advice : m_message.advice;
}

void StatusBar::draw(float x, float y, float width, float height, double now) const {
    ImGui::SetNextWindowPos(ImVec2(x, y));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10.0f, 4.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 2.0f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.085f, 0.090f, 0.102f, 1.0f));
    constexpr ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
        ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing;
    ImGui::Begin("##status", nullptr, flags);

    // Line 1: what the last action did, in its severity's colour. Line 2: what to do next.
    ImVec4 severity_colour = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    const char* badge = nullptr;
    if (m_message.severity == Severity::warning) severity_colour = theme::warning_text, badge = "!";
    if (m_message.severity == Severity::error) severity_colour = theme::error_text, badge = "x";
    // Info messages start in the accent colour and settle to the text colour within 2 s, so a
    // new message is noticed without shouting.
    ImVec4 colour = severity_colour;
    if (m_message.severity == Severity::info) {
        const float f = static_cast<float>(std::clamp((now - m_time) / 2.0, 0.0, 1.0));
        const ImVec4 a = theme::accent;
        colour = ImVec4(a.x + (severity_colour.x - a.x) * f, a.y + (severity_colour.y - a.y) * f,
                        a.z + (severity_colour.z - a.z) * f, 1.0f);
    }
    if (badge != nullptr) {
        ImGui::TextColored(severity_colour, "[%s]", badge);
        ImGui::SameLine();
    }
    ImGui::TextColored(colour, "%s", m_message.text.empty() ? "Ready" : m_message.text.c_str());
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(m_message.text.c_str()).x > width - 40.0f)
        ImGui::SetTooltip("%s", m_message.text.c_str());
    const std::string& adv = advice();
    ImGui::TextColored(theme::dim_text, "%s", adv.empty() ? " " : adv.c_str());
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(adv.c_str()).x > width - 40.0f)
        ImGui::SetTooltip("%s", adv.c_str());
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::PopStyleVar(2);
}

} // namespace mp
