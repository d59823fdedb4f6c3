// The main menu bar (File, Edit, View, Help) and the keyboard shortcuts, both producing the same
// EditorAction values, so a menu item and its shortcut cannot drift apart.
#pragma once

#include "view/canvas_style.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mp {

enum class EditorAction {
    new_scene,
    open,
    save,
    save_as,
    export_csv,
    export_png,
    export_lottie, // the motion for other tools (src/export, docs/export.md)
    export_css,
    export_svg,
    export_ae_keys,
    export_frames_csv,
    import_svg,
    quit,
    undo,
    redo,
    delete_point,
    reset_view,
    show_object_window,    // View > Moving object...
    show_reference_window, // View > Reference image...
    toggle_play,
    rewind,
    kind_linear,
    kind_catmull_rom,
    kind_bezier,
    kind_hermite,
    show_shortcuts,
    show_about,
};

// What the menus need to know to show state (enabled items, check marks).
struct MenuState {
    bool can_undo = false;
    bool can_redo = false;
    std::string undo_label; // "Move point 3"
    std::string redo_label;
    bool has_selection = false;
    bool playing = false;
    CanvasStyle* style = nullptr; // View toggles write into it
};

// Draws the menu bar; returns the actions chosen this frame. Also returns the bar's height.
std::vector<EditorAction> draw_menu_bar(const MenuState& state, float* height);

// The actions whose shortcut keys went down this frame. Only call when no text field has the
// keyboard (io.WantTextInput false). Space is not here: it is play/pause on release unless it
// was used to pan (the editor decides).
//
// Key indices: ImGui 1.86 names only a few keys (ImGuiKey_*, mapped through io.KeyMap); for the
// letters and digits it has no names, and its GLFW backend indexes io.KeysDown by GLFW key code,
// which for letters and digits is their ASCII code ('N' == GLFW_KEY_N). Tests fill the same.
std::vector<EditorAction> shortcut_actions();

// The shortcut list shown by Help > Keyboard shortcuts: (keys, what they do).
const std::vector<std::pair<const char*, const char*>>& shortcut_table();

} // namespace mp
