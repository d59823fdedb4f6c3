// A headless GL 3.3 core context on Mesa's OSMesa (llvmpipe): no display needed. Used by the CLI's
// render command and the GL tests.
#pragma once

#include "core/expected.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace mp {

// Sharing a thread with a window's context (measured with GLFW 3.3 + Mesa 22.3 GLX under Xvfb):
// both work in one process and either order, but creating, making current or destroying an
// OffscreenContext replaces the thread's current context behind GLX's back. To draw in the window
// again call glfwMakeContextCurrent(nullptr) first, then glfwMakeContextCurrent(window) and
// load_gl(glfwGetProcAddress): without the release, GLX takes the rebind for a no-op and GL
// calls go nowhere. Or keep the OffscreenContext on its own thread (contexts are per thread).
class OffscreenContext {
public:
    // Creates a core-profile context of size width x height (1..max_size), makes it current and
    // loads GL through load_gl(). Errors say what failed (size out of range, no core profile,
    // out of memory). The context has no depth or stencil buffer (the renderer needs neither).
    static constexpr int max_size = 8192;
    static Expected<std::unique_ptr<OffscreenContext>> create(int width, int height);
    ~OffscreenContext();

    int width() const;
    int height() const;
    // Makes this context current on the calling thread again (after another context was made
    // current) and reloads GL entry points. False when OSMesa refuses.
    bool make_current();
    // RGBA8 pixels, top row first (flipped from GL's bottom-up order), after glFinish().
    // Cost: one glFinish plus one copy of width * height * 4 bytes.
    std::vector<std::uint8_t> read_rgba() const;
    // The same into `out` (resized to width * height * 4), reusing its storage frame to frame.
    void read_rgba(std::vector<std::uint8_t>& out) const;

private:
    OffscreenContext() = default;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mp
