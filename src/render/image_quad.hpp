// Draws RGBA pixels as one textured quad with an opacity: the reference image under the path and
// the sprite of the moving object (shaders/image.*). Keeps one texture, uploaded again only when
// the pixels given change (another buffer, size or revision).
// GL state it changes (the canvas draws' of gl_state.hpp, as the painter's, and the active
// texture, unit 0's binding, the unpack alignment) is restored afterwards.
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace mp {

// A view of pixels the caller owns: 8-bit RGBA, straight alpha, rows from the top down.
struct ImagePixels {
    const std::uint8_t* rgba = nullptr;
    int width = 0, height = 0;
    // Bump when the pixels behind the same pointer change, so the texture is uploaded again.
    std::uint64_t revision = 0;
    bool empty() const { return rgba == nullptr || width <= 0 || height <= 0; }
};

class ImageQuad {
public:
    // Precondition: load_gl() succeeded for the current context. nullptr (with the log in
    // `error`) when the shaders do not compile.
    static std::unique_ptr<ImageQuad> create(std::string* error = nullptr);
    ~ImageQuad();
    ImageQuad(const ImageQuad&) = delete;
    ImageQuad& operator=(const ImageQuad&) = delete;

    // Draws `pixels` with its corners at `corners` (canvas pixels: top-left, top-right,
    // bottom-left, bottom-right of the image) into the viewport rectangle at `viewport_origin` of
    // `size` pixels, blended "over" with alpha * opacity. Linear filtering. Empty pixels: nothing.
    void draw(const ImagePixels& pixels, const std::array<glm::vec2, 4>& corners, float opacity,
              glm::ivec2 viewport_origin, glm::ivec2 size);

private:
    ImageQuad() = default;
    struct Gl;
    std::unique_ptr<Gl> m_gl;
};

} // namespace mp
