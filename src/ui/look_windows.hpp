// View > Moving object... and View > Reference image...: two small windows over the canvas that
// read the scene and return typed edits through PanelContext (SetObject, SetReferenceImage), one
// undo step per slider drag, like the panels.
#pragma once

#include "panels.hpp"
#include "scene_look.hpp"

#include <filesystem>

namespace mp {

// The object's shape, sprite path, angle offset and corner frames, and a plot of the heading's
// angular speed over the motion (rad/s, SceneLook::angular_speeds) with the current time marked.
// `open` false closes it. Returns true the frame Browse... beside the sprite's path is pressed
// (the editor then opens its file dialog to pick one).
bool draw_object_window(PanelContext& ctx, SceneLook& look, double t, bool* open);

// The reference image's file (relative to the scene file when it has one), opacity, lower-left
// corner and width in scene units; Remove drops it. Read errors are shown beside the path. A
// first image gets the placement `fresh` (the editor's: the view's visible part). Returns true
// the frame Browse... is pressed, as draw_object_window.
bool draw_reference_window(PanelContext& ctx, const SceneLook& look,
                           const std::filesystem::path& scene_file, const ReferenceImageSpec& fresh,
                           bool* open);

} // namespace mp
