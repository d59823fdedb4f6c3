#include "key_latch.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace mp::app {

namespace {

// Keys whose press was seen since the last frame, and those also released before it.
using Tap = KeyLatch::KeyPress;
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
    // Release what was held for the previous frame. A key must be up for one frame between two
    // presses, or ImGui sees one long press: a key pressed again since (tapped again, or down
    // again now) is released all the same and its new press waits for the next frame.
    const std::vector<int> released = std::move(m_held);
    m_held.clear();
    for (int key : released)
        io.KeysDown[key] = false;
    const auto was_released = [&released](int key) {
        return std::find(released.begin(), released.end(), key) != released.end();
    };
    io.KeyCtrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                 glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    io.KeyShift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                  glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    io.KeyAlt = glfwGetKey(window, GLFW_KEY_LEFT_ALT) == GLFW_PRESS ||
                glfwGetKey(window, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS;
    const auto add_mods = [&io](int mods) {
        io.KeyCtrl = io.KeyCtrl || (mods & GLFW_MOD_CONTROL) != 0;
        io.KeyShift = io.KeyShift || (mods & GLFW_MOD_SHIFT) != 0;
        io.KeyAlt = io.KeyAlt || (mods & GLFW_MOD_ALT) != 0;
    };
    std::vector<Tap> later;
    // Presses that had to wait a frame: down now, either still held (the backend releases it
    // when the key comes up) or, when it is up already, as a tap held for this one frame.
    for (const Tap& t : m_deferred) {
        io.KeysDown[t.key] = true;
        add_mods(t.mods);
        if (glfwGetKey(window, t.key) != GLFW_PRESS) m_held.push_back(t.key);
    }
    const auto down_this_frame = [this](int key) {
        return std::find_if(m_deferred.begin(), m_deferred.end(),
                            [key](const Tap& t) { return t.key == key; }) != m_deferred.end() ||
               std::find(m_held.begin(), m_held.end(), key) != m_held.end();
    };
    // Keys that went down since the last frame and are still down: the backend shows them down;
    // they get the modifiers they were pressed with (Ctrl may be up already: a script, or a quick
    // hand, releases Ctrl before S).
    for (const Tap& t : g_pending.pressed) {
        if (was_released(t.key)) {
            io.KeysDown[t.key] = false; // up for this frame, down from the next
            later.push_back(t);
            continue;
        }
        add_mods(t.mods);
    }
    g_pending.pressed.clear();
    // Taps: held down for exactly one frame; a key's second tap (or one right after its last
    // frame down) waits for the next frame, so every tap is one press.
    for (const Tap& t : g_pending.taps) {
        if (was_released(t.key) || down_this_frame(t.key)) {
            later.push_back(t);
            continue;
        }
        io.KeysDown[t.key] = true;
        add_mods(t.mods);
        m_held.push_back(t.key);
    }
    g_pending.taps.clear();
    m_deferred = std::move(later);
}

} // namespace mp::app
