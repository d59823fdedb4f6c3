#include "key_edits.hpp"

#include "scene_edit.hpp"

#include "core/curve_edit.hpp"
#include "core/format_number.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace mp {

namespace {

std::string key_field(int index, const char* what = nullptr) {
    std::string f = "/motion/keys/" + std::to_string(index);
    if (what != nullptr) f += std::string("/") + what;
    return f;
}

int key_count(const MotionSpec& m) {
    return static_cast<int>(m.keys.size());
}

Status check_key_index(const MotionSpec& m, int index) {
    if (index < 0 || index >= key_count(m))
        return Error{"", "/motion/keys",
                     "no key " + std::to_string(index) + " (the motion has " +
                         std::to_string(m.keys.size()) + " keys)"};
    return Status::ok();
}

Status check_place(const Scene& scene, const KeyPlace& place, const std::string& field) {
    if (place.point) {
        const int p = *place.point;
        const int n = static_cast<int>(scene.curve.points.size());
        if (p < 0 || p >= n)
            return Error{"", field + "/point",
                         "no control point " + std::to_string(p) + " (the curve has " +
                             std::to_string(n) + ")"};
        if (scene.curve.kind == CurveKind::bezier && bezier_role(p) != BezierRole::anchor)
            return Error{"", field + "/point",
                         "point " + std::to_string(p) +
                             " is a Bezier handle; only anchors (0, 3, 6, ...) can be keyed"};
        return Status::ok();
    }
    if (!std::isfinite(place.fraction) || place.fraction < 0.0 || place.fraction > 1.0)
        return Error{"", field,
                     "must be a fraction of the path in [0, 1], got " +
                         format_number(place.fraction)};
    return Status::ok();
}

SceneChange one_key(int index) {
    SceneChange c{{}, false, true};
    c.key = index;
    return c;
}

} // namespace

Expected<SceneChange> apply_key_edit(Scene& scene, const AddKey& e) {
    MotionSpec& m = scene.motion;
    const double d = m.duration();
    if (!std::isfinite(e.time) || e.time <= 0.0 || e.time >= d)
        return Error{"", "/motion/keys",
                     "a new key must be strictly inside the motion (0 .. " + format_number(d) +
                         " s), got " + format_number(e.time) + " s"};
    if (Status s = check_place(scene, e.place, "/motion/keys/new/at"); !s) return s.error();
    // The first key later than the new time; the new key goes before it, in span (after - 1).
    const auto after = std::upper_bound(m.keys.begin(), m.keys.end(), e.time,
                                        [](double t, const Key& k) { return t < k.time; });
    const auto index = static_cast<std::size_t>(after - m.keys.begin());
    if (m.keys[index - 1].time == e.time)
        return Error{"", key_field(static_cast<int>(index) - 1, "time"),
                     "there is already a key at " + format_number(e.time) + " s"};
    const TimingFunction split = m.spans[index - 1];
    m.keys.insert(m.keys.begin() + static_cast<std::ptrdiff_t>(index), Key{e.time, e.place, false});
    m.spans.insert(m.spans.begin() + static_cast<std::ptrdiff_t>(index), split);
    return SceneChange{{}, false, true};
}

Expected<SceneChange> apply_key_edit(Scene& scene, const RetimeKey& e) {
    MotionSpec& m = scene.motion;
    if (Status s = check_key_index(m, e.index); !s) return s.error();
    const auto i = static_cast<std::size_t>(e.index);
    const std::string field = key_field(e.index, "time");
    if (!std::isfinite(e.time))
        return Error{"", field, "must be a finite number of seconds, got " + format_number(e.time)};
    if (e.index == 0) {
        if (e.time != 0.0) return Error{"", field, "the first key is always at 0 s"};
        return SceneChange{};
    }
    const double prev = m.keys[i - 1].time;
    if (e.time <= prev)
        return Error{"", field,
                     "must be greater than the previous key's " + format_number(prev) + ", got " +
                         format_number(e.time)};
    if (i + 1 < m.keys.size()) {
        const double next = m.keys[i + 1].time;
        if (e.time >= next)
            return Error{"", field,
                         "must be less than the next key's " + format_number(next) + ", got " +
                             format_number(e.time)};
    } else if (e.time > max_duration) {
        return Error{"", field,
                     "the last key's time is the duration, at most " + format_number(max_duration) +
                         " s, got " + format_number(e.time)};
    }
    if (m.keys[i].time == e.time) return SceneChange{};
    m.keys[i].time = e.time;
    return one_key(e.index);
}

Expected<SceneChange> apply_key_edit(Scene& scene, const MoveKeyPlace& e) {
    MotionSpec& m = scene.motion;
    if (Status s = check_key_index(m, e.index); !s) return s.error();
    if (Status s = check_place(scene, e.place, key_field(e.index, "at")); !s) return s.error();
    Key& k = m.keys[static_cast<std::size_t>(e.index)];
    if (k.place == e.place) return SceneChange{};
    k.place = e.place;
    return one_key(e.index);
}

Expected<SceneChange> apply_key_edit(Scene& scene, const SetKeySmooth& e) {
    MotionSpec& m = scene.motion;
    if (Status s = check_key_index(m, e.index); !s) return s.error();
    Key& k = m.keys[static_cast<std::size_t>(e.index)];
    if (k.smooth == e.smooth) return SceneChange{};
    k.smooth = e.smooth;
    return one_key(e.index);
}

Expected<SceneChange> apply_key_edit(Scene& scene, const DeleteKey& e) {
    MotionSpec& m = scene.motion;
    if (Status s = check_key_index(m, e.index); !s) return s.error();
    if (e.index == 0 || e.index == key_count(m) - 1)
        return Error{"", key_field(e.index),
                     e.index == 0 ? "the first key cannot be deleted (the motion starts there)"
                                  : "the last key cannot be deleted (its time is the duration)"};
    const auto i = static_cast<std::ptrdiff_t>(e.index);
    m.keys.erase(m.keys.begin() + i);
    m.spans.erase(m.spans.begin() + i); // span i - 1 (before the key) now reaches key i + 1
    return SceneChange{{}, false, true};
}

Expected<SceneChange> apply_key_edit(Scene& scene, const SetSpan& e) {
    MotionSpec& m = scene.motion;
    if (e.index < 0 || e.index >= static_cast<int>(m.spans.size()))
        return Error{"", "/motion/spans",
                     "no span " + std::to_string(e.index) + " (the motion has " +
                         std::to_string(m.spans.size()) + ")"};
    if (Status s = validate(e.profile); !s) {
        Error err = s.error();
        err.field = "/motion/spans/" + std::to_string(e.index) + "/" + err.field;
        return err;
    }
    TimingFunction& span = m.spans[static_cast<std::size_t>(e.index)];
    if (span == e.profile) return SceneChange{};
    span = e.profile;
    SceneChange c{{}, false, true};
    c.span = e.index;
    return c;
}

// -------------------------------------------------------------------------------------------------

long nearest_frame(double seconds, double fps) {
    return std::lround(seconds * fps);
}

std::string frame_label(double seconds, double fps) {
    return "frame " + std::to_string(nearest_frame(seconds, fps)) + " (" + format_number(seconds) +
           " s)";
}

int key_at_frame(const MotionSpec& spec, long frame) {
    for (int i = 0; i < key_count(spec); ++i)
        if (nearest_frame(spec.keys[static_cast<std::size_t>(i)].time, spec.fps) == frame) return i;
    return -1;
}

int span_at_time(const MotionSpec& spec, double seconds) {
    const int spans = static_cast<int>(spec.spans.size());
    if (spans == 0) return -1;
    const auto after = std::upper_bound(spec.keys.begin(), spec.keys.end(), seconds,
                                        [](double t, const Key& k) { return t < k.time; });
    const int i = static_cast<int>(after - spec.keys.begin()) - 1;
    return std::clamp(i, 0, spans - 1);
}

Expected<AddKey> key_at_ball(const MotionSpec& spec, const Motion& motion, double seconds) {
    const long frame = nearest_frame(seconds, spec.fps);
    const double time = frame_time(frame, spec.fps);
    if (frame <= 0 || time >= spec.duration())
        return Error{"", "/motion/keys",
                     "the first and last frames already have keys: move the ball inside the "
                     "motion (scrub the timeline, or , and .) and press K again"};
    if (const int k = key_at_frame(spec, frame); k >= 0)
        return Error{"", key_field(k),
                     "key " + std::to_string(k) + " is already at frame " + std::to_string(frame)};
    const double d = motion.duration();
    const MotionSample s = motion.at(d > 0.0 ? time / d : 0.0);
    return AddKey{time, KeyPlace::at_fraction(std::clamp(s.s, 0.0, 1.0))};
}

RetimeGesture retime_to_frame(const MotionSpec& spec, int index, long frame) {
    RetimeGesture g;
    if (index <= 0 || index >= key_count(spec)) {
        g.message = warning_message("The first key stays at frame 0: the motion starts there");
        return g;
    }
    const double fps = spec.fps;
    const auto i = static_cast<std::size_t>(index);
    // Frames strictly between the neighbours' times.
    const long lo = static_cast<long>(std::floor(spec.keys[i - 1].time * fps)) + 1;
    long hi = std::numeric_limits<long>::max();
    std::string hi_reason;
    if (i + 1 < spec.keys.size()) {
        hi = static_cast<long>(std::ceil(spec.keys[i + 1].time * fps)) - 1;
        hi_reason = "key " + std::to_string(index) + " must stay before key " +
                    std::to_string(index + 1) + " (" + frame_label(spec.keys[i + 1].time, fps) +
                    ")";
    } else {
        hi = static_cast<long>(std::floor(max_duration * fps));
        hi_reason = "the duration is at most " + format_number(max_duration) + " s";
    }
    if (hi < lo) {
        g.message = warning_message("Key " + std::to_string(index) +
                                    " has no free frame between its neighbours");
        return g;
    }
    long f = frame;
    if (f < lo) {
        f = lo;
        g.message = info_message("Clamped: key " + std::to_string(index) + " must stay after key " +
                                 std::to_string(index - 1) + " (" +
                                 frame_label(spec.keys[i - 1].time, fps) + ")");
    } else if (f > hi) {
        f = hi;
        g.message = info_message("Clamped: " + hi_reason);
    }
    g.edit = RetimeKey{index, frame_time(f, fps)};
    return g;
}

Expected<DeleteKey> delete_key_gesture(const MotionSpec& spec, int index) {
    if (index == 0)
        return Error{"", key_field(0), "the first key cannot be deleted: the motion starts there"};
    if (index == key_count(spec) - 1)
        return Error{"", key_field(index),
                     "the last key cannot be deleted: its time is the motion's duration"};
    if (index < 0 || index >= key_count(spec)) return Error{"", "/motion/keys", "no key selected"};
    return DeleteKey{index};
}

KeyPlace place_near(const Motion& motion, const CurveSpec& curve, glm::dvec2 pointer,
                    double snap_radius, int samples) {
    // A control point within the snap radius (the nearest one) wins.
    int best_point = -1;
    double best_point_d = snap_radius;
    for (int p = 0; p < static_cast<int>(curve.points.size()); ++p) {
        if (curve.kind == CurveKind::bezier && bezier_role(p) != BezierRole::anchor) continue;
        const double dist = glm::length(curve.points[static_cast<std::size_t>(p)] - pointer);
        if (dist <= best_point_d) {
            best_point_d = dist;
            best_point = p;
        }
    }
    if (best_point >= 0) return KeyPlace::at_point(best_point);

    const double length = motion.length();
    if (!(length > 0.0) || samples < 2) return KeyPlace::at_fraction(0.0);
    auto distance_at = [&](double f) {
        const CurveParam p = motion.arc_length().param_at_distance(f * length);
        return glm::length(motion.curve().position(p) - pointer);
    };
    double best = 0.0, best_d = distance_at(0.0);
    for (int j = 1; j <= samples; ++j) {
        const double f = static_cast<double>(j) / samples;
        if (const double dist = distance_at(f); dist < best_d) {
            best_d = dist;
            best = f;
        }
    }
    // Golden-section refinement within the neighbouring samples.
    double a = std::max(0.0, best - 1.0 / samples), b = std::min(1.0, best + 1.0 / samples);
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 40; ++it) {
        const double c = b - r * (b - a), e = a + r * (b - a);
        if (distance_at(c) < distance_at(e))
            b = e;
        else
            a = c;
    }
    const double refined = 0.5 * (a + b);
    return KeyPlace::at_fraction(distance_at(refined) < best_d ? refined : best);
}

Expected<KeyPlace> parse_key_place(std::string_view text) {
    auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!text.empty() && is_space(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && is_space(text.back()))
        text.remove_suffix(1);
    const std::string shown(text.substr(0, 40));
    const auto refuse = [&] {
        return Error{"", "place",
                     "'" + shown +
                         "' is not a place: type a percentage (35 %), a fraction in [0, 1] "
                         "(0.35) or a control point (p3)"};
    };
    if (text.empty()) return refuse();
    std::string_view rest = text;
    const bool point = rest.front() == 'p' || rest.front() == 'P';
    if (point) {
        rest.remove_prefix(rest.substr(0, 5) == "point" ? 5 : 1);
        while (!rest.empty() && is_space(rest.front()))
            rest.remove_prefix(1);
        int index = -1;
        const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), index);
        if (r.ec != std::errc() || r.ptr != rest.data() + rest.size() || index < 0) return refuse();
        return KeyPlace::at_point(index);
    }
    double v = 0.0;
    const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) return refuse();
    rest.remove_prefix(static_cast<std::size_t>(r.ptr - rest.data()));
    while (!rest.empty() && is_space(rest.front()))
        rest.remove_prefix(1);
    const bool percent = rest == "%";
    if (!rest.empty() && !percent) return refuse();
    const double fraction = percent ? v / 100.0 : v;
    if (!(fraction >= 0.0 && fraction <= 1.0))
        return Error{"", "place",
                     "'" + shown + "' is off the path: a place is from 0 to 1 (0 % to 100 %)"};
    return KeyPlace::at_fraction(fraction);
}

std::string place_text(const KeyPlace& place) {
    if (place.point) return std::string("p").append(std::to_string(*place.point));
    return format_readable(place.fraction * 100.0, 6) + " %";
}

} // namespace mp
