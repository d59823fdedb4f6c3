// The handle type of a Bezier anchor or a Hermite point, as in Blender: it says what an edit does
// to the point's handles (Bezier) or its in and out tangents (Hermite). The shape is always the
// stored geometry; a type only decides how that geometry follows later edits.
#pragma once

#include <optional>
#include <string_view>

namespace mp {

enum class HandleType {
    free,      // the two sides are independent (a corner when they disagree)
    aligned,   // the two sides stay collinear and opposite (G1); Bezier: each keeps its own length,
               // Hermite: a drag keeps the ratio of the two (set_hermite_tangent)
    mirrored,  // the two sides are mirror images: same direction and length (C1)
    automatic, // computed from the neighbours: smooth (C1), recomputed when a neighbour moves
    vector,    // each side points at its neighbour (a third of the way for Bezier handles)
};

// "free", "aligned", "mirrored", "auto", "vector" (the scene file's spelling).
std::string_view to_string(HandleType type);
std::optional<HandleType> handle_type_from_string(std::string_view name);
// "Free", "Aligned", "Mirrored", "Auto", "Vector" (menus and messages).
const char* handle_type_label(HandleType type);

inline constexpr HandleType all_handle_types[] = {HandleType::free, HandleType::aligned,
                                                  HandleType::mirrored, HandleType::automatic,
                                                  HandleType::vector};

} // namespace mp
