#include "menu_bar.hpp"

#include <imgui.h>

namespace mp {

std::vector<EditorAction> draw_menu_bar(const MenuState& state, float* height) {
    std::vector<EditorAction> out;
    if (!ImGui::BeginMainMenuBar()) {
        *height = 0.0f;
        return out;
    }
    *height = ImGui::GetWindowSize().y;
    using A = EditorAction;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) out.push_back(A::new_scene);
        if (ImGui::MenuItem("Open...", "Ctrl+O")) out.push_back(A::open);
        ImGui::Separator();
        if (ImGui::MenuItem("Save", "Ctrl+S")) out.push_back(A::save);
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) out.push_back(A::save_as);
        ImGui::Separator();
        if (ImGui::MenuItem("Export samples CSV...")) out.push_back(A::export_csv);
        if (ImGui::MenuItem("Export screenshot PNG...")) out.push_back(A::export_png);
        if (ImGui::BeginMenu("Export motion")) {
            if (ImGui::MenuItem("Lottie JSON...")) out.push_back(A::export_lottie);
            if (ImGui::MenuItem("CSS motion path (HTML)...")) out.push_back(A::export_css);
            if (ImGui::MenuItem("SVG animateMotion...")) out.push_back(A::export_svg);
            if (ImGui::MenuItem("After Effects keyframes...")) out.push_back(A::export_ae_keys);
            if (ImGui::MenuItem("Frames CSV (frame, seconds, x, y)..."))
                out.push_back(A::export_frames_csv);
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Import SVG path...")) out.push_back(A::import_svg);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) out.push_back(A::quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        const std::string undo = state.can_undo ? "Undo " + state.undo_label : "Undo";
        const std::string redo = state.can_redo ? "Redo " + state.redo_label : "Redo";
        if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, state.can_undo)) out.push_back(A::undo);
        if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, state.can_redo))
            out.push_back(A::redo);
        ImGui::Separator();
        if (ImGui::MenuItem("Delete point", "Delete", false, state.has_selection))
            out.push_back(A::delete_point);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (state.style != nullptr) {
            ImGui::MenuItem("Grid", nullptr, &state.style->show_grid);
            ImGui::MenuItem("Control polygon", nullptr, &state.style->show_control_polygon);
            ImGui::MenuItem("Trace", nullptr, &state.style->show_trace);
            ImGui::MenuItem("Tangent handles", nullptr, &state.style->show_tangents);
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Moving object...")) out.push_back(A::show_object_window);
        if (ImGui::MenuItem("Reference image...")) out.push_back(A::show_reference_window);
        ImGui::Separator();
        if (ImGui::MenuItem("Reset view", "F")) out.push_back(A::reset_view);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Play")) {
        if (ImGui::MenuItem(state.playing ? "Pause" : "Play", "Space"))
            out.push_back(A::toggle_play);
        if (ImGui::MenuItem("Rewind", "Home")) out.push_back(A::rewind);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Keyboard shortcuts", "F1")) out.push_back(A::show_shortcuts);
        if (ImGui::MenuItem("About motionpath")) out.push_back(A::show_about);
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
    return out;
}

namespace {

// GLFW key codes of the keys ImGui 1.86 has no name for (see the header): ASCII for letters and
// digits, GLFW_KEY_F1 = 290.
constexpr int key_f1 = 290;

bool pressed(int key) {
    return ImGui::IsKeyPressed(key, false);
}
bool pressed_named(ImGuiKey key) {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false);
}

} // namespace

std::vector<EditorAction> shortcut_actions() {
    using A = EditorAction;
    std::vector<A> out;
    const ImGuiIO& io = ImGui::GetIO();
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    if (ctrl) {
        if (pressed('N')) out.push_back(A::new_scene);
        if (pressed('O')) out.push_back(A::open);
        if (pressed('S')) out.push_back(shift ? A::save_as : A::save);
        if (pressed('Q')) out.push_back(A::quit);
        if (pressed_named(ImGuiKey_Z)) out.push_back(shift ? A::redo : A::undo);
        if (pressed_named(ImGuiKey_Y)) out.push_back(A::redo);
        return out;
    }
    if (pressed_named(ImGuiKey_Delete) || pressed_named(ImGuiKey_Backspace))
        out.push_back(A::delete_point);
    if (pressed_named(ImGuiKey_Home)) out.push_back(A::rewind);
    if (pressed('F')) out.push_back(A::reset_view);
    if (pressed('1')) out.push_back(A::kind_linear);
    if (pressed('2')) out.push_back(A::kind_catmull_rom);
    if (pressed('3')) out.push_back(A::kind_bezier);
    if (pressed('4')) out.push_back(A::kind_hermite);
    if (pressed(key_f1)) out.push_back(A::show_shortcuts);
    return out;
}

const std::vector<std::pair<const char*, const char*>>& shortcut_table() {
    static const std::vector<std::pair<const char*, const char*>> table = {
        {"Click empty canvas", "Add a point at the end of the curve"},
        {"Click the curve", "Insert a point there (Ctrl+click always appends)"},
        {"Drag a point", "Move it (Bezier: anchors carry their handles; Alt: alone)"},
        {"Hermite: drag from a point", "Draw its tangent; drag the arrow's tip to change it"},
        {"Hermite: Shift+drag", "Move the point instead of its tangent"},
        {"Bezier: click-drag", "Place a smooth anchor with mirrored handles"},
        {"Right-click a point", "Delete it"},
        {"Right-click a tangent's tip", "Reset that tangent to the default (Auto)"},
        {"V", "Handle type of the selected point (1 Free ... 5 Vector)"},
        {"Alt+drag a point or handle", "Break the pair: the point becomes Free"},
        {"Delete / Backspace", "Delete the selected point (or the selected key)"},
        {"K", "Add a key at the ball's place and frame"},
        {", and .", "One frame back / forward (pauses playback)"},
        {"J / Shift+O", "Frame dots on / off; onion skin on / off"},
        {"Drag a timeline marker", "Retime that key (between its neighbours)"},
        {"Drag a key's diamond", "Move its place along the path (snaps to points)"},
        {"I / O, Alt+X", "Playback range in / out at this frame; clear it"},
        {"Middle drag, Space+drag", "Pan the view"},
        {"Mouse wheel", "Zoom at the cursor"},
        {"F", "Reset the view to fit the curve"},
        {"Drag a handle on a graph", "Edit that timing parameter or key (one undo step)"},
        {"Wheel, middle drag on a graph", "Zoom, pan the graphs in time (F there: fit)"},
        {"1 / 2 / 3 / 4", "Linear / Catmull-Rom / Bezier / Hermite"},
        {"Space", "Play / pause"},
        {"Home", "Rewind"},
        {"Escape", "Cancel the drag in progress"},
        {"Ctrl+Z, Ctrl+Shift+Z", "Undo, redo (Ctrl+Y also redoes)"},
        {"Ctrl+N, Ctrl+O", "New scene, open a scene"},
        {"Ctrl+S, Ctrl+Shift+S", "Save, save as"},
        {"Ctrl+Q", "Quit"},
    };
    return table;
}

} // namespace mp
