// File > Open / Save As / Export, and the image pickers of View > Reference image and Moving
// object: a modal where the path is typed (no native dialogs in GLFW), with the recent-files list
// and the typed directory's folders and matching files to pick from. A click on a folder (or on
// "..") goes into it, keeping the file name when the dialog names a file to write; a click on a
// file puts it in the path field, a double-click chooses it.
#pragma once

#include "autosave.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mp {

// The folders of `dir` (not those whose name starts with '.') and its files whose extension is
// one of `extensions` (compared without regard to case: ".png" matches "x.PNG"), each sorted by
// name; at most `limit` entries in all, so that a huge directory does not stall a frame
// (`truncated` says some were left out). An unreadable or missing directory lists nothing.
struct DirectoryListing {
    std::vector<std::filesystem::path> folders;
    std::vector<std::filesystem::path> files;
    bool truncated = false;
};
DirectoryListing list_directory(const std::filesystem::path& dir,
                                std::span<const std::string_view> extensions,
                                std::size_t limit = 200);

class FileDialog {
public:
    enum class Purpose {
        open,
        save_as,
        export_csv,
        export_png,
        export_motion,
        import_svg,
        reference_image, // a PNG or JPEG that must exist, like open
        sprite_image,
    };

    // Opens the modal on the next draw(), with `initial` in the path field (a folder is listed,
    // to pick a file in or type its name after). The directory listing
    // shows files with the purpose's extension; export_motion takes the extension of `initial`
    // (the chosen format's: .json, .html, .svg, .txt, .csv), the image pickers .png, .jpg and
    // .jpeg.
    void open(Purpose purpose, const std::filesystem::path& initial);
    bool is_open() const { return m_open; }
    Purpose purpose() const { return m_purpose; }

    // Draws the modal while it is open; returns the chosen path the frame the user confirms
    // (Enter, the action button, or a double-click in a list). Empty input is not accepted.
    std::optional<std::filesystem::path> draw(const RecentFiles& recent);

private:
    void refresh_listing(bool path_is_folder); // the typed folder, or the typed file's

    Purpose m_purpose = Purpose::open;
    std::vector<std::string> m_extensions; // {".json"}, ...: what the listing shows
    bool m_open = false;
    bool m_request_open = false;
    bool m_focus_input = false;
    std::string m_path;
    std::filesystem::path m_listed_dir;
    DirectoryListing m_listing;
};

} // namespace mp
