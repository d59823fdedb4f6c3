#include "key_latch.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace mp::app {

namespace {

// Keys whose press was seen since the last frame, and those also released before it.
struct Tap {
    int key;
    int mods; // as they were when the key went down (a chord's Ctrl may be up by its release)
};
struct Pending {
    std::vector<Tap> pressed;
    std::vector<Tap> taps;
};
Pending g_pending;

} // namespace

void KeyLatch::install(GLFWwindow* window) {
    glfwSetKeyCallback(window, &KeyLatch::on_key);
}

void KeyLatch::on_key(GLFWwindow*, int key, int, int action, int mods) {
    if (key < 0 || key >= 512) return;
    if (action == GLFW_PRESS) {
        g_pending.pressed.push_back({key, mods});
    } else if (action == GLFW_RELEASE) {
        auto it = std::find_if(g_pending.pressed.begin(), g_pending.pressed.end(),
                               [key](const Tap& t) { return t.key == key; });
        if (it != g_pending.pressed.end()) {
            // Pressed and released before any frame saw it: a tap to replay.
            g_pending.taps.push_back(*it);
            g_pending.pressed.erase(it);
        }
    }
}

void KeyLatch::before_new_frame(GLFWwindow* window) {
    ImGuiIO& io = ImGui::GetIO();
    // Release what was held for the previous frame, unless the key is really down now.
    for (int key : m_held)
        if (glfwGetKey(window, key) != GLFW_PRESS) io.KeysDown[key] = false;
    m_held.clear();
    io.KeyCtrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                 glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    io.KeyShift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                  glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    io.KeyAlt = glfwGetKey(window, GLFW_KEY_LEFT_ALT) == GLFW_PRESS ||
                glfwGetKey(window, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS;
    // Keys that went down since the last frame and are still down: the backend shows them down;
    // they get the modifiers they were pressed with (Ctrl may be up already: a script, or a quick
    // hand, releases Ctrl before S).
    for (const auto& t : g_pending.pressed) {
        io.KeyCtrl = io.KeyCtrl || (t.mods & GLFW_MOD_CONTROL) != 0;
        io.KeyShift = io.KeyShift || (t.mods & GLFW_MOD_SHIFT) != 0;
        io.KeyAlt = io.KeyAlt || (t.mods & GLFW_MOD_ALT) != 0;
    }
    g_pending.pressed.clear();
    for (const auto& t : g_pending.taps) {
        io.KeysDown[t.key] = true;
        io.KeyCtrl = io.KeyCtrl || (t.mods & GLFW_MOD_CONTROL) != 0;
        io.KeyShift = io.KeyShift || (t.mods & GLFW_MOD_SHIFT) != 0;
        io.KeyAlt = io.KeyAlt || (t.mods & GLFW_MOD_ALT) != 0;
        m_held.push_back(t.key);
    }
    g_pending.taps.clear();
}

} // namespace mp::app
