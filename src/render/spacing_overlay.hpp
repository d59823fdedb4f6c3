// The spacing display on the canvas: one dot per shown output frame along the path (an
// animator's frame dots), key frames ringed, frame numbers every few frames, optionally coloured
// by speed. The dots' places are computed by the caller (core/frame_spacing.hpp: Motion::at_frame,
// the evaluator of playback); this only draws them, in canvas pixels through the view.
#pragma once

#include <view/view_transform.hpp>

#include <core/frame_spacing.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace mp {

class Painter;

struct SpacingTick {
    glm::dvec2 position{}; // scene units
    long frame = 0;
    float speed = 0.0f; // |speed| / the largest among the ticks, in [0, 1] (colour by speed)
    bool key = false;   // a key's frame: ringed
    bool label = false; // its frame number is written beside it
};

struct SpacingOverlay {
    std::vector<SpacingTick> ticks;
    bool colour_by_speed = false;
    float dot_radius_px = 2.5f;
    float key_ring_radius_px = 8.0f; // outside a control point's disc (5 px): keys often sit on one
    int label_scale = 1;             // bitmap-font pixels per font pixel
    glm::vec4 dot{0.96f, 0.96f, 0.80f, 1.0f};
    glm::vec4 key_ring{1.00f, 0.83f, 0.29f, 1.0f};
    glm::vec4 label_colour{0.80f, 0.82f, 0.86f, 1.0f};
    // Colour by speed: slow -> fast from this to that (linear in the speed ratio).
    glm::vec4 slow{0.25f, 0.55f, 1.00f, 1.0f};
    glm::vec4 fast{1.00f, 0.30f, 0.20f, 1.0f};
};

// The ticks of `spacing` (positions, speeds as a share of its max_speed, key frames), labelled
// every `label_every` frames (frame % label_every == 0; 0: no labels). Keeps the colours and
// sizes of `out`; reuses its storage. Cost: O(marks).
void set_ticks(SpacingOverlay& out, const FrameSpacing& spacing, long label_every);

// The dot colour of a tick (its speed ratio clamped to [0, 1] when colouring by speed).
glm::vec4 tick_colour(const SpacingOverlay& overlay, const SpacingTick& tick);

// Records the ticks that are on the canvas (cost O(ticks): one disc each, a ring per key frame,
// one rectangle per lit font pixel of a label).
void draw_spacing_overlay(Painter& painter, const SpacingOverlay& overlay,
                          const ViewTransform& view);

} // namespace mp
