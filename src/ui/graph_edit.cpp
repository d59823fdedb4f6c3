#include "graph_edit.hpp"

#include "scene_edit.hpp"

#include "core/format_number.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mp {

namespace {

// AE keeps influence in [0.1 %, 100 %]: at 0 the handle's slope y / x is undefined.
constexpr double min_influence = 0.001;

// Span i in graph coordinates.
struct SpanFrame {
    double start = 0.0, width = 1.0; // normalized time
    double p0 = 0.0, delta = 0.0;    // place at its first key, and how far it moves
    double end() const { return start + width; }
    // Graph speed of a local slope (v delta / w) and back.
    double speed(double local) const { return delta == 0.0 ? 0.0 : local * delta / width; }
    double local(double speed) const { return speed * width / delta; }
    double tau(double t) const { return (t - start) / width; }
};

SpanFrame span_frame(const KeyedTiming& timing, int i) {
    const double d = timing.duration();
    const ResolvedKey& a = timing.key(i);
    const ResolvedKey& b = timing.key(i + 1);
    SpanFrame f;
    f.start = a.time / d;
    f.width = (b.time - a.time) / d;
    f.p0 = a.place;
    f.delta = b.place - a.place;
    return f;
}

std::string num(double x) {
    return format_readable(x, 4);
}

std::string span_name(int i) {
    return "span " + std::to_string(i);
}

StatusMessage clamp_message(std::string why) {
    return info_message("Clamped: " + std::move(why));
}

// Clamps `value` to [lo, hi]; when it had to, sets `why` to "<name> stays in [lo, hi]<because>".
double clamp_to(double value, double lo, double hi, const std::string& name,
                const std::string& because, std::optional<StatusMessage>& why) {
    if (!std::isfinite(value)) value = lo;
    if (value < lo || value > hi) {
        why = clamp_message(name + " stays in [" + num(lo) + ", " + num(hi) + "]" + because);
        return std::clamp(value, lo, hi);
    }
    return value;
}

const TimingFunction& given(const GraphScene& s, int span) {
    return s.spec->spans[static_cast<std::size_t>(span)];
}

double param_value(const TrapezoidProfile& p, TrapezoidParameter q) {
    return q == TrapezoidParameter::t1 ? p.t1 : q == TrapezoidParameter::t2 ? p.t2 : p.v;
}

const char* follower_equation(TrapezoidParameter q) {
    return q == TrapezoidParameter::t1   ? "eq. 15"
           : q == TrapezoidParameter::t2 ? "eq. 16"
                                         : "eq. 17";
}

GraphDrag drag_key_time(const GraphScene& s, int key, double t, double duration, GraphDrag out) {
    const long frame = nearest_frame(t * duration, s.spec->fps);
    const RetimeGesture g = retime_to_frame(*s.spec, key, frame);
    if (g.edit) out.edits.push_back(*g.edit);
    if (g.message) out.clamped = g.message;
    const double seconds = g.edit ? g.edit->time : s.spec->keys[static_cast<std::size_t>(key)].time;
    out.readout = "key " + std::to_string(key) + ": " + frame_label(seconds, s.spec->fps);
    return out;
}

GraphDrag drag_sine(const GraphScene& s, const GraphHandle& h, glm::dvec2 to) {
    GraphDrag out;
    const SpanFrame f = span_frame(*s.timing, h.index);
    TimingFunction p = given(s, h.index);
    const bool first = h.kind == HandleKind::sine_k1;
    const double tau = f.tau(to.x);
    const std::string because =
        " (" + span_name(h.index) + (first ? ": k1 <= k2)" : ": k1 <= k2 <= 1)");
    if (first)
        p.sine_constant.k1 = clamp_to(tau, 0.0, p.sine_constant.k2, "k1", because, out.clamped);
    else
        p.sine_constant.k2 = clamp_to(tau, p.sine_constant.k1, 1.0, "k2", because, out.clamped);
    out.edits.push_back(SetSpan{h.index, p});
    out.readout = std::string(first ? "k1 = " : "k2 = ") +
                  num(first ? p.sine_constant.k1 : p.sine_constant.k2);
    return out;
}

GraphDrag drag_trapezoid(const GraphScene& s, const GraphHandle& h, glm::dvec2 to) {
    GraphDrag out;
    const SpanFrame f = span_frame(*s.timing, h.index);
    TimingFunction p = given(s, h.index);
    TrapezoidProfile tp = p.trapezoid;
    const TrapezoidParameter dragged = h.kind == HandleKind::trapezoid_t1   ? TrapezoidParameter::t1
                                       : h.kind == HandleKind::trapezoid_t2 ? TrapezoidParameter::t2
                                                                            : TrapezoidParameter::v;
    const TrapezoidParameter follows = trapezoid_follower(dragged, p.derived);
    const std::string follower(to_string(follows));
    // The admissible range of the dragged value with the third parameter fixed, from eq. 14 and
    // 0 <= t1 <= t2 <= 1, 1 <= v <= 2 (the follower's range is what limits it).
    double lo = 0.0, hi = 1.0, value = 0.0;
    std::string name(to_string(dragged));
    std::string because;
    using P = TrapezoidParameter;
    if (dragged == P::v) {
        if (f.delta == 0.0) {
            out.clamped = warning_message(span_name(h.index) +
                                          " does not move (its keys are on the same place): its "
                                          "speed is 0 whatever v is");
            return out;
        }
        value = f.local(to.y);
        hi = 2.0;
        if (follows == P::t2) {
            lo = 2.0 / (2.0 - tp.t1); // eq. 16: t2 = 2 / v + t1 - 1 <= 1
            because = " for t1 = " + num(tp.t1) + " (t2 = 2/v + t1 - 1 <= 1, eq. 16)";
        } else {
            lo = 2.0 / (1.0 + tp.t2); // eq. 15: t1 = 1 + t2 - 2 / v >= 0
            because = " for t2 = " + num(tp.t2) + " (t1 = 1 + t2 - 2/v >= 0, eq. 15)";
        }
    } else {
        value = f.tau(to.x);
        if (dragged == P::t1) {
            if (follows == P::v) {
                hi = tp.t2;
                because = " (t1 <= t2 = " + num(tp.t2) + ")";
            } else { // t2 follows: t2 = t1 + 2 / v - 1 <= 1
                hi = 2.0 - 2.0 / tp.v;
                because = " for v = " + num(tp.v) + " (t2 = 2/v + t1 - 1 <= 1, eq. 16)";
            }
        } else {
            if (follows == P::v) {
                lo = tp.t1;
                because = " (t2 >= t1 = " + num(tp.t1) + ")";
            } else { // t1 follows: t1 = 1 + t2 - 2 / v >= 0
                lo = 2.0 / tp.v - 1.0;
                because = " for v = " + num(tp.v) + " (t1 = 1 + t2 - 2/v >= 0, eq. 15)";
            }
        }
    }
    value = clamp_to(value, lo, hi, name, because, out.clamped);
    if (dragged == P::t1) tp.t1 = value;
    if (dragged == P::t2) tp.t2 = value;
    if (dragged == P::v) tp.v = value;
    Expected<TrapezoidProfile> solved = solve_trapezoid(tp.t1, tp.t2, tp.v, follows);
    if (!solved) {
        // Only rounding at the very end of a range can land here; keep the span as it is.
        out.clamped = warning_message("Not changed: " + solved.error().message);
        return out;
    }
    p.trapezoid = *solved;
    out.edits.push_back(SetSpan{h.index, p});
    out.readout = name + " = " + num(param_value(*solved, dragged)) + "   " + follower + " = " +
                  num(param_value(*solved, follows)) + " follows (" + follower_equation(follows) +
                  ")";
    return out;
}

// After Effects' speed (path units per second) of a graph speed.
double units_per_second(const GraphScene& s, double graph_speed, double duration) {
    return graph_speed * s.length / duration;
}

GraphDrag drag_bezier_speed(const GraphScene& s, const GraphHandle& h, glm::dvec2 to,
                            double duration) {
    GraphDrag out;
    const SpanFrame f = span_frame(*s.timing, h.index);
    TimingFunction p = given(s, h.index);
    CubicBezierProfile& b = p.cubic_bezier;
    const bool at_start = h.kind == HandleKind::bezier_out;
    const std::string key = "key " + std::to_string(at_start ? h.index : h.index + 1);
    // Influence: the handle's distance from its key as a share of the span.
    const double raw = at_start ? f.tau(to.x) : 1.0 - f.tau(to.x);
    const double influence =
        clamp_to(raw, min_influence, 1.0, "influence",
                 " (0.1 % to 100 % of " + span_name(h.index) + ")", out.clamped);
    double slope = 0.0;
    if (f.delta == 0.0) {
        if (std::fabs(to.y) > 0.0 && !out.clamped)
            out.clamped = clamp_message(span_name(h.index) +
                                        " does not move: its speed stays 0, only the influence "
                                        "changes");
    } else {
        slope = f.local(to.y);
    }
    // y1 = slope x1 at the start, 1 - y2 = slope (1 - x2) at the end; |y| <= max_bezier_y.
    const double y_raw = at_start ? slope * influence : 1.0 - slope * influence;
    const double y = clamp_to(y_raw, -max_bezier_y, max_bezier_y, at_start ? "y1" : "y2",
                              " (the cubic-bezier's handles stay within +-100)", out.clamped);
    if (at_start) {
        b.x1 = influence;
        b.y1 = y;
    } else {
        b.x2 = 1.0 - influence;
        b.y2 = y;
    }
    const double local = at_start ? b.y1 / b.x1 : (1.0 - b.y2) / (1.0 - b.x2);
    out.edits.push_back(SetSpan{h.index, p});
    out.readout = "speed " + num(units_per_second(s, f.speed(local), duration)) +
                  " units/s   influence " + num(100.0 * influence) + " % (" + key + ")";
    return out;
}

GraphDrag drag_bezier_value(const GraphScene& s, const GraphHandle& h, glm::dvec2 to) {
    GraphDrag out;
    const SpanFrame f = span_frame(*s.timing, h.index);
    TimingFunction p = given(s, h.index);
    CubicBezierProfile& b = p.cubic_bezier;
    const bool first = h.kind == HandleKind::bezier_out;
    const std::string xn = first ? "x1" : "x2", yn = first ? "y1" : "y2";
    const double x = clamp_to(
        f.tau(to.x), 0.0, 1.0, xn,
        " (a handle stays within its span's time, " + span_name(h.index) + ")", out.clamped);
    double& bx = first ? b.x1 : b.x2;
    double& by = first ? b.y1 : b.y2;
    bx = x;
    if (f.delta != 0.0)
        by = clamp_to((to.y - f.p0) / f.delta, -max_bezier_y, max_bezier_y, yn,
                      " (the cubic-bezier's handles stay within +-100)", out.clamped);
    else if (!out.clamped)
        out.clamped =
            clamp_message(span_name(h.index) + " does not move: only the handle's time changes");
    out.edits.push_back(SetSpan{h.index, p});
    out.readout = xn + " = " + num(bx) + "   " + yn + " = " + num(by);
    return out;
}

GraphDrag drag_distance_key(const GraphScene& s, int key, glm::dvec2 to, double duration,
                            DragAxes axes) {
    GraphDrag out;
    const std::size_t k = static_cast<std::size_t>(key);
    // The first key stays at 0 s; on this graph it still moves in place.
    if (axes.time && key > 0) out = drag_key_time(s, key, to.x, duration, std::move(out));
    double place = s.timing->key(key).place;
    if (axes.value) {
        std::optional<StatusMessage> why;
        place = clamp_to(to.y, 0.0, 1.0, "a key's place",
                         " (a fraction of the path: 0 is its start, 1 its end)", why);
        if (why) out.clamped = why;
        if (!(s.spec->keys[k].place == KeyPlace::at_fraction(place)))
            out.edits.push_back(MoveKeyPlace{key, KeyPlace::at_fraction(place)});
    }
    const double seconds = out.edits.empty() || !std::holds_alternative<RetimeKey>(out.edits[0])
                               ? s.spec->keys[k].time
                               : std::get<RetimeKey>(out.edits[0]).time;
    out.readout = "key " + std::to_string(key) + ": " + frame_label(seconds, s.spec->fps) +
                  "   place " + num(place);
    return out;
}

double distance2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 tol) {
    const double dx = (a.x - b.x) / tol.x, dy = (a.y - b.y) / tol.y;
    return dx * dx + dy * dy;
}

} // namespace

std::string describe(const GraphHandle& h) {
    const std::string span = span_name(h.index);
    const std::string key = "key " + std::to_string(h.index);
    switch (h.kind) {
    case HandleKind::key_time:
        return key + " (time)";
    case HandleKind::key:
        return key;
    case HandleKind::sine_k1:
        return "k1 of " + span;
    case HandleKind::sine_k2:
        return "k2 of " + span;
    case HandleKind::trapezoid_t1:
        return "t1 of " + span;
    case HandleKind::trapezoid_t2:
        return "t2 of " + span;
    case HandleKind::trapezoid_v:
        return "v of " + span;
    case HandleKind::bezier_out:
        return h.graph == GraphKind::velocity
                   ? "speed and influence at key " + std::to_string(h.index) + " (" + span + ")"
                   : "handle 1 of " + span;
    case HandleKind::bezier_in:
        return h.graph == GraphKind::velocity
                   ? "speed and influence at key " + std::to_string(h.index + 1) + " (" + span + ")"
                   : "handle 2 of " + span;
    }
    return "?";
}

bool GraphScene::consistent() const {
    if (spec == nullptr || timing == nullptr) return false;
    if (static_cast<int>(spec->keys.size()) != timing->key_count() ||
        static_cast<int>(spec->spans.size()) != timing->span_count())
        return false;
    for (int i = 0; i < timing->key_count(); ++i)
        if (spec->keys[static_cast<std::size_t>(i)].time != timing->key(i).time) return false;
    return timing->duration() > 0.0;
}

TrapezoidParameter trapezoid_follower(TrapezoidParameter dragged, TrapezoidParameter derived) {
    if (dragged != derived) return derived;
    return dragged == TrapezoidParameter::v ? TrapezoidParameter::t2 : TrapezoidParameter::v;
}

std::vector<PlacedHandle> graph_handles(const GraphScene& s, GraphKind graph) {
    std::vector<PlacedHandle> out;
    if (graph == GraphKind::acceleration || !s.consistent()) return out;
    const KeyedTiming& timing = *s.timing;
    auto add = [&](HandleKind kind, int index, glm::dvec2 at, glm::dvec2 anchor) {
        if (std::isfinite(at.x) && std::isfinite(at.y))
            out.push_back({{graph, kind, index}, at, anchor});
    };
    for (int i = 0; i < timing.span_count(); ++i) {
        const SpanFrame f = span_frame(timing, i);
        const TimingFunction& p = given(s, i);
        const TimingFunction& shown = timing.span_profile(i);
        auto at = [&](double tau, double y) { return glm::dvec2(f.start + tau * f.width, y); };
        if (graph == GraphKind::velocity) {
            switch (p.kind) {
            case ProfileKind::sine_constant: {
                const double plateau = f.speed(evaluate(p.sine_constant, p.sine_constant.k1).v);
                const glm::dvec2 a = at(p.sine_constant.k1, plateau);
                const glm::dvec2 b = at(p.sine_constant.k2, plateau);
                add(HandleKind::sine_k1, i, a, a);
                add(HandleKind::sine_k2, i, b, b);
                break;
            }
            case ProfileKind::trapezoid: {
                const TrapezoidProfile& tp = p.trapezoid;
                const double peak = f.speed(tp.v);
                const glm::dvec2 a = at(tp.t1, peak), b = at(tp.t2, peak);
                const glm::dvec2 c = at(0.5 * (tp.t1 + tp.t2), peak);
                add(HandleKind::trapezoid_t1, i, a, a);
                add(HandleKind::trapezoid_t2, i, b, b);
                add(HandleKind::trapezoid_v, i, c, c);
                break;
            }
            case ProfileKind::cubic_bezier: {
                const CubicBezierProfile& b = shown.cubic_bezier;
                const double v0 = f.speed(start_velocity(shown));
                const double v1 = f.speed(end_velocity(shown));
                add(HandleKind::bezier_out, i, at(b.x1, v0), at(0.0, v0));
                add(HandleKind::bezier_in, i, at(b.x2, v1), at(1.0, v1));
                break;
            }
            default:
                break;
            }
        } else if (p.kind == ProfileKind::cubic_bezier) {
            const CubicBezierProfile& b = shown.cubic_bezier;
            add(HandleKind::bezier_out, i, at(b.x1, f.p0 + b.y1 * f.delta), at(0.0, f.p0));
            add(HandleKind::bezier_in, i, at(b.x2, f.p0 + b.y2 * f.delta), at(1.0, f.p0 + f.delta));
        }
    }
    const double d = timing.duration();
    for (int k = 0; k < timing.key_count(); ++k) {
        const glm::dvec2 at(timing.key(k).time / d,
                            graph == GraphKind::velocity ? 0.0 : timing.key(k).place);
        add(graph == GraphKind::velocity ? HandleKind::key_time : HandleKind::key, k, at, at);
    }
    return out;
}

std::optional<GraphHandle> hit_test(const GraphScene& s, GraphKind graph, glm::dvec2 pointer,
                                    glm::dvec2 tolerance) {
    if (!(tolerance.x > 0.0) || !(tolerance.y > 0.0)) return std::nullopt;
    std::optional<GraphHandle> best;
    double best_d = 1.0;
    std::optional<GraphHandle> best_key;
    double best_key_d = std::numeric_limits<double>::infinity();
    for (const PlacedHandle& h : graph_handles(s, graph)) {
        const bool key = h.handle.kind == HandleKind::key_time || h.handle.kind == HandleKind::key;
        if (!key) {
            if (const double d = distance2(h.at, pointer, tolerance); d <= best_d) {
                best_d = d;
                best = h.handle;
            }
            continue;
        }
        // The first key cannot move in time, and on the velocity graph time is all a key has.
        if (h.handle.kind == HandleKind::key_time && h.handle.index == 0) continue;
        const double d = h.handle.kind == HandleKind::key_time
                             ? std::fabs(h.at.x - pointer.x) / tolerance.x
                             : std::sqrt(distance2(h.at, pointer, tolerance));
        if (d <= 1.0 && d < best_key_d) {
            best_key_d = d;
            best_key = h.handle;
        }
    }
    return best ? best : best_key;
}

GraphDrag drag_handle(const GraphScene& s, const GraphHandle& h, glm::dvec2 to, double duration,
                      DragAxes axes) {
    GraphDrag out;
    if (!s.consistent() || !(duration > 0.0) || !std::isfinite(to.x) || !std::isfinite(to.y))
        return out;
    const bool key = h.kind == HandleKind::key_time || h.kind == HandleKind::key;
    const int limit = key ? s.timing->key_count() : s.timing->span_count();
    if (h.index < 0 || h.index >= limit) return out;
    if (!key) {
        // A span edit only applies to the profile it was made for (the kind may have changed).
        const ProfileKind kind = given(s, h.index).kind;
        const bool fits = (h.kind == HandleKind::sine_k1 || h.kind == HandleKind::sine_k2)
                              ? kind == ProfileKind::sine_constant
                          : (h.kind == HandleKind::bezier_out || h.kind == HandleKind::bezier_in)
                              ? kind == ProfileKind::cubic_bezier
                              : kind == ProfileKind::trapezoid;
        if (!fits) return out;
    }
    switch (h.kind) {
    case HandleKind::key_time:
        return drag_key_time(s, h.index, to.x, duration, std::move(out));
    case HandleKind::key:
        return drag_distance_key(s, h.index, to, duration, axes);
    case HandleKind::sine_k1:
    case HandleKind::sine_k2:
        return drag_sine(s, h, to);
    case HandleKind::trapezoid_t1:
    case HandleKind::trapezoid_t2:
    case HandleKind::trapezoid_v:
        return drag_trapezoid(s, h, to);
    case HandleKind::bezier_out:
    case HandleKind::bezier_in:
        return h.graph == GraphKind::velocity ? drag_bezier_speed(s, h, to, duration)
                                              : drag_bezier_value(s, h, to);
    }
    return out;
}

// -------------------------------------------------------------------------------------------------

void GraphEditor::begin(Document& doc, const GraphScene& scene, const GraphHandle& handle,
                        glm::dvec2 start, glm::dvec2 tolerance) {
    end();
    m_handle = handle;
    m_start = start;
    m_tolerance = tolerance;
    // A key on the distance graph moves along an axis once the pointer has left the press.
    const bool dead_zone = handle.kind == HandleKind::key;
    m_axes = {!dead_zone, !dead_zone};
    m_duration = scene.timing != nullptr ? scene.timing->duration() : 1.0;
    m_readout.clear();
    m_scope = Document::EditScope(doc, "Drag " + describe(handle) + " on the graph");
}

std::optional<StatusMessage> GraphEditor::drag(const GraphScene& scene, glm::dvec2 to) {
    if (!dragging()) return std::nullopt;
    if (!m_axes.time && std::fabs(to.x - m_start.x) > m_tolerance.x) m_axes.time = true;
    if (!m_axes.value && std::fabs(to.y - m_start.y) > m_tolerance.y) m_axes.value = true;
    if (!m_axes.time && !m_axes.value) return std::nullopt;
    const GraphDrag g = drag_handle(scene, m_handle, to, m_duration, m_axes);
    for (const SceneEdit& e : g.edits)
        if (Status s = m_scope.apply(e); !s) return error_message(s.error().describe());
    if (!g.readout.empty()) m_readout = g.readout;
    return g.clamped;
}

bool GraphEditor::end() {
    return m_scope.commit();
}

void GraphEditor::cancel() {
    m_scope.cancel();
}

} // namespace mp
