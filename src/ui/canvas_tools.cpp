#include "canvas_tools.hpp"

#include "core/format_number.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mp {

namespace {

std::string fmt_point(glm::dvec2 p) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "(" + string.
    std::string out = "(";
    out += format_readable(p.x);
    out += ", ";
    out += format_readable(p.y);
    out += ")";
    return out;
}

glm::dvec2 clamp_coordinates(glm::dvec2 p) {
    return glm::clamp(p, glm::dvec2(-max_edit_coordinate), glm::dvec2(max_edit_coordinate));
}

// A pointer position carries float noise (ImGui's mouse is float): -269.5999755859375 where the
// user meant -269.6. Positions placed with the mouse are rounded to a decimal step of at most a
// twentieth of a pixel, which no one can see and which keeps saved files readable.
double decimal_step(const ViewTransform& view) {
    return std::pow(10.0, std::floor(std::log10(0.05 / view.pixels_per_unit)));
}
glm::dvec2 tidy(glm::dvec2 p, double step) {
    // Dividing by the exact integer 1/step gives the double nearest the decimal (-69.6), where
    // multiplying by the inexact step would not (-69.60000000000001).
    if (step < 1.0) {
        const double inverse = std::round(1.0 / step);
        return clamp_coordinates(glm::round(p * inverse) / inverse);
    }
    return clamp_coordinates(glm::round(p / step) * step);
}

// Distance from `p` to the segment [a, b] and the parameter of the closest point on it.
double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double* along) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    double f = len2 > 0.0 ? glm::dot(p - a, ab) / len2 : 0.0;
    f = std::clamp(f, 0.0, 1.0);
    *along = f;
    return glm::length(p - (a + f * ab));
}

// The Bezier control points of a power-basis cubic: the segment lies in their convex hull, so
// their bounding box rejects far segments without sampling.
void bezier_hull(const CubicSegment& s, glm::dvec2 out[4]) {
    out[0] = s.d;
    out[1] = s.d + s.c / 3.0;
    out[2] = s.d + (2.0 * s.c + s.b) / 3.0;
    out[3] = s.a + s.b + s.c + s.d;
}

// Alt-drag: the pair of handles (Bezier) or tangents (Hermite) at `index` breaks, the point
// becomes free, in the gesture's own undo step. Returns the words the done message starts with.
std::string break_pair(const Document& doc, Document::EditScope& edit, int index) {
    const CurveSpec& c = doc.scene().curve;
    if (c.kind != CurveKind::bezier && c.kind != CurveKind::hermite) return {};
    const int owner = handle_type_owner(c, index);
    if (owner < 0 || owner >= static_cast<int>(c.points.size()) ||
        handle_type(c, owner) == HandleType::free)
        return {};
    if (!edit.apply(SetHandleTypes{{index, index}, HandleType::free})) return {};
    return "Point " + std::to_string(owner) + " free; ";
}

const char* role_name(BezierRole role) {
    return role == BezierRole::anchor       ? "anchor "
           : role == BezierRole::handle_out ? "out handle "
                                            : "in handle ";
}

} // namespace

std::string next_step_advice(const CurveSpec& spec) {
    const int n = static_cast<int>(spec.points.size());
    switch (spec.kind) {
    case CurveKind::linear:
    case CurveKind::catmull_rom: {
        const char* name = spec.kind == CurveKind::linear ? "Linear" : "Catmull-Rom";
        if (n == 0) return std::string(name) + ": click on the canvas to place the first point";
        if (n == 1) return std::string(name) + ": click to place the next point (a path needs two)";
        return std::string(name) +
               ": click empty space to append, click the curve to insert, drag a point to move "
               "it, right-click to delete; then press Play";
    }
    case CurveKind::hermite:
        if (n == 0) return "Hermite: click the start point";
        if (n == 1) return "Hermite: click the end point";
        return "Hermite: drag from a point to set its tangent (Shift+drag moves the point); "
               "click to add more points";
    case CurveKind::bezier: {
        if (n == 0)
            return "Bezier: click to place the first anchor, or click-drag to pull out its handle";
        const int more = 3 - (n - 1) % 3;
        const std::string count =
            std::to_string(more) + (more == 1 ? " more point" : " more points");
        const char* next = n % 3 == 0   ? "the next click is an anchor"
                           : n % 3 == 1 ? "the next click is the anchor's out handle"
                                        : "the next click is the next anchor's in handle";
        return "Bezier: " + count + " complete the next segment (" + next +
               "; click-drag places a smooth anchor with mirrored handles)";
    }
    }
    return {};
}

StatusMessage delete_point(Document& doc, int index) {
    const CurveSpec& c = doc.scene().curve;
    const int n = static_cast<int>(c.points.size());
    if (index < 0 || index >= n) return warning_message("No point selected to delete");
    const std::optional<PointRange> range = deletion_range(c, index);
    if (!range)
        return warning_message("Bezier: a handle cannot be removed on its own",
                               "Delete its anchor instead (removes the anchor and its handles)");
    const bool anchor_with_handles = range->last > range->first;
    const std::string what = anchor_with_handles ? "anchor " : "point ";
    if (Expected<bool> r = doc.apply("Delete " + what + std::to_string(index), DeletePoint{index});
        !r)
        return warning_message("Cannot delete: " + r.error().describe());
    if (anchor_with_handles)
        return info_message("Deleted anchor " + std::to_string(index) + " and its handles");
    return info_message("Deleted point " + std::to_string(index));
}

// -------------------------------------------------------------------------------------------------
// Hit testing

CanvasHit CanvasTools::hit_test(const Scene& scene, const ViewTransform& view, glm::dvec2 mouse,
                                double pixel_scale, const Curve* curve) const {
    CanvasHit hit;
    const CurveSpec& c = scene.curve;
    const double radius = point_hit_radius * pixel_scale;
    double best = radius;
    for (int i = static_cast<int>(c.points.size()) - 1; i >= 0; --i) {
        const double d = glm::length(view.to_pixels(c.points[static_cast<std::size_t>(i)]) - mouse);
        if (d < best) {
            best = d;
            hit = {CanvasHit::Kind::point, i, 0.0, c.points[static_cast<std::size_t>(i)]};
        }
    }
    if (c.kind == CurveKind::hermite && tangents_in_step(c)) {
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            const auto consider = [&](glm::dvec2 tangent, TangentSide side) {
                if (tangent == glm::dvec2(0.0)) return; // its handle is the point itself
                const glm::dvec2 tip = c.points[i] + tangent * m_tangent_scale;
                const double d = glm::length(view.to_pixels(tip) - mouse);
                if (d < best) {
                    best = d;
                    hit = {CanvasHit::Kind::tangent_handle, static_cast<int>(i), 0.0, tip, side};
                }
            };
            const int index = static_cast<int>(i);
            consider(c.tangents[i], TangentSide::out);
            if (hermite_in_handle_shown(c, index))
                consider(-hermite_in_tangent(c, index), TangentSide::in);
        }
    }
    if (hit.kind != CanvasHit::Kind::none || curve == nullptr) return hit;
    if (curve->segment_count() != segment_count(c)) return hit;

    // Curve: sample each segment that can be within reach; pieces are short enough (a few pixels
    // on screen for any sane zoom) that projecting onto the sampled chord is exact to the pixel.
    constexpr int samples = 32;
    const double reach = curve_hit_radius * pixel_scale;
    double best_d = reach;
    for (int si = 0; si < curve->segment_count(); ++si) {
        const CubicSegment& seg = curve->segment(si);
        glm::dvec2 hull[4];
        bezier_hull(seg, hull);
        glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
        for (const glm::dvec2& q : hull) {
            const glm::dvec2 px = view.to_pixels(q);
            lo = glm::min(lo, px);
            hi = glm::max(hi, px);
        }
        if (mouse.x < lo.x - reach || mouse.x > hi.x + reach || mouse.y < lo.y - reach ||
            mouse.y > hi.y + reach)
            continue;
        glm::dvec2 prev = view.to_pixels(seg.position(0.0));
        for (int k = 1; k <= samples; ++k) {
            const double u1 = static_cast<double>(k) / samples;
            const glm::dvec2 next = view.to_pixels(seg.position(u1));
            double along = 0.0;
            const double d = distance_to_segment(mouse, prev, next, &along);
            if (d < best_d) {
                best_d = d;
                const double u = (k - 1 + along) / samples;
                hit = {CanvasHit::Kind::curve, si, u, seg.position(u)};
            }
            prev = next;
        }
    }
    return hit;
}

int CanvasTools::hovered_point() const {
    if (m_hover.kind == CanvasHit::Kind::point || m_hover.kind == CanvasHit::Kind::tangent_handle)
        return m_hover.index;
    return -1;
}

int CanvasTools::active_tangent() const {
    if (const auto* g = std::get_if<gesture::MoveTangent>(&m_gesture)) return g->index;
    return -1;
}

TangentSide CanvasTools::active_tangent_side() const {
    if (const auto* g = std::get_if<gesture::MoveTangent>(&m_gesture)) return g->side;
    return TangentSide::out;
}

void CanvasTools::on_document_changed(const Document& doc) {
    // A gesture still open ends here; its scope closes (after a reset or undo the document has
    // no edit open, so that records nothing).
    m_gesture = gesture::Idle{};
    m_hover = {};
    if (m_selected >= static_cast<int>(doc.scene().curve.points.size())) m_selected = -1;
}

std::optional<StatusMessage> CanvasTools::delete_selected(Document& doc) {
    if (m_selected < 0) return warning_message("No point selected", "Click a point to select it");
    StatusMessage m = delete_point(doc, m_selected);
    if (m.severity == Severity::info) m_selected = -1;
    return m;
}

bool has_handle_types(const CurveSpec& spec) {
    return (spec.kind == CurveKind::bezier || spec.kind == CurveKind::hermite) &&
           !spec.points.empty();
}

std::optional<StatusMessage> handle_type_refusal(const CurveSpec& spec, int index) {
    if (!has_handle_types(spec))
        return warning_message("Handle types are for Bezier anchors and Hermite points",
                               "Switch the curve to Bezier (3) or Hermite (4)");
    if (index < 0 || index >= static_cast<int>(spec.points.size()))
        return warning_message("No point selected", "Click a point, then press V");
    return std::nullopt;
}

StatusMessage set_point_handle_type(Document& doc, int index, HandleType type) {
    const CurveSpec& c = doc.scene().curve;
    if (auto refused = handle_type_refusal(c, index)) return std::move(*refused);
    const int owner = handle_type_owner(c, index);
    if (owner < 0 || owner >= static_cast<int>(c.points.size()))
        return warning_message("This handle has no anchor yet",
                               "Place the next anchor first, then set its type");
    const std::string what =
        (c.kind == CurveKind::bezier ? "anchor " : "point ") + std::to_string(owner);
    if (Expected<bool> r = doc.apply(std::string("Handle type: ") + handle_type_label(type),
                                     SetHandleTypes{{index, index}, type});
        !r)
        return warning_message("Cannot set the handle type: " + r.error().describe());
    return info_message(std::string(handle_type_label(type)) + " handles at " + what);
}

std::optional<StatusMessage> CanvasTools::set_selected_handle_type(Document& doc, HandleType type) {
    if (dragging()) return std::nullopt;
    return set_point_handle_type(doc, m_selected, type);
}

void CanvasTools::cancel() {
    // Escape: the scene goes back to how it was at the press, and so does the selection (a point
    // the gesture added is gone, so selecting it would point at nothing or at another point).
    std::visit(
        [this](auto& g) {
            if constexpr (requires { g.edit; }) {
                g.edit.cancel();
                m_selected = g.selected_before;
            }
        },
        m_gesture);
    m_gesture = gesture::Idle{};
}

// -------------------------------------------------------------------------------------------------
// Frame update

CanvasTools::Result CanvasTools::update(Document& doc, ViewTransform& view, const CanvasInput& in,
                                        const Curve* curve) {
    Result result;
    if (!in.space_down) m_space_panned = false;

    if (dragging() && in.escape_pressed) {
        const bool edits = !std::holds_alternative<gesture::Pan>(m_gesture);
        cancel();
        if (m_selected >= static_cast<int>(doc.scene().curve.points.size())) m_selected = -1;
        if (edits) result.message = info_message("Cancelled");
        return result;
    }

    if (!dragging() && in.hovered) {
        if (in.wheel != 0.0) {
            // Zoom is bounded so scene <-> pixel maps stay well conditioned at any point.
            const double factor = std::pow(1.15, in.wheel);
            ViewTransform z = view.zoomed_at(in.mouse, factor);
            if (z.pixels_per_unit >= 1e-6 && z.pixels_per_unit <= 1e6) view = z;
            result.view_changed = true;
        }
        if (in.middle_pressed || (in.left_pressed && in.space_down)) {
            m_gesture = gesture::Pan{in.middle_pressed, in.mouse};
        } else if (in.left_pressed) {
            press(doc, view, in, curve, result);
        } else if (in.right_pressed) {
            const CanvasHit hit = hit_test(doc.scene(), view, in.mouse, in.pixel_scale, nullptr);
            if (hit.kind == CanvasHit::Kind::tangent_handle) {
                // The arrow's tip: back to the default tangent, the point stays.
                if (doc.apply("Reset tangent " + std::to_string(hit.index),
                              ResetTangent{hit.index})) {
                    result.edit_committed = true;
                    result.message = info_message("Reset the tangent of point " +
                                                  std::to_string(hit.index) + " to the default");
                }
            } else if (hit.kind == CanvasHit::Kind::point) {
                StatusMessage m = delete_point(doc, hit.index);
                if (m.severity == Severity::info) {
                    m_selected = -1;
                    result.edit_committed = true;
                }
                result.message = std::move(m);
            } else {
                m_selected = -1;
            }
        }
    }

    if (!dragging() && in.delete_pressed && m_selected >= 0) {
        result.message = delete_selected(doc);
        result.edit_committed = result.message->severity == Severity::info;
    }

    if (dragging()) {
        const auto* pan = std::get_if<gesture::Pan>(&m_gesture);
        const bool held = pan != nullptr && pan->with_middle ? in.middle_down : in.left_down;
        if (held && !in.left_released) {
            drag(doc, view, in);
            if (pan != nullptr) result.view_changed = true;
        } else {
            if (pan == nullptr) drag(doc, view, in);
            release(doc, result);
        }
    }

    if (!dragging() && in.hovered) {
        m_hover = hit_test(doc.scene(), view, in.mouse, in.pixel_scale, nullptr);
    } else if (!in.hovered && !dragging()) {
        m_hover = {};
    }
    return result;
}

void CanvasTools::press(Document& doc, const ViewTransform& view, const CanvasInput& in,
                        const Curve* curve, Result& result) {
    const CurveSpec& c = doc.scene().curve;
    const double step = decimal_step(view);
    const glm::dvec2 at = tidy(view.to_scene(in.mouse), step);
    CanvasHit hit =
        hit_test(doc.scene(), view, in.mouse, in.pixel_scale, in.ctrl ? nullptr : curve);
    if (in.ctrl && hit.kind == CanvasHit::Kind::curve) hit = {};
    const int selected_before = m_selected;

    switch (hit.kind) {
    case CanvasHit::Kind::tangent_handle: {
        const std::string i = std::to_string(hit.index);
        m_selected = hit.index;
        const char* what = hit.side == TangentSide::out ? "tangent" : "in tangent";
        Document::EditScope edit(doc, std::string("Set ") + what + " of point " + i);
        std::string done = std::string("Set the ") + what + " of point " + i;
        if (in.alt) done = break_pair(doc, edit, hit.index) + done;
        m_gesture = gesture::MoveTangent{hit.index,       hit.position - at, done,
                                         selected_before, std::move(edit),   hit.side};
        return;
    }
    case CanvasHit::Kind::point: {
        const bool pull = c.kind == CurveKind::hermite && !in.shift && tangents_in_step(c);
        const std::string i = std::to_string(hit.index);
        m_selected = hit.index;
        m_gesture = gesture::PressOnPoint{
            hit.index,
            in.mouse,
            hit.position - at,
            pull,
            selected_before,
            Document::EditScope(doc, (pull ? "Set tangent of point " : "Move point ") + i)};
        return;
    }
    case CanvasHit::Kind::curve: {
        Document::EditScope edit(doc, "Insert point");
        if (!edit.apply(InsertPoint{{hit.index, hit.u}})) return;
        const CurveSpec& now = doc.scene().curve;
        // The new point: the one after the segment's start, or the new Bezier anchor.
        const int index = c.kind == CurveKind::bezier ? 3 * hit.index + 3 : hit.index + 1;
        const std::string done =
            "Inserted point " + std::to_string(index) + " on segment " + std::to_string(hit.index);
        m_selected = index;
        // The insert is the edit; any drag just positions the new point.
        m_gesture = gesture::MovePoint{index,    drag_base(now, index), in.mouse,
                                       in.mouse, hit.position - at,     done,
                                       false,    selected_before,       std::move(edit)};
        result.message = info_message(done);
        return;
    }
    case CanvasHit::Kind::none:
        break;
    }

    // Empty canvas: append.
    const int index = static_cast<int>(c.points.size());
    const glm::dvec2 last = c.points.empty() ? glm::dvec2(0.0) : c.points.back();
    const bool pen = c.kind == CurveKind::bezier;
    Document::EditScope edit(doc, pen ? "Add Bezier point" : "Add point");
    if (Status s = edit.apply(AppendPoint{at}); !s) {
        edit.cancel();
        result.message = warning_message("Cannot add a point: " + s.error().message);
        return;
    }
    m_selected = index;
    const std::string done = "Added point " + std::to_string(index) + " at " + fmt_point(at);
    if (pen) {
        // The pen waits for the drag threshold before it turns the click into a smooth anchor.
        m_gesture =
            gesture::BezierPen{index, last, at, in.mouse, false, selected_before, std::move(edit)};
    } else {
        // The other kinds' new point simply follows the pointer.
        m_gesture = gesture::MovePoint{index,           drag_base(doc.scene().curve, index),
                                       in.mouse,        in.mouse,
                                       glm::dvec2(0.0), done,
                                       false,           selected_before,
                                       std::move(edit)};
    }
    result.message = info_message(done);
}

void CanvasTools::drag(Document& doc, ViewTransform& view, const CanvasInput& in) {
    if (auto* pan = std::get_if<gesture::Pan>(&m_gesture)) {
        const glm::dvec2 delta = in.mouse - pan->last_px;
        if (delta != glm::dvec2(0.0)) {
            view = view.panned(delta);
            view.center = clamp_coordinates(view.center);
            if (in.space_down) m_space_panned = true;
        }
        pan->last_px = in.mouse;
        return;
    }
    m_step = decimal_step(view);
    const glm::dvec2 at = tidy(view.to_scene(in.mouse), m_step);
    const auto past_threshold = [&](glm::dvec2 press_px) {
        return glm::length(in.mouse - press_px) > drag_threshold * in.pixel_scale;
    };

    if (auto* g = std::get_if<gesture::PressOnPoint>(&m_gesture)) {
        if (!past_threshold(g->press_px)) return;
        gesture::PressOnPoint p = std::move(*g);
        const std::string i = std::to_string(p.index);
        // Alt breaks the pair: the point (Bezier: the anchor) becomes free before it is dragged.
        const std::string broke = in.alt ? break_pair(doc, p.edit, p.index) : std::string();
        if (p.hermite_pull) {
            // The arrow's tip follows the pointer from the point.
            m_gesture = gesture::MoveTangent{p.index, glm::dvec2(0.0),
                                             broke + "Set the tangent of point " + i,
                                             p.selected_before, std::move(p.edit)};
        } else {
            m_gesture = gesture::MovePoint{p.index,
                                           drag_base(doc.scene().curve, p.index),
                                           p.press_px,
                                           p.press_px,
                                           p.grab_offset,
                                           broke + "Moved point " + i,
                                           true,
                                           p.selected_before,
                                           std::move(p.edit)};
        }
        drag(doc, view, in);
        return;
    }
    if (auto* g = std::get_if<gesture::MovePoint>(&m_gesture)) {
        if (in.mouse == g->last_px && !past_threshold(g->press_px)) return;
        g->last_px = in.mouse;
        const CurveSpec& c = doc.scene().curve;
        if (g->index < 0 || g->index >= static_cast<int>(c.points.size())) return;
        PointsWrite w = drag_point(c, g->base, tidy(at + g->grab_offset, m_step), in.alt);
        (void)g->edit.apply(MovePoints{w.first, std::move(w.positions)});
        return;
    }
    if (auto* g = std::get_if<gesture::MoveTangent>(&m_gesture)) {
        const CurveSpec& c = doc.scene().curve;
        if (g->index < 0 || g->index >= static_cast<int>(c.points.size()) || !tangents_in_step(c))
            return;
        const glm::dvec2 tip = tidy(at + g->grab_offset, m_step);
        const glm::dvec2 p = c.points[static_cast<std::size_t>(g->index)];
        // The in handle sits at P - T_in * scale: the in tangent points from it to P.
        const double sign = g->side == TangentSide::out ? 1.0 : -1.0;
        (void)g->edit.apply(
            SetTangent{g->index, tidy(sign * (tip - p) / m_tangent_scale, m_step), g->side});
        return;
    }
    if (auto* g = std::get_if<gesture::BezierPen>(&m_gesture)) {
        if (!g->moved && !past_threshold(g->press_px)) return;
        g->moved = true;
        // Re-applied from the base every frame, so the joint at the new anchor is C1 whatever
        // the pointer does.
        const int first = std::max(g->base_count - 1, 0);
        (void)g->edit.apply(
            ReplaceTail{first, bezier_pen_tail(g->base_count, g->last, g->anchor, at)});
        m_selected = static_cast<int>(doc.scene().curve.points.size()) - 2;
        return;
    }
}

void CanvasTools::release(Document& doc, Result& result) {
    Gesture was = std::exchange(m_gesture, gesture::Idle{});
    if (std::holds_alternative<gesture::Pan>(was)) return;
    const CurveSpec& c = doc.scene().curve;
    const auto changed_by = [&](Document::EditScope& edit) {
        const bool changed = edit.commit();
        result.edit_committed = changed;
        return changed;
    };
    if (auto* g = std::get_if<gesture::PressOnPoint>(&was)) {
        if (!changed_by(g->edit))
            result.message = info_message("Selected point " + std::to_string(g->index));
        return;
    }
    if (auto* g = std::get_if<gesture::MovePoint>(&was)) {
        if (!changed_by(g->edit)) return;
        std::string text = g->done_text;
        if (g->report_position && g->index < static_cast<int>(c.points.size()))
            text += " to " + fmt_point(c.points[static_cast<std::size_t>(g->index)]);
        result.message = info_message(text);
        return;
    }
    if (auto* g = std::get_if<gesture::MoveTangent>(&was)) {
        if (!changed_by(g->edit)) return;
        std::string text = g->done_text;
        if (g->index < static_cast<int>(c.tangents.size()))
            text += ": " + fmt_point(g->side == TangentSide::out ? hermite_out_tangent(c, g->index)
                                                                 : hermite_in_tangent(c, g->index));
        result.message = info_message(text);
        return;
    }
    if (auto* g = std::get_if<gesture::BezierPen>(&was)) {
        if (!changed_by(g->edit)) return;
        if (g->moved) {
            result.message = info_message("Bezier: smooth anchor " + std::to_string(m_selected) +
                                          " with mirrored handles (C1 joint)");
            return;
        }
        const int k = static_cast<int>(c.points.size()) - 1;
        const BezierRole role = bezier_role(k);
        std::string text = std::string("Bezier: placed ") + role_name(role) + std::to_string(k);
        if (role == BezierRole::anchor && k > 0)
            text += " (segment " + std::to_string(k / 3 - 1) + " complete)";
        result.message = info_message(text);
    }
}

} // namespace mp
