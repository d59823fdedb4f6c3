// Helpers for the GL tests: pixels of an OffscreenContext read back, compared with colours under
// stated thresholds (8-bit channels; GL converts a float colour c to round(255 c)).
#pragma once

#include <render/offscreen_osmesa.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace mp::test {

using Rgba8 = std::array<int, 4>;

inline Rgba8 to_rgba8(glm::vec4 c) {
    auto q = [](float v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return {q(c.r), q(c.g), q(c.b), q(c.a)};
}

inline std::string to_string(const Rgba8& c) {
    std::ostringstream s;
    s << "(" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ")";
    return s.str();
}

// Largest per-channel difference over r, g, b (alpha is 255 everywhere on an opaque canvas).
inline int color_distance(const Rgba8& a, const Rgba8& b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// An RGBA8 image, top row first, as OffscreenContext::read_rgba returns it.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;

    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
    Rgba8 at(int x, int y) const {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
    // The pixel whose square contains the continuous pixel position p (centres at +0.5).
    Rgba8 at(glm::dvec2 p) const {
        return at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
    }
    // Smallest color_distance to `c` among the pixels within `radius` (Chebyshev) of p.
    int nearest_distance(glm::dvec2 p, const Rgba8& c, int radius) const {
        const int cx = static_cast<int>(std::floor(p.x)), cy = static_cast<int>(std::floor(p.y));
        int best = 1000;
        for (int y = cy - radius; y <= cy + radius; ++y)
            for (int x = cx - radius; x <= cx + radius; ++x)
                if (contains(x, y)) best = std::min(best, color_distance(at(x, y), c));
        return best;
    }
};

inline Image read_image(const OffscreenContext& ctx) {
    return Image{ctx.width(), ctx.height(), ctx.read_rgba()};
}

inline std::unique_ptr<OffscreenContext> make_context(int width, int height) {
    auto ctx = OffscreenContext::create(width, height);
    if (!ctx) {
        ADD_FAILURE() << "OffscreenContext::create: " << ctx.error().message;
        return nullptr;
    }
    return std::move(ctx).value();
}

} // namespace mp::test
