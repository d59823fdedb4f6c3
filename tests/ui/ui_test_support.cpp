#include "ui_test_support.hpp"

#include <cstdlib>
#include <fstream>
#include <random>
#include <system_error>

namespace mp::test {

ImGuiHarness::ImGuiHarness(glm::vec2 display) {
    IMGUI_CHECKVERSION();
    m_context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(display.x, display.y);
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;
    // The atlas is built on the CPU; no renderer ever uploads it.
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.KeyMap[ImGuiKey_Tab] = 258;
    io.KeyMap[ImGuiKey_LeftArrow] = 263;
    io.KeyMap[ImGuiKey_RightArrow] = 262;
    io.KeyMap[ImGuiKey_UpArrow] = 265;
    io.KeyMap[ImGuiKey_DownArrow] = 264;
    io.KeyMap[ImGuiKey_Home] = key_home;
    io.KeyMap[ImGuiKey_End] = 269;
    io.KeyMap[ImGuiKey_Delete] = key_delete;
    io.KeyMap[ImGuiKey_Backspace] = key_backspace;
    io.KeyMap[ImGuiKey_Space] = key_space;
    io.KeyMap[ImGuiKey_Enter] = 257;
    io.KeyMap[ImGuiKey_Escape] = key_escape;
    io.KeyMap[ImGuiKey_A] = 'A';
    io.KeyMap[ImGuiKey_C] = 'C';
    io.KeyMap[ImGuiKey_V] = 'V';
    io.KeyMap[ImGuiKey_X] = 'X';
    io.KeyMap[ImGuiKey_Y] = 'Y';
    io.KeyMap[ImGuiKey_Z] = 'Z';
    io.MousePos = ImVec2(-1.0f, -1.0f);
}

ImGuiHarness::~ImGuiHarness() {
    ImGui::DestroyContext(m_context);
}

void ImGuiHarness::frame(Editor& editor) {
    ImGui::NewFrame();
    editor.frame(m_now);
    ImGui::Render();
    m_now += 1.0 / 60.0;
}

void ImGuiHarness::frames(Editor& editor, int n) {
    for (int i = 0; i < n; ++i)
        frame(editor);
}

void ImGuiHarness::move(glm::dvec2 p) {
    ImGui::GetIO().MousePos = ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

void ImGuiHarness::button(int b, bool down) {
    ImGui::GetIO().MouseDown[b] = down;
}

void ImGuiHarness::key(int k, bool down) {
    ImGui::GetIO().KeysDown[k] = down;
}

void ImGuiHarness::modifiers(bool ctrl, bool shift, bool alt) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeyAlt = alt;
    io.KeysDown[key_left_ctrl] = ctrl;
    io.KeysDown[key_left_shift] = shift;
}

void ImGuiHarness::click(Editor& editor, glm::dvec2 at, int b) {
    move(at);
    frame(editor);
    button(b, true);
    frame(editor);
    button(b, false);
    frame(editor);
}

void ImGuiHarness::drag(Editor& editor, glm::dvec2 from, glm::dvec2 to, int steps) {
    move(from);
    frame(editor);
    button(0, true);
    frame(editor);
    for (int i = 1; i <= steps; ++i) {
        move(from + (to - from) * (static_cast<double>(i) / steps));
        frame(editor);
    }
    button(0, false);
    frame(editor);
}

void ImGuiHarness::tap(Editor& editor, int k, bool ctrl, bool shift) {
    modifiers(ctrl, shift);
    key(k, true);
    frame(editor);
    key(k, false);
    frame(editor);
    modifiers(false, false);
    frame(editor);
}

TempDir::TempDir() {
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const auto p =
            std::filesystem::temp_directory_path() / ("motionpath-ui-test-" + std::to_string(rd()));
        std::error_code ec;
        if (std::filesystem::create_directory(p, ec)) {
            m_path = p;
            return;
        }
    }
    std::abort();
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
}

EditorOptions test_options(const std::filesystem::path& state, std::filesystem::path scene) {
    EditorOptions o;
    o.scene_path = std::move(scene);
    o.scene_given = !o.scene_path.empty();
    o.state_dir = state;
    return o;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

} // namespace mp::test
