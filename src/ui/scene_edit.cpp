#include "scene_edit.hpp"

#include "core/format_number.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

namespace {

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

Status check_value(glm::dvec2 v, const std::string& field) {
    for (int axis = 0; axis < 2; ++axis) {
        const double x = v[axis];
        if (!std::isfinite(x) || std::abs(x) > max_edit_coordinate)
            return Error{"", field + "/" + std::to_string(axis),
                         "must be a finite number within +-" + format_number(max_edit_coordinate) +
                             ", got " + format_number(x)};
    }
    return Status::ok();
}

Status check_index(const CurveSpec& c, int index, const char* what) {
    if (index < 0 || index >= static_cast<int>(c.points.size()))
        return Error{"", "/curve/points",
                     std::string("no ") + what + " " + std::to_string(index) + " (the curve has " +
                         std::to_string(c.points.size()) + " points)"};
    return Status::ok();
}

SceneChange points_changed(int first, int last) {
    return {{first, last}, false, false};
}
SceneChange curve_changed() {
    return {{}, true, false};
}

} // namespace

void SceneChange::merge(const SceneChange& other) {
    if (points.empty())
        points = other.points;
    else if (!other.points.empty())
        points = {std::min(points.first, other.points.first),
                  std::max(points.last, other.points.last)};
    curve = curve || other.curve;
    look = look || other.look;
    if (other.motion) {
        if (!motion) {
            key = other.key;
            span = other.span;
        } else if (key != other.key || span != other.span) {
            key = -1; // two different keys or spans, or a key and a span: rebuild the timing
            span = -1;
        }
    }
    motion = motion || other.motion;
}

SegmentRange segments_touched_by_points(const CurveSpec& spec, PointRange points) {
    if (points.empty()) return {};
    // segments_touched_by_point is monotone in the point index, so the run's ends bound it.
    const SegmentRange a = segments_touched_by_point(spec, points.first);
    const SegmentRange b = segments_touched_by_point(spec, points.last);
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.first, b.first), std::max(a.last, b.last)};
}

Expected<SceneChange> apply_edit(Scene& scene, const SceneEdit& edit) {
    CurveSpec& c = scene.curve;
    const int n = static_cast<int>(c.points.size());
    return std::visit(
        Overloaded{
            [&](const MovePoints& e) -> Expected<SceneChange> {
                const int count = static_cast<int>(e.positions.size());
                if (count == 0) return SceneChange{};
                if (e.first < 0 || e.first + count > n)
                    return Error{"", "/curve/points",
                                 "points " + std::to_string(e.first) + " .. " +
                                     std::to_string(e.first + count - 1) + " do not exist"};
                for (int i = 0; i < count; ++i)
                    if (Status s = check_value(e.positions[static_cast<std::size_t>(i)],
                                               "/curve/points/" + std::to_string(e.first + i));
                        !s)
                        return s.error();
                const PointRange all = move_points(c, e.first, e.positions);
                return points_changed(all.first, all.last);
            },
            [&](const SetTangent& e) -> Expected<SceneChange> {
                if (Status s = check_index(c, e.index, "point"); !s) return s.error();
                if (!tangents_in_step(c))
                    return Error{"", "/curve/tangents", "the curve has no tangents to set"};
                const char* field =
                    e.side == TangentSide::out ? "/curve/tangents/" : "/curve/tangents_in/";
                if (Status s = check_value(e.tangent, field + std::to_string(e.index)); !s)
                    return s.error();
                const bool had_in = c.tangents_in.size() == c.points.size();
                set_hermite_tangent(c, e.index, e.tangent, e.side);
                // A free point's first own in tangent stores them all (still the same values).
                if (!had_in && !c.tangents_in.empty()) return curve_changed();
                return points_changed(e.index, e.index);
            },
            [&](const ResetTangent& e) -> Expected<SceneChange> {
                if (Status s = check_index(c, e.index, "point"); !s) return s.error();
                if (!tangents_in_step(c))
                    return Error{"", "/curve/tangents", "the curve has no tangents to reset"};
                // Auto at one point needs only its neighbours (O(1), not all defaults).
                if (c.kind == CurveKind::hermite || handle_types_stored(c)) {
                    const bool had_types = handle_types_stored(c);
                    set_handle_type(c, {e.index, e.index}, HandleType::automatic);
                    if (!had_types) return curve_changed();
                } else {
                    // Tangents kept for a later Hermite life: just the default value.
                    c.tangents[static_cast<std::size_t>(e.index)] = auto_tangent(c.points, e.index);
                    if (!c.tangents_in.empty())
                        c.tangents_in[static_cast<std::size_t>(e.index)] =
                            c.tangents[static_cast<std::size_t>(e.index)];
                }
                return points_changed(e.index, e.index);
            },
            [&](const ResetTangents&) -> Expected<SceneChange> {
                c.tangents = default_hermite_tangents(c.points);
                c.tangents_in.clear();
                c.handle_types.assign(c.points.size(), HandleType::automatic);
                return curve_changed();
            },
            [&](const SetHandleTypes& e) -> Expected<SceneChange> {
                if (e.points.empty()) return SceneChange{};
                if (Status s = check_index(c, e.points.first, "point"); !s) return s.error();
                if (Status s = check_index(c, e.points.last, "point"); !s) return s.error();
                if (c.kind != CurveKind::bezier && c.kind != CurveKind::hermite)
                    return Error{"", "/curve/handle_types",
                                 "only Bezier anchors and Hermite points have handle types"};
                if (c.kind == CurveKind::hermite && !tangents_in_step(c))
                    return Error{"", "/curve/tangents", "the curve has no tangents to set"};
                // Types, tangents_in and the handles may all change: the curve is rebuilt whole
                // (a menu choice, not a drag).
                set_handle_type(c, e.points, e.type);
                return curve_changed();
            },
            [&](const AppendPoint& e) -> Expected<SceneChange> {
                if (Status s = check_value(e.position, "/curve/points/" + std::to_string(n)); !s)
                    return s.error();
                if (n >= static_cast<int>(max_control_points))
                    return Error{"", "/curve/points",
                                 "the curve already has the limit of " +
                                     std::to_string(max_control_points) + " points"};
                append_point(c, e.position);
                return curve_changed();
            },
            [&](const InsertPoint& e) -> Expected<SceneChange> {
                if (e.at.segment < 0 || e.at.segment >= segment_count(c))
                    return Error{"", "/curve/points",
                                 "no segment " + std::to_string(e.at.segment) + " to insert on"};
                if (n + 3 > static_cast<int>(max_control_points))
                    return Error{"", "/curve/points",
                                 "the curve already has the limit of " +
                                     std::to_string(max_control_points) + " points"};
                insert_at(c, e.at);
                return curve_changed();
            },
            [&](const DeletePoint& e) -> Expected<SceneChange> {
                if (Status s = check_index(c, e.index, "point"); !s) return s.error();
                const std::optional<PointRange> range = deletion_range(c, e.index);
                if (!range)
                    return Error{"", "/curve/points/" + std::to_string(e.index),
                                 "a Bezier handle cannot be removed on its own"};
                erase_points(c, *range);
                return curve_changed();
            },
            [&](const ReplaceTail& e) -> Expected<SceneChange> {
                if (e.first < 0 || e.first > n)
                    return Error{"", "/curve/points",
                                 "no point " + std::to_string(e.first) + " to replace from"};
                for (std::size_t i = 0; i < e.points.size(); ++i)
                    if (Status s = check_value(e.points[i],
                                               "/curve/points/" + std::to_string(e.first + i));
                        !s)
                        return s.error();
                const bool with_tangents =
                    !c.tangents.empty() && c.tangents.size() == c.points.size();
                c.points.resize(static_cast<std::size_t>(e.first));
                c.points.insert(c.points.end(), e.points.begin(), e.points.end());
                if (with_tangents) c.tangents.resize(c.points.size(), glm::dvec2(0.0));
                if (!c.tangents_in.empty()) c.tangents_in.resize(c.points.size(), glm::dvec2(0.0));
                if (!c.handle_types.empty()) {
                    // The pen's new tail has the types its geometry shows (a dragged anchor's
                    // mirrored handles: mirrored; a clicked corner: free).
                    c.handle_types.resize(c.points.size(), HandleType::free);
                    for (std::size_t i = static_cast<std::size_t>(e.first); i < c.points.size();
                         ++i)
                        c.handle_types[i] = inferred_handle_type(c, static_cast<int>(i));
                }
                return curve_changed();
            },
            [&](const ClearPoints&) -> Expected<SceneChange> {
                c.points.clear();
                c.tangents.clear();
                c.tangents_in.clear();
                c.handle_types.clear();
                return curve_changed();
            },
            [&](const SetCurveKind& e) -> Expected<SceneChange> {
                c.kind = e.kind;
                if (e.kind == CurveKind::hermite && c.tangents.size() != c.points.size()) {
                    c.tangents = default_hermite_tangents(c.points);
                    c.tangents_in.clear();
                    // The defaults are the auto tangents: they follow the points from now on.
                    if (!c.points.empty())
                        c.handle_types.assign(c.points.size(), HandleType::automatic);
                }
                return curve_changed();
            },
            [&](const SetAlpha& e) -> Expected<SceneChange> {
                if (!std::isfinite(e.alpha) || e.alpha < 0.0 || e.alpha > 1.0)
                    return Error{"", "/curve/alpha",
                                 "must be between 0 (uniform) and 1 (chordal), got " +
                                     format_number(e.alpha)};
                c.alpha = e.alpha;
                return curve_changed();
            },
            [&](const SetMotion& e) -> Expected<SceneChange> {
                Scene probe;
                probe.motion = e.motion;
                if (Status s = validate(probe); !s) return s.error();
                scene.motion = e.motion;
                return SceneChange{{}, false, true};
            },
            [&](const SetCurve& e) -> Expected<SceneChange> {
                Scene probe = scene;
                probe.curve = e.curve;
                if (Status s = validate(probe); !s) return s.error();
                c = e.curve;
                return curve_changed();
            },
            [&](const SetObject& e) -> Expected<SceneChange> {
                if (Status s = validate_moving_object(e.object); !s) return s.error();
                scene.object = e.object;
                SceneChange change;
                change.look = true;
                return change;
            },
            [&](const SetReferenceImage& e) -> Expected<SceneChange> {
                if (e.image)
                    if (Status s = validate_reference_image(*e.image); !s) return s.error();
                scene.reference_image = e.image;
                SceneChange change;
                change.look = true;
                return change;
            },
            [&](const AddKey& e) { return apply_key_edit(scene, e); },
            [&](const RetimeKey& e) { return apply_key_edit(scene, e); },
            [&](const MoveKeyPlace& e) { return apply_key_edit(scene, e); },
            [&](const SetKeySmooth& e) { return apply_key_edit(scene, e); },
            [&](const DeleteKey& e) { return apply_key_edit(scene, e); },
            [&](const SetSpan& e) { return apply_key_edit(scene, e); },
        },
        edit);
}

} // namespace mp
