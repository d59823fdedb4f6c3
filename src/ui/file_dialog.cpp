#include "file_dialog.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <optional>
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
    case FileDialog::Purpose::export_motion:
        return "Export motion";
    case FileDialog::Purpose::import_svg:
        return "Import SVG path";
    case FileDialog::Purpose::reference_image:
        return "Choose the reference image";
    case FileDialog::Purpose::sprite_image:
        return "Choose the sprite";
    }
    return "";
}

const char* action(FileDialog::Purpose p) {
    switch (p) {
    case FileDialog::Purpose::open:
        return "Open";
    case FileDialog::Purpose::save_as:
        return "Save";
    case FileDialog::Purpose::import_svg:
        return "Import";
    case FileDialog::Purpose::reference_image:
    case FileDialog::Purpose::sprite_image:
        return "Choose";
    default:
        return "Export";
    }
}

std::vector<std::string> extensions(FileDialog::Purpose p) {
    switch (p) {
    case FileDialog::Purpose::export_csv:
        return {".csv"};
    case FileDialog::Purpose::export_png:
        return {".png"};
    case FileDialog::Purpose::import_svg:
        return {".svg"};
    case FileDialog::Purpose::reference_image:
    case FileDialog::Purpose::sprite_image:
        return {".png", ".jpg", ".jpeg"};
    default:
        return {".json"};
    }
}

// The purposes that pick a file which is there already (the others name one to write).
bool picks_existing(FileDialog::Purpose p) {
    return p == FileDialog::Purpose::open || p == FileDialog::Purpose::import_svg ||
           p == FileDialog::Purpose::reference_image || p == FileDialog::Purpose::sprite_image;
}

std::string lowercase(std::string text) {
    for (char& c : text)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return text;
}

// A directory as the path field shows it: with one separator at the end, so that the listing
// is of the directory itself and a file name can be typed after it.
std::string directory_text(const std::filesystem::path& dir) {
    std::string text = dir.string();
    if (text.empty() || text.back() != std::filesystem::path::preferred_separator)
        text += std::filesystem::path::preferred_separator;
    return text;
}

// The directory above `dir`, or nothing at the root.
std::optional<std::filesystem::path> parent_directory(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::path here = std::filesystem::absolute(dir, ec).lexically_normal();
    if (ec) return std::nullopt;
    if (!here.has_filename()) here = here.parent_path(); // "a/b/" names b
    const std::filesystem::path up = here.parent_path();
    if (up.empty() || up == here) return std::nullopt;
    return up;
}

} // namespace

void FileDialog::open(Purpose purpose, const std::filesystem::path& initial) {
    m_purpose = purpose;
    m_extensions = purpose == Purpose::export_motion && initial.has_extension()
                       ? std::vector<std::string>{initial.extension().string()}
                       : extensions(purpose);
    // A folder is shown with its separator, so that it is the folder that is listed.
    std::error_code ec;
    m_path =
        std::filesystem::is_directory(initial, ec) ? directory_text(initial) : initial.string();
    m_request_open = true;
    m_focus_input = true;
    m_listed_dir.clear();
}

DirectoryListing list_directory(const std::filesystem::path& dir,
                                std::span<const std::string_view> extensions, std::size_t limit) {
    DirectoryListing listing;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(dir, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const std::filesystem::path& p = it->path();
        const std::string name = p.filename().string();
        std::error_code type_error;
        const bool folder = it->is_directory(type_error);
        const std::string ext = lowercase(p.extension().string());
        const bool wanted =
            folder ? !name.empty() && name.front() != '.'
                   : std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
        if (!wanted) continue;
        if (listing.folders.size() + listing.files.size() == limit) {
            listing.truncated = true;
            break;
        }
        (folder ? listing.folders : listing.files).push_back(p);
    }
    std::sort(listing.folders.begin(), listing.folders.end());
    std::sort(listing.files.begin(), listing.files.end());
    return listing;
}

void FileDialog::refresh_listing(bool path_is_folder) {
    const std::filesystem::path typed(m_path);
    const std::filesystem::path dir = path_is_folder            ? typed
                                      : typed.has_parent_path() ? typed.parent_path()
                                                                : std::filesystem::path(".");
    if (dir == m_listed_dir) return;
    m_listed_dir = dir;
    const std::vector<std::string_view> wanted(m_extensions.begin(), m_extensions.end());
    m_listing = list_directory(dir, wanted);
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
    // A working directory deleted under us is an error code here, not an exception.
    std::error_code cwd_error;
    const std::filesystem::path cwd = std::filesystem::current_path(cwd_error);
    const std::string from = cwd_error ? "(the working directory is gone)" : cwd.string();
    ImGui::TextColored(theme::dim_text, "Path (relative paths are from %s)", from.c_str());
    if (m_focus_input) {
        ImGui::SetKeyboardFocusHere();
        m_focus_input = false;
    }
    ImGui::SetNextItemWidth(-1.0f);
    const bool entered = ImGui::InputText("##path", &m_path, ImGuiInputTextFlags_EnterReturnsTrue);
    tooltip("Type a file path; Enter confirms");
    // One look at the typed path a frame, for the listing, the hint and the button.
    std::error_code ec;
    const std::filesystem::file_status status =
        m_path.empty() ? std::filesystem::file_status{} : std::filesystem::status(m_path, ec);
    const bool is_dir = std::filesystem::is_directory(status);
    const bool exists = std::filesystem::exists(status) && !is_dir;
    refresh_listing(is_dir);
    const bool must_exist = picks_existing(m_purpose);
    if (is_dir)
        ImGui::TextColored(theme::dim_text, "A folder: pick a file below, or type its name.");
    else if (!must_exist && exists)
        ImGui::TextColored(theme::warning_text, "The file exists and will be replaced.");
    else if (must_exist && !m_path.empty() && !exists)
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
    std::string kinds;
    for (const std::string& e : m_extensions)
        kinds += (kinds.empty() ? "" : ", ") + e;
    ImGui::Text("Folders and %s files in %s", kinds.c_str(), m_listed_dir.string().c_str());
    ImGui::BeginChild("##listing", ImVec2(0, list_h), true);
    // A folder (or "..") is entered at once: the listing follows the path field.
    std::optional<std::filesystem::path> enter;
    if (const auto up = parent_directory(m_listed_dir)) {
        if (ImGui::Selectable("../")) enter = *up;
    }
    for (const auto& d : m_listing.folders) {
        const std::string name = d.filename().string() + "/";
        if (ImGui::Selectable(name.c_str())) enter = d;
    }
    for (const auto& f : m_listing.files) {
        const std::string name = f.filename().string();
        if (ImGui::Selectable(name.c_str(), f.string() == m_path,
                              ImGuiSelectableFlags_AllowDoubleClick)) {
            m_path = f.string();
            if (ImGui::IsMouseDoubleClicked(0)) chosen = f;
        }
    }
    if (m_listing.folders.empty() && m_listing.files.empty())
        ImGui::TextColored(theme::dim_text, "(none)");
    if (m_listing.truncated) ImGui::TextColored(theme::dim_text, "(more not shown)");
    ImGui::EndChild();
    if (enter) {
        // A name being saved to keeps its file name in the new folder; a file to pick is picked
        // from the listing there.
        const std::filesystem::path typed(m_path);
        const bool keep_name = !must_exist && !is_dir && typed.has_filename();
        m_path = keep_name ? (*enter / typed.filename()).string() : directory_text(*enter);
    }

    const bool can_confirm = !m_path.empty() && !is_dir && (!must_exist || exists);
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
