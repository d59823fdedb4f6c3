// A tiny 5x7 pixel font for plot labels drawn with the Painter (the CLI's --plot has no ImGui to
// draw text). Covers digits, lowercase a-z, space and . - + ( ) / = : %; any other character is
// drawn as a hollow box so a missing glyph is visible rather than silently dropped.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace mp {

class Painter;

inline constexpr int glyph_width = 5;  // pixels, before scaling
inline constexpr int glyph_height = 7; // pixels, before scaling
inline constexpr int glyph_advance = 6;

// Row bits of a glyph, top row first; bit 4 is the leftmost column.
using GlyphRows = std::array<std::uint8_t, glyph_height>;
GlyphRows glyph(char c);
bool has_glyph(char c);

// Width in pixels of `text` at integer `scale` (>= 1).
int text_width(std::string_view text, int scale);

// Records `text` with its top-left corner at `top_left` (canvas pixels), each font pixel a
// scale x scale square. Cost: one rectangle per lit font pixel.
void draw_text(Painter& painter, glm::vec2 top_left, std::string_view text, int scale,
               glm::vec4 color);

} // namespace mp
