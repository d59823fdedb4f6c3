// The one set of drawing primitives every GL picture of motionpath is made of: thick
// anti-aliased polylines and segments, round discs and rings, and axis-aligned rectangles, all
// in canvas pixels (origin top-left, y down, pixel centres at +0.5). Primitives are recorded on
// the CPU in call order, then flush() uploads them in one buffer and draws them in that order
// with the shaders of shaders/ (line, disc, rect). Used by CanvasRenderer and PlotRenderer.
//
// Every primitive is one quad: four vertices carrying the same attributes, the shaders telling
// the corners apart by the low bits of gl_VertexID, drawn with a shared index pattern. Plain
// indexed triangles rather than instances: on llvmpipe they measured about 10% cheaper per quad
// (10 000 quads: 16.8 vs 18.5 ms of CPU), where the cost is almost all per primitive, so callers
// should keep quads few (CanvasRenderer merges sub-pixel vertices for this reason).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mp {

struct Disc {
    glm::vec2 center{0.0f};
    float radius = 4.0f;        // pixels, outer edge
    float ring_width = 0.0f;    // 0: filled; > 0: a ring of this width inside the radius
    float outline_width = 0.0f; // band of `outline` colour inside the outer edge; 0: none
    glm::vec4 fill{1.0f};
    glm::vec4 outline{0.0f, 0.0f, 0.0f, 1.0f};
};

class Painter {
public:
    // Precondition: load_gl() succeeded for the current context. Compiles the shaders; on failure
    // returns nullptr with the log (naming the shader) in `error`.
    static std::unique_ptr<Painter> create(std::string* error = nullptr);
    ~Painter();
    Painter(const Painter&) = delete;
    Painter& operator=(const Painter&) = delete;

    // ---- Recording (CPU only; cost O(primitives)) -------------------------------------------
    // Forgets everything recorded since the last flush.
    void clear();
    // A connected line through `points` (>= 2 points; fewer records nothing). Joints and ends
    // are round. Widths are in pixels, clamped to >= 0.5.
    void polyline(std::span<const glm::vec2> points, float width, glm::vec4 color);
    // Independent segments: points[0]-points[1], points[2]-points[3], ... (an odd last is ignored).
    void segments(std::span<const glm::vec2> endpoints, float width, glm::vec4 color);
    void segment(glm::vec2 p0, glm::vec2 p1, float width, glm::vec4 color);
    void disc(const Disc& disc);
    // Rectangle [lo, hi] (any corner order), not anti-aliased: meant for pixel-aligned edges.
    void rect(glm::vec2 lo, glm::vec2 hi, glm::vec4 color);

    // ---- Drawing ------------------------------------------------------------------------------
    // Draws everything recorded into the framebuffer rectangle with lower-left corner
    // `viewport_origin` (GL window coordinates) and size `size` (pixels), first clearing that
    // rectangle to `background` when given, then forgets the recording. Changes and restores:
    // program, VAO, array buffer, blend (enable, function, equation), viewport, scissor (enable,
    // box), depth/stencil test and face culling enables, polygon mode, clear colour.
    void flush(glm::ivec2 viewport_origin, glm::ivec2 size, const glm::vec4* background = nullptr);

    // Number of quads recorded and not yet flushed (tests and budgets).
    std::size_t pending_quads() const;

private:
    Painter() = default;
    enum class Kind { lines, discs, rects };
    struct Command {
        Kind kind;
        std::size_t first_float; // offset into m_data, in floats
        int quads;
        float width;
        glm::vec4 color;
    };
    Command& command_for(Kind kind, float width, glm::vec4 color);

    std::vector<float> m_data;
    std::vector<Command> m_commands;
    struct Gl;
    std::unique_ptr<Gl> m_gl;
};

} // namespace mp
