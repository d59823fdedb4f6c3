// Onion skin: ghosts of the ball at the frames before and after the one shown, fading with their
// distance (Toon Boom / OpenToonz colours: before warm, after cool). Their places are the
// caller's (core/frame_spacing.hpp onion_frames + Motion::at_frame, the evaluator of playback).
#pragma once

#include <view/view_transform.hpp>

#include <core/motion.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace mp {

class Painter;

struct OnionGhost {
    glm::dvec2 position{}; // scene units
    int distance = 0;      // frames-steps from the shown one: -N .. -1 before, 1 .. N after
};

struct OnionSkin {
    std::vector<OnionGhost> ghosts;
    int count = 1;               // N, the largest |distance|: the fade runs over it
    float radius_px = 9.0f;      // the ball's
    float nearest_alpha = 0.55f; // a ghost at distance 1; distance N gets nearest / N
    glm::vec4 before{1.00f, 0.45f, 0.35f, 1.0f};
    glm::vec4 after{0.35f, 0.90f, 0.55f, 1.0f};
};

// The ghosts of frame `current`: `count` steps of `step` frames before and after it inside the
// motion (onion_frames), each at Motion::at_frame(frame, fps). Keeps the colours and sizes of
// `out`; sets its count. Cost: 2 count evaluations.
void set_ghosts(OnionSkin& out, const Motion& motion, double fps, long current, int count,
                int step);

// The opacity of a ghost at `distance`: nearest_alpha (N + 1 - |d|) / N, so it falls linearly
// from nearest_alpha at |d| = 1 to nearest_alpha / N at |d| = N.
float ghost_alpha(const OnionSkin& skin, int distance);

// Records the ghosts on the canvas, farthest first so nearer ones lie on top (one disc each).
void draw_onion_skin(Painter& painter, const OnionSkin& skin, const ViewTransform& view);

} // namespace mp
