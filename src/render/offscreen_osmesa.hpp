// A headless GL 3.3 core context on Mesa's OSMesa (llvmpipe): no display needed. Used by the CLI's
// render command and the GL tests.
#pragma once

#include "core/expected.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace mp {

class OffscreenContext {
public:
    // Creates a core-profile context of size width x height (1..8192), makes it current and loads
    // GL through load_gl(). Errors say what failed (no core profile, out of memory).
    static Expected<std::unique_ptr<OffscreenContext>> create(int width, int height);
    ~OffscreenContext();

    int width() const;
    int height() const;
    // RGBA8 pixels, top row first (flipped from GL's bottom-up order), after glFinish().
    std::vector<std::uint8_t> read_rgba() const;

private:
    OffscreenContext() = default;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mp
