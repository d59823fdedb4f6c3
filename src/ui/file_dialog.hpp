// File > Open / Save As / Export: a modal where the path is typed (no native dialogs in GLFW),
// with the recent-files list and the matching files of the typed directory to pick from.
#pragma once

#include "autosave.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mp {

class FileDialog {
public:
    enum class Purpose { open, save_as, export_csv, export_png, export_motion, import_svg };

    // Opens the modal on the next draw(), with `initial` in the path field. The directory listing
    // shows files with the purpose's extension; export_motion takes the extension of `initial`
    // (the chosen format's: .json, .html, .svg, .txt, .csv).
    void open(Purpose purpose, const std::filesystem::path& initial);
    bool is_open() const { return m_open; }
    Purpose purpose() const { return m_purpose; }

    // Draws the modal while it is open; returns the chosen path the frame the user confirms
    // (Enter, the action button, or a double-click in a list). Empty input is not accepted.
    std::optional<std::filesystem::path> draw(const RecentFiles& recent);

private:
    void refresh_listing();

    Purpose m_purpose = Purpose::open;
    std::string m_extension; // ".json", ...: what the listing shows
    bool m_open = false;
    bool m_request_open = false;
    bool m_focus_input = false;
    std::string m_path;
    std::filesystem::path m_listed_dir;
    std::vector<std::filesystem::path> m_listing;
};

} // namespace mp
