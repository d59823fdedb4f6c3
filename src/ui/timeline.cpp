#include "timeline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

int key_count(const MotionSpec& spec) {
    return static_cast<int>(spec.keys.size());
}

} // namespace

void KeyTimeline::select_key(const MotionSpec& spec, int key) {
    if (key < 0 || key >= key_count(spec)) {
        m_key = -1;
        return;
    }
    m_key = key;
    m_span = std::clamp(key, 0, std::max(0, static_cast<int>(spec.spans.size()) - 1));
}

void KeyTimeline::select_span(const MotionSpec& spec, int span) {
    m_span = std::clamp(span, 0, std::max(0, static_cast<int>(spec.spans.size()) - 1));
}

void KeyTimeline::keep_valid(const MotionSpec& spec) {
    if (m_key >= key_count(spec)) m_key = -1;
    select_span(spec, m_span);
    m_range.keep_valid(spec);
}

int follow_key(const MotionSpec& before, const MotionSpec& after, int key) {
    const int n = key_count(before), m = key_count(after);
    if (key < 0 || key >= n) return -1;
    if (m == n) return key;
    const auto time_of = [](const MotionSpec& s, int i) {
        return s.keys[static_cast<std::size_t>(i)].time;
    };
    if (m == n - 1 || m == n + 1) {
        // The first index where the two differ is the key removed (from before) or added (to
        // after); before it the keys are the same, past it shifted by one.
        const int shorter = std::min(n, m);
        int changed = shorter;
        for (int i = 0; i < shorter; ++i)
            if (time_of(before, i) != time_of(after, i) ||
                before.keys[static_cast<std::size_t>(i)].place !=
                    after.keys[static_cast<std::size_t>(i)].place) {
                changed = i;
                break;
            }
        if (key < changed) return key;
        if (m == n - 1) return key == changed ? -1 : key - 1;
        return key + 1;
    }
    for (int i = 0; i < m; ++i)
        if (time_of(after, i) == time_of(before, key)) return i;
    return -1;
}

void KeyTimeline::follow_keys(const MotionSpec& before, const MotionSpec& after) {
    const int key = follow_key(before, after, m_key);
    if (key >= 0)
        select_key(after, key);
    else
        m_key = -1;
    keep_valid(after);
}

long KeyTimeline::current_frame(const MotionSpec& spec, double shown_time) {
    return std::clamp(nearest_frame(shown_time, spec.fps), 0L, spec.last_frame());
}

long KeyTimeline::go_to_frame(Playback& playback, double now, const MotionSpec& spec, long frame) {
    const long f = std::clamp(frame, 0L, spec.last_frame());
    double seconds = std::min(frame_time(f, spec.fps), spec.duration());
    // The loop shows whole periods as t = 0: the end is shown just before it.
    if (playback.mode() == Motion::Playback::loop && f > 0 && seconds >= spec.duration())
        seconds = std::nextafter(spec.duration(), 0.0);
    playback.pause_at(seconds, now);
    return f;
}

long KeyTimeline::step(Playback& playback, double now, const MotionSpec& spec, double shown_time,
                       int delta) {
    return go_to_frame(playback, now, spec, current_frame(spec, shown_time) + delta);
}

StatusMessage KeyTimeline::add_key_at_ball(Document& doc, const Motion* motion, double shown_time) {
    if (motion == nullptr) return warning_message("No motion to key: the scene is invalid");
    const MotionSpec& spec = doc.scene().motion;
    Expected<AddKey> add = key_at_ball(spec, *motion, shown_time);
    if (!add) return warning_message("No key added: " + add.error().message);
    const long frame = nearest_frame(add->time, spec.fps);
    if (Expected<bool> r = doc.apply("Add key at frame " + std::to_string(frame), *add); !r)
        return error_message(r.error().describe());
    const MotionSpec& now = doc.scene().motion;
    const int index = key_at_frame(now, frame);
    select_key(now, index);
    return info_message("Key " + std::to_string(index) + " added at " +
                            frame_label(add->time, now.fps),
                        "Drag its marker on the timeline to retime it, its diamond on the canvas "
                        "to move its place");
}

StatusMessage KeyTimeline::delete_selected_key(Document& doc) {
    const MotionSpec& spec = doc.scene().motion;
    Expected<DeleteKey> del = delete_key_gesture(spec, m_key);
    if (!del) return warning_message("Key not deleted: " + del.error().message);
    const std::string label = "Delete key " + std::to_string(m_key);
    if (Expected<bool> r = doc.apply(label, *del); !r) return error_message(r.error().describe());
    const int was = m_key;
    m_key = -1;
    select_span(doc.scene().motion, was - 1);
    return info_message("Deleted key " + std::to_string(was) + "; its spans are one now");
}

std::optional<StatusMessage> KeyTimeline::set_smooth(Document& doc, bool smooth) {
    if (m_key < 0) return std::nullopt;
    const std::string label =
        std::string(smooth ? "Smooth" : "Unsmooth") + " key " + std::to_string(m_key);
    if (Expected<bool> r = doc.apply(label, SetKeySmooth{m_key, smooth}); !r)
        return error_message(r.error().describe());
    return info_message(smooth ? "Key " + std::to_string(m_key) +
                                     " is smooth: the same speed on both sides where the spans "
                                     "allow it"
                               : "Key " + std::to_string(m_key) + " may change speed");
}

void KeyTimeline::begin_retime(Document& doc, int key) {
    end_drag();
    select_key(doc.scene().motion, key);
    m_mode = Mode::retime;
    m_drag_key = key;
    m_drag = Document::EditScope(doc, "Retime key " + std::to_string(key));
}

std::optional<StatusMessage> KeyTimeline::drag_retime(Document& doc, long frame) {
    if (!retiming()) return std::nullopt;
    const RetimeGesture g = retime_to_frame(doc.scene().motion, m_drag_key, frame);
    if (g.edit)
        if (Status s = m_drag.apply(*g.edit); !s) return error_message(s.error().describe());
    return g.message;
}

void KeyTimeline::begin_slide(Document& doc, int key) {
    end_drag();
    select_key(doc.scene().motion, key);
    m_mode = Mode::slide;
    m_drag_key = key;
    m_drag = Document::EditScope(doc, "Move key " + std::to_string(key));
}

std::optional<StatusMessage> KeyTimeline::drag_slide(Document& doc, const Motion& motion,
                                                     glm::dvec2 pointer, double snap_radius) {
    if (!sliding()) return std::nullopt;
    const KeyPlace place = place_near(motion, doc.scene().curve, pointer, snap_radius);
    if (Status s = m_drag.apply(MoveKeyPlace{m_drag_key, place}); !s)
        return error_message(s.error().describe());
    if (place.point)
        return info_message("Key " + std::to_string(m_drag_key) + " on point " +
                            std::to_string(*place.point) + " (it follows the point)");
    return std::nullopt;
}

void KeyTimeline::cancel_drag() {
    m_drag_key = -1;
    m_drag.cancel();
}

bool KeyTimeline::end_drag() {
    m_drag_key = -1;
    return m_drag.commit();
}

} // namespace mp
