// The timeline under the canvas, in frames of the motion's fps: the spans (the selected one
// lit), a marker per key (the selected one lit; key times as "frame 36 (1.5 s)"), the playhead
// on the current frame. Press on a marker and drag to retime that key; press elsewhere and drag
// to scrub (pausing playback); a click selects the span under the pointer. The ImGui view of
// KeyTimeline (timeline.hpp), which holds the state and makes the edits.
#pragma once

#include "timeline.hpp"

#include "core/motion.hpp"

#include <glm/vec2.hpp>

namespace mp {

// Where frames are along the track: frame 0 at x0, the last frame at x1 (window pixels).
struct TimelineScale {
    double x0 = 0.0, x1 = 1.0;
    long last_frame = 1;
    double x_of(double frame) const;
    long frame_at(double x) const; // the nearest frame, clamped to 0 .. last_frame
};

// The colour of key markers here and key diamonds on the canvas.
inline constexpr unsigned key_marker_rgb = 0xffd34a; // #ffd34a

struct TimelineContext {
    KeyTimeline& timeline;
    Document& doc;
    Playback& playback;
    StatusBar& status;
    const Motion* motion = nullptr;
    double now = 0.0;
    double shown_time = 0.0; // the ball's time on the motion (EditorModel::shown_time)
};

// Draws the timeline window at `origin` with `size` (logical window pixels). Returns true when a
// gesture recorded an undo step this frame.
bool draw_timeline(TimelineContext& ctx, glm::dvec2 origin, glm::dvec2 size);

} // namespace mp
