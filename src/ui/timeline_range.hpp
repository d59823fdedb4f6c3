// The playback range: an in frame and an out frame on the timeline between which playback loops
// (as animators set a preview range in After Effects or Blender). It is view state, kept by the
// timeline (KeyTimeline::range()), not saved in the scene: it says what the user is looking at
// now, not what the motion is, so it neither dirties the document nor enters the undo history.
//
//   I        in at the current frame      O      out at the current frame
//   Alt+X    clear the range              drag   the in / out handles above the track
#pragma once

#include "playback.hpp"
#include "status_bar.hpp"

#include "core/scene.hpp"

#include <optional>

namespace mp {

class PlaybackRange {
public:
    bool active() const { return m_in.has_value(); }
    long in_frame() const { return m_in.value_or(0); }
    long out_frame() const { return m_out.value_or(0); }

    // Sets the in (or out) frame, clamped to 0 .. last frame. Setting one end with no range
    // makes the other the motion's start (or end); an end on or past the other moves the other
    // to keep at least one frame between them. Returns what to tell the user.
    StatusMessage set_in(const MotionSpec& spec, long frame);
    StatusMessage set_out(const MotionSpec& spec, long frame);
    void clear();
    // After the motion may have changed (undo, a shorter duration, another fps, a new scene):
    // keeps both ends within the frames there are, and drops a range left with no frame between.
    void keep_valid(const MotionSpec& spec);

    // Called each frame before the playback time is read. While playing with a range, the time
    // stays in [in, out] seconds: past out (or before in, e.g. play pressed at frame 0) it goes
    // on from in plus the overshoot modulo the range's length, so the loop keeps the clock's pace.
    // In `once` mode it stops at out instead. Ping-pong loops within the range as loop does.
    void keep_playing_within(Playback& playback, double now, const MotionSpec& spec) const;

    // Dragging a handle on the timeline: which end, then each frame the frame under the pointer
    // (set_in / set_out), then end.
    enum class End { in, out };
    void begin_drag(End end) { m_drag = end; }
    std::optional<StatusMessage> drag_to(const MotionSpec& spec, long frame);
    void end_drag() { m_drag.reset(); }
    bool dragging() const { return m_drag.has_value(); }

private:
    std::optional<long> m_in, m_out; // both or neither; in < out
    std::optional<End> m_drag;
};

} // namespace mp
