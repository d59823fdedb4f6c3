#include "file_dialog.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <system_error>

namespace mp {

namespace {

const char* title(FileDialog::Purpose p) {
    switch (p) {
    case FileDialog::Purpose::open:
        return "Open scene";
    case FileDialog::Purpose::save_as:
        return "Save scene as";
    case FileDialog::Purpose::export_csv:
        return "Export samples (CSV)";
    case FileDialog::Purpose::export_png:
        return "Export screenshot (PNG)";
    }
    return "";
}

const char* action(FileDialog::Purpose p) {
    switch (p) {
    case FileDialog::Purpose::open:
        return "Open";
    case FileDialog::Purpose::save_as:
        return "Save";
    default:
        return "Export";
    }
}

const char* extension(FileDialog::Purpose p) {
    switch (p) {
    case FileDialog::Purpose::export_csv:
        return ".csv";
    case FileDialog::Purpose::export_png:
        return ".png";
    default:
        return ".json";
    }
}

} // namespace

void FileDialog::open(Purpose purpose, const std::filesystem::path& initial) {
    m_purpose = purpose;
    m_path = initial.string();
    m_request_open = true;
    m_focus_input = true;
    m_listed_dir.clear();
}

void FileDialog::refresh_listing() {
    std::filesystem::path typed(m_path);
    std::filesystem::path dir = typed.has_parent_path() ? typed.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(typed, ec))
        ec.clear();
    else
        dir = typed;
    if (dir == m_listed_dir) return;
    m_listed_dir = dir;
    m_listing.clear();
    // Bounded: a huge directory must not stall a frame.
    for (auto it = std::filesystem::directory_iterator(dir, ec);
         !ec && it != std::filesystem::directory_iterator() && m_listing.size() < 200;
         it.increment(ec)) {
        if (it->path().extension() == extension(m_purpose)) m_listing.push_back(it->path());
    }
    std::sort(m_listing.begin(), m_listing.end());
}

std::optional<std::filesystem::path> FileDialog::draw(const RecentFiles& recent) {
    const char* id = title(m_purpose);
    if (m_request_open) {
        ImGui::OpenPopup(id);
        m_request_open = false;
        m_open = true;
    }
    if (!m_open) return std::nullopt;

    std::optional<std::filesystem::path> chosen;
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 38.0f, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(id, &m_open, ImGuiWindowFlags_NoSavedSettings)) {
        m_open = false;
        return std::nullopt;
    }
    // Without throwing: the working directory may have been deleted under the editor (issue 12).
    std::error_code cwd_error;
    const std::filesystem::path cwd = std::filesystem::current_path(cwd_error);
    ImGui::TextColored(theme::dim_text, "Path (relative paths are from %s)",
                       cwd_error ? "a working directory that no longer exists"
                                 : cwd.string().c_str());
    if (m_focus_input) {
        ImGui::SetKeyboardFocusHere();
        m_focus_input = false;
    }
    ImGui::SetNextItemWidth(-1.0f);
    const bool entered = ImGui::InputText("##path", &m_path, ImGuiInputTextFlags_EnterReturnsTrue);
    tooltip("Type a file path; Enter confirms");
    refresh_listing();

    std::error_code ec;
    const bool exists = !m_path.empty() && std::filesystem::exists(m_path, ec);
    if (m_purpose != Purpose::open && exists)
        ImGui::TextColored(theme::warning_text, "The file exists and will be replaced.");
    else if (m_purpose == Purpose::open && !m_path.empty() && !exists)
        ImGui::TextColored(theme::warning_text, "No such file.");
    else
        ImGui::TextUnformatted("");

    const float list_h = ImGui::GetTextLineHeightWithSpacing() * 7.0f;
    if (m_purpose == Purpose::open || m_purpose == Purpose::save_as) {
        ImGui::TextUnformatted("Recent files");
        ImGui::BeginChild("##recent", ImVec2(0, list_h), true);
        if (recent.entries().empty()) ImGui::TextColored(theme::dim_text, "(none yet)");
        for (const auto& r : recent.entries()) {
            const std::string s = r.string();
            if (ImGui::Selectable(s.c_str(), s == m_path, ImGuiSelectableFlags_AllowDoubleClick)) {
                m_path = s;
                if (ImGui::IsMouseDoubleClicked(0)) chosen = r;
            }
        }
        ImGui::EndChild();
    }
    ImGui::Text("%s files in %s", extension(m_purpose), m_listed_dir.string().c_str());
    ImGui::BeginChild("##listing", ImVec2(0, list_h), true);
    if (m_listing.empty()) ImGui::TextColored(theme::dim_text, "(none)");
    for (const auto& f : m_listing) {
        const std::string name = f.filename().string();
        if (ImGui::Selectable(name.c_str(), f.string() == m_path,
                              ImGuiSelectableFlags_AllowDoubleClick)) {
            m_path = f.string();
            if (ImGui::IsMouseDoubleClicked(0)) chosen = f;
        }
    }
    ImGui::EndChild();

    const bool can_confirm = !m_path.empty() && (m_purpose != Purpose::open || exists);
    ImGui::BeginDisabled(!can_confirm);
    const bool pressed = ImGui::Button(action(m_purpose), ImVec2(ImGui::GetFontSize() * 7, 0));
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(ImGui::GetFontSize() * 7, 0)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        m_open = false;
        ImGui::CloseCurrentPopup();
    }
    if ((pressed || entered) && can_confirm) chosen = std::filesystem::path(m_path);
    if (chosen) {
        m_open = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return chosen;
}

} // namespace mp
