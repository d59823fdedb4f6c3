// Headless ImGui for the UI tests: a context with a synthetic display, a font atlas built without
// a renderer, and input helpers that set io.MousePos / io.MouseDown / io.KeysDown frame by frame,
// the way ImGui 1.86's GLFW backend does (KeyMap in GLFW key codes, letters as ASCII).
#pragma once

#include "ui/editor.hpp"

#include <imgui.h>

#include <glm/vec2.hpp>

#include <filesystem>
#include <string>

namespace mp::test {

// GLFW key codes the harness maps (the editor reads letters and digits by ASCII, as GLFW's are).
inline constexpr int key_space = 32;
inline constexpr int key_escape = 256;
inline constexpr int key_backspace = 259;
inline constexpr int key_delete = 261;
inline constexpr int key_home = 268;
inline constexpr int key_left_ctrl = 341;
inline constexpr int key_left_shift = 340;

class ImGuiHarness {
public:
    explicit ImGuiHarness(glm::vec2 display = {1440.0f, 900.0f});
    ~ImGuiHarness();
    ImGuiHarness(const ImGuiHarness&) = delete;
    ImGuiHarness& operator=(const ImGuiHarness&) = delete;

    // One frame of `editor` at the harness clock, which then advances by 1/60 s.
    void frame(Editor& editor);
    // `n` frames with the input as it is.
    void frames(Editor& editor, int n);
    double now() const { return m_now; }
    void advance(double seconds) { m_now += seconds; }

    // Input, in logical window pixels; each takes effect from the next frame.
    void move(glm::dvec2 window_px);
    void button(int button, bool down);
    void key(int key, bool down);
    void modifiers(bool ctrl, bool shift, bool alt = false);

    // Gestures made of frames: move there, press, (move), release.
    void click(Editor& editor, glm::dvec2 at, int button = 0);
    void drag(Editor& editor, glm::dvec2 from, glm::dvec2 to, int steps = 8);
    // Presses and releases a key over two frames (with modifiers held).
    void tap(Editor& editor, int key, bool ctrl = false, bool shift = false);

private:
    ImGuiContext* m_context = nullptr;
    double m_now = 100.0;
};

// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const char* name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

// Editor options for tests: no scene, autosave and recent files in `state`.
EditorOptions test_options(const std::filesystem::path& state, std::filesystem::path scene = {});

// Writes `text` to `path` (test fixtures).
void write_text(const std::filesystem::path& path, const std::string& text);

} // namespace mp::test
