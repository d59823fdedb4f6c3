// The timeline's model: which key and span are selected, the frame the playhead is on, and the
// key gestures as edits on the Document (one undo step per gesture: a marker drag, a diamond
// drag). No ImGui: src/ui/timeline_view.cpp draws it and feeds it the pointer; tests/ui drive it
// directly.
//
//   K            add a key at the ball's place at the current frame (key_at_ball)
//   , and .      one frame back / forward, pausing playback
//   drag marker  retime the key, clamped between its neighbours (the reason in the status bar)
//   drag diamond slide the key's place along the path, snapping to a control point
//   Delete       delete the selected key (not the first or last: says so)
//   I, O, Alt+X  the playback range's in and out at the current frame, clear it
//   (timeline_range.hpp)
#pragma once

#include "document.hpp"
#include "key_edits.hpp"
#include "playback.hpp"
#include "status_bar.hpp"
#include "timeline_range.hpp"

#include "core/motion.hpp"

#include <glm/vec2.hpp>

#include <optional>

namespace mp {

// Where key `key` of `before` is in `after` (-1: gone), for a selection that follows its key
// across an undo or redo. The same key count: the same index (retimes stay between their
// neighbours, so keys never swap). One key more or less: the index shifts past the key added or
// removed (found as the first index whose time differs); the removed key itself is gone.
// Anything else (a whole new motion): the key at the same time, if any.
int follow_key(const MotionSpec& before, const MotionSpec& after, int key);

class KeyTimeline {
public:
    // -1: no key selected. The selected span is always valid for a motion with spans (0 first).
    int selected_key() const { return m_key; }
    int selected_span() const { return m_span; }
    // Selecting a key also selects the span that starts at it (the last key: the last span).
    void select_key(const MotionSpec& spec, int key);
    void select_span(const MotionSpec& spec, int span);
    void clear_key() { m_key = -1; }
    // After anything may have changed the keys (undo, open, a new scene): keeps the selection
    // within the keys and spans there are.
    void keep_valid(const MotionSpec& spec);
    // After an undo or redo changed the keys from `before`: the selected key follows its key
    // (follow_key), the span selection with it.
    void follow_keys(const MotionSpec& before, const MotionSpec& after);

    // The playback range (view state, not in the scene).
    PlaybackRange& range() { return m_range; }
    const PlaybackRange& range() const { return m_range; }

    // The frame the ball is on: nearest_frame of the shown time.
    static long current_frame(const MotionSpec& spec, double shown_time);
    // Pauses playback with the ball on `frame` (clamped to 0 .. last_frame). In loop mode the last
    // frame is shown a rounding short of the duration (the loop's seam is frame 0).
    static long go_to_frame(Playback& playback, double now, const MotionSpec& spec, long frame);
    // , and .: one frame from the current one.
    static long step(Playback& playback, double now, const MotionSpec& spec, double shown_time,
                     int delta);

    // K. Selects the new key. Returns what to tell the user.
    StatusMessage add_key_at_ball(Document& doc, const Motion* motion, double shown_time);
    // Delete with a key selected.
    StatusMessage delete_selected_key(Document& doc);
    // The smooth toggle of the selected key.
    std::optional<StatusMessage> set_smooth(Document& doc, bool smooth);

    // Dragging key `key`'s marker: begin, then each frame the frame under the pointer, then end
    // (one undo step "Retime key i"; nothing recorded when it did not move).
    void begin_retime(Document& doc, int key);
    std::optional<StatusMessage> drag_retime(Document& doc, long frame);
    // Dragging key `key`'s diamond on the canvas: `pointer` in scene units, control points within
    // `snap_radius` (scene units) snap.
    void begin_slide(Document& doc, int key);
    std::optional<StatusMessage> drag_slide(Document& doc, const Motion& motion, glm::dvec2 pointer,
                                            double snap_radius);
    // Ends either drag; true when it recorded an undo step.
    bool end_drag();
    // Escape: ends either drag with the key back where it was (no undo step).
    void cancel_drag();
    bool dragging() const { return m_drag.open(); }
    bool retiming() const { return m_drag.open() && m_mode == Mode::retime; }
    bool sliding() const { return m_drag.open() && m_mode == Mode::slide; }

private:
    enum class Mode { retime, slide };
    int m_key = -1;
    int m_span = 0;
    Document::EditScope m_drag;
    Mode m_mode = Mode::retime;
    int m_drag_key = -1;
    PlaybackRange m_range;
};

} // namespace mp
