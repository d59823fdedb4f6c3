// Keeps short key taps visible to ImGui 1.86.
//
// Its GLFW backend writes io.KeysDown[] (and io.KeyCtrl/Shift/Alt) straight from the key callback,
// so a key pressed and released within one event poll (a quick tap, a Ctrl+S chord sent by a
// script, a frame that waits in glfwWaitEventsTimeout) is never down during a frame and the
// shortcut is lost. (1.87's input queue fixes this; Debian 12 ships 1.86.) The latch records key
// presses from a key callback chained before the backend's: a tapped key is held down for exactly
// one frame, and a key's first frame gets the modifiers it was pressed with (a script, or a quick
// hand, may release Ctrl before S, so Ctrl+S would otherwise arrive as a plain S). Every press is
// one press: a key is up for at least one frame between two (two taps inside one poll, or a tap
// right after the key's latched frame, would otherwise reach ImGui as one long press).
#pragma once

#include <vector>

struct GLFWwindow;

namespace mp::app {

class KeyLatch {
public:
    struct KeyPress {
        int key;
        int mods; // as they were when the key went down (a chord's Ctrl may be up by its release)
    };

    // Installs the key callback. Call BEFORE ImGui_ImplGlfw_InitForOpenGL(window, true), which
    // chains to it. One latch per process (GLFW callbacks carry no user data we can spare).
    void install(GLFWwindow* window);
    // Call after ImGui_ImplGlfw_NewFrame() and before ImGui::NewFrame(): keys tapped since the
    // last frame are held down this frame; keys held for the previous frame are released.
    void before_new_frame(GLFWwindow* window);

private:
    static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    std::vector<int> m_held; // keys held down by the latch during the current frame
    // Presses that arrived while their key was (or had just been) down: shown next frame.
    std::vector<KeyPress> m_deferred;
};

} // namespace mp::app
