// Typed edits of the motion's keys and spans (keyed_timing.hpp, scene.hpp MotionSpec), and the
// pure helpers the key gestures use to build them (frames, clamping a retime between the
// neighbours, a key at the ball's place). No ImGui: the timeline view and the canvas turn input
// into these, tests/ui/key_edits_test.cpp checks them without a window.
//
// The edits that touch one key or one span say so in their SceneChange (SceneChange::key,
// SceneChange::span), so the model re-solves only that key's neighbours (Motion::update_key,
// Motion::update_span); adding or deleting a key changes the key count and rebuilds the timing.
#pragma once

#include "status_bar.hpp"

#include "core/expected.hpp"
#include "core/motion.hpp"
#include "core/scene.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace mp {

struct SceneChange;

// A new key at `time` seconds (strictly inside the motion, not on an existing key) pinned to
// `place`. The span it falls in is split in two, both halves keeping that span's profile.
struct AddKey {
    double time = 0.0;
    KeyPlace place;
};
// Key `index` to `time` seconds: strictly between its neighbours; the first key stays at 0; the
// last key's time is the duration (at most max_duration).
struct RetimeKey {
    int index = 0;
    double time = 0.0;
};
// Key `index`'s place: a fraction in [0, 1] or a control point (a Bezier's anchor).
struct MoveKeyPlace {
    int index = 0;
    KeyPlace place;
};
struct SetKeySmooth {
    int index = 0;
    bool smooth = false;
};
// Removes key `index` (not the first or the last): its two spans become one with the profile of
// the span before it.
struct DeleteKey {
    int index = 0;
};
// Span `index`'s profile and parameters.
struct SetSpan {
    int index = 0;
    TimingFunction profile;
};

// Each checks what it writes (field "/motion/keys/2/time", ...) and changes nothing when refused.
Expected<SceneChange> apply_key_edit(Scene& scene, const AddKey& e);
Expected<SceneChange> apply_key_edit(Scene& scene, const RetimeKey& e);
Expected<SceneChange> apply_key_edit(Scene& scene, const MoveKeyPlace& e);
Expected<SceneChange> apply_key_edit(Scene& scene, const SetKeySmooth& e);
Expected<SceneChange> apply_key_edit(Scene& scene, const DeleteKey& e);
Expected<SceneChange> apply_key_edit(Scene& scene, const SetSpan& e);

// -------------------------------------------------------------------------------------------------
// Frames (the editor shows and takes key times in frames; the file keeps seconds)

// The frame nearest `seconds` at `fps`: round(seconds * fps).
long nearest_frame(double seconds, double fps);
// "frame 36 (1.5 s)".
std::string frame_label(double seconds, double fps);

// -------------------------------------------------------------------------------------------------
// Gestures

// The key whose time is frame `frame` (its nearest frame), or -1.
int key_at_frame(const MotionSpec& spec, long frame);
// The span holding `seconds` (the one starting at a key's time; the last span at the end).
int span_at_time(const MotionSpec& spec, double seconds);

// K: a key at the ball's place at the frame nearest `seconds` (that frame's time and the place
// the motion has there). Refused with the reason when a key already sits on that frame or the
// frame is the motion's first or last.
Expected<AddKey> key_at_ball(const MotionSpec& spec, const Motion& motion, double seconds);

// Dragging key `index`'s marker to `frame`: the time it gets, clamped to the frames strictly
// between its neighbours (the first key cannot move; the last up to max_duration), with the
// reason when it was clamped or refused.
struct RetimeGesture {
    std::optional<RetimeKey> edit; // empty: refused (the first key)
    std::optional<StatusMessage> message;
};
RetimeGesture retime_to_frame(const MotionSpec& spec, int index, long frame);

// A key's place typed in the panel: "35 %" or "35%" (of the path), "0.35" (a fraction in [0, 1]),
// or "p3" / "point 3" (control point 3, which the key then follows). The text of a place as the
// field shows it is place_text. Errors (field "place") say what was typed and what is accepted;
// whether the point exists and can be keyed is the edit's check (apply_key_edit). place_text
// shows a fraction as a percentage to 6 significant digits (so it reads back within 5e-7).
Expected<KeyPlace> parse_key_place(std::string_view text);
std::string place_text(const KeyPlace& place);

// Deleting key `index` as the Delete key asks: the edit, or why not (first and last keys).
Expected<DeleteKey> delete_key_gesture(const MotionSpec& spec, int index);

// Sliding a key's place along the path to the point nearest `pointer` (scene units): a control
// point (a Bezier's anchor) within `snap_radius` of the pointer wins, else the fraction of the
// nearest place on the path (found on `samples` evenly spaced places, then refined by a golden-
// section search: to about 1e-8 of the path, as far as the flat distance at its minimum allows).
KeyPlace place_near(const Motion& motion, const CurveSpec& curve, glm::dvec2 pointer,
                    double snap_radius, int samples = 512);

} // namespace mp
