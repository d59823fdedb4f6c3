#include "canvas_tools.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mp {

namespace {

std::string fmt_point(glm::dvec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g)", p.x, p.y);
    return buf;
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

// Tangents are kept in step with the points when the curve is Hermite, or when it has some
// (kept from an earlier Hermite life, so switching back finds them). A curve that never had
// tangents gets none, so switching to Hermite later makes the finite-difference defaults.
bool tangents_in_step(const CurveSpec& c) {
    return c.tangents.size() == c.points.size() &&
           (c.kind == CurveKind::hermite || !c.tangents.empty());
}

// The Bezier control points of a power-basis cubic: the segment lies in their convex hull, so
// their bounding box rejects far segments without sampling.
void bezier_hull(const CubicSegment& s, glm::dvec2 out[4]) {
    out[0] = s.d;
    out[1] = s.d + s.c / 3.0;
    out[2] = s.d + (2.0 * s.c + s.b) / 3.0;
    out[3] = s.a + s.b + s.c + s.d;
}

} // namespace

BezierRole bezier_role(int index) {
    switch (index % 3) {
    case 0:
        return BezierRole::anchor;
    case 1:
        return BezierRole::handle_out;
    default:
        return BezierRole::handle_in;
    }
}

std::vector<glm::dvec2> default_hermite_tangents(const std::vector<glm::dvec2>& points) {
    const std::size_t n = points.size();
    std::vector<glm::dvec2> t(n, glm::dvec2(0.0));
    if (n < 2) return t;
    t.front() = points[1] - points[0];
    t.back() = points[n - 1] - points[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i)
        t[i] = 0.5 * (points[i + 1] - points[i - 1]);
    return t;
}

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

    if (c.kind == CurveKind::bezier && index != n - 1) {
        if (bezier_role(index) != BezierRole::anchor) {
            return warning_message(
                "Bezier: a handle cannot be removed on its own",
                "Delete its anchor instead (removes the anchor and its handles)");
        }
        // Remove the anchor with the handles that belong to it so every later point keeps its
        // role: the first anchor takes the next in handle along, the last the previous out handle.
        const int last_anchor = 3 * ((n - 1) / 3);
        int first = index - 1, last = index + 1;
        if (index == 0)
            first = 0, last = 2;
        else if (index == last_anchor)
            first = index - 2, last = index;
        last = std::min(last, n - 1);
        doc.apply("Delete anchor " + std::to_string(index), [&](Scene& s) {
            auto& p = s.curve.points;
            const bool with_tangents = tangents_in_step(s.curve);
            p.erase(p.begin() + first, p.begin() + last + 1);
            if (with_tangents)
                s.curve.tangents.erase(s.curve.tangents.begin() + first,
                                       s.curve.tangents.begin() + last + 1);
        });
        return info_message("Deleted anchor " + std::to_string(index) + " and its handles");
    }
    doc.apply("Delete point " + std::to_string(index), [&](Scene& s) {
        const bool with_tangents = tangents_in_step(s.curve);
        s.curve.points.erase(s.curve.points.begin() + index);
        if (with_tangents) s.curve.tangents.erase(s.curve.tangents.begin() + index);
    });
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
            if (c.tangents[i] == glm::dvec2(0.0)) continue; // its handle is the point itself
            const glm::dvec2 tip = c.points[i] + c.tangents[i] * m_tangent_scale;
            const double d = glm::length(view.to_pixels(tip) - mouse);
            if (d < best) {
                best = d;
                hit = {CanvasHit::Kind::tangent_handle, static_cast<int>(i), 0.0, tip};
            }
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

void CanvasTools::on_document_changed(const Document& doc) {
    m_drag = Drag::none;
    m_hover = {};
    if (m_selected >= static_cast<int>(doc.scene().curve.points.size())) m_selected = -1;
}

std::optional<StatusMessage> CanvasTools::delete_selected(Document& doc) {
    if (m_selected < 0) return warning_message("No point selected", "Click a point to select it");
    StatusMessage m = delete_point(doc, m_selected);
    if (m.severity == Severity::info) m_selected = -1;
    return m;
}

// -------------------------------------------------------------------------------------------------
// Frame update

CanvasTools::Result CanvasTools::update(Document& doc, ViewTransform& view, const CanvasInput& in,
                                        const Curve* curve) {
    Result result;
    if (!in.space_down) m_space_panned = false;

    if (m_drag != Drag::none && in.escape_pressed) {
        if (m_drag != Drag::pan) {
            doc.cancel_edit();
            result.message = info_message("Cancelled");
        }
        m_drag = Drag::none;
        return result;
    }

    if (m_drag == Drag::none && in.hovered) {
        if (in.wheel != 0.0) {
            // Zoom is bounded so scene <-> pixel maps stay well conditioned at any point.
            const double factor = std::pow(1.15, in.wheel);
            ViewTransform z = view.zoomed_at(in.mouse, factor);
            if (z.pixels_per_unit >= 1e-6 && z.pixels_per_unit <= 1e6) view = z;
            result.view_changed = true;
        }
        if (in.middle_pressed || (in.left_pressed && in.space_down)) {
            m_drag = Drag::pan;
            m_pan_with_middle = in.middle_pressed;
            m_last_px = in.mouse;
        } else if (in.left_pressed) {
            press(doc, view, in, curve, result);
        } else if (in.right_pressed) {
            const CanvasHit hit = hit_test(doc.scene(), view, in.mouse, in.pixel_scale, nullptr);
            if (hit.kind == CanvasHit::Kind::tangent_handle) {
                // The arrow's tip: back to the default tangent, the point stays.
                const std::size_t i = static_cast<std::size_t>(hit.index);
                const glm::dvec2 t = default_hermite_tangents(doc.scene().curve.points)[i];
                doc.apply("Reset tangent " + std::to_string(hit.index),
                          [&](Scene& s) { s.curve.tangents[i] = t; });
                result.edit_committed = true;
                result.message = info_message("Reset the tangent of point " +
                                              std::to_string(hit.index) + " to the default");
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

    if (m_drag == Drag::none && in.delete_pressed && m_selected >= 0) {
        result.message = delete_selected(doc);
        result.edit_committed = result.message->severity == Severity::info;
    }

    if (m_drag != Drag::none) {
        const bool held = m_drag == Drag::pan && m_pan_with_middle ? in.middle_down : in.left_down;
        if (held && !in.left_released) {
            drag(doc, view, in);
            if (m_drag == Drag::pan) result.view_changed = true;
        } else {
            if (m_drag != Drag::none && m_drag != Drag::pan) drag(doc, view, in);
            release(doc, result);
        }
    }

    if (m_drag == Drag::none && in.hovered) {
        m_hover = hit_test(doc.scene(), view, in.mouse, in.pixel_scale, nullptr);
    } else if (!in.hovered && m_drag == Drag::none) {
        m_hover = {};
    }
    return result;
}

void CanvasTools::press(Document& doc, const ViewTransform& view, const CanvasInput& in,
                        const Curve* curve, Result& result) {
    const Scene& scene = doc.scene();
    const CurveSpec& c = scene.curve;
    const double step = decimal_step(view);
    const glm::dvec2 at = tidy(view.to_scene(in.mouse), step);
    CanvasHit hit = hit_test(scene, view, in.mouse, in.pixel_scale, in.ctrl ? nullptr : curve);
    if (in.ctrl && hit.kind == CanvasHit::Kind::curve) hit = {};
    m_press_px = in.mouse;
    m_last_px = in.mouse;
    m_moved = false;
    const std::string n_str = std::to_string(c.points.size());

    switch (hit.kind) {
    case CanvasHit::Kind::tangent_handle: {
        m_index = hit.index;
        m_selected = hit.index;
        m_drag = Drag::move_tangent;
        m_grab_offset = hit.position - at;
        doc.begin_edit("Set tangent of point " + std::to_string(hit.index));
        m_done_text = "Set the tangent of point " + std::to_string(hit.index);
        return;
    }
    case CanvasHit::Kind::point: {
        m_index = hit.index;
        m_selected = hit.index;
        m_drag = Drag::press_on_point;
        m_grab_offset = hit.position - at;
        m_hermite_pull = c.kind == CurveKind::hermite && !in.shift && tangents_in_step(c);
        const std::string i = std::to_string(hit.index);
        doc.begin_edit((m_hermite_pull ? "Set tangent of point " : "Move point ") + i);
        m_done_text = (m_hermite_pull ? "Set the tangent of point " : "Moved point ") + i;
        // Remember what a Bezier drag needs: the anchor and handles as they were, and whether the
        // joint is mirrored (kept mirrored while a handle moves).
        m_base_points.clear();
        m_mirrored = false;
        if (c.kind == CurveKind::bezier) {
            const int n = static_cast<int>(c.points.size());
            const int k = hit.index;
            for (int j = k - 1; j <= k + 1; ++j)
                m_base_points.push_back(j >= 0 && j < n ? c.points[static_cast<std::size_t>(j)]
                                                        : glm::dvec2(0.0));
            const BezierRole role = bezier_role(k);
            if (role != BezierRole::anchor) {
                const int anchor = role == BezierRole::handle_out ? k - 1 : k + 1;
                const int other = 2 * anchor - k;
                if (anchor >= 0 && anchor < n && other >= 0 && other < n) {
                    const glm::dvec2 a = c.points[static_cast<std::size_t>(anchor)];
                    const glm::dvec2 mirror = 2.0 * a - c.points[static_cast<std::size_t>(k)];
                    const double scale = std::max(1.0, glm::length(mirror - a));
                    m_mirrored = glm::length(c.points[static_cast<std::size_t>(other)] - mirror) <=
                                 1e-9 * scale;
                }
            }
        }
        return;
    }
    case CanvasHit::Kind::curve: {
        const int seg = hit.index;
        doc.begin_edit("Insert point");
        int new_index = seg + 1;
        if (c.kind == CurveKind::bezier) {
            // de Casteljau at u: the shape is unchanged, the segment becomes two.
            const double u = hit.u;
            Scene& s = doc.modify();
            const bool with_tangents = tangents_in_step(s.curve);
            auto& p = s.curve.points;
            const std::size_t b = static_cast<std::size_t>(3 * seg);
            const glm::dvec2 p0 = p[b], p1 = p[b + 1], p2 = p[b + 2], p3 = p[b + 3];
            const glm::dvec2 q0 = glm::mix(p0, p1, u), q1 = glm::mix(p1, p2, u),
                             q2 = glm::mix(p2, p3, u);
            const glm::dvec2 r0 = glm::mix(q0, q1, u), r1 = glm::mix(q1, q2, u);
            const glm::dvec2 m = glm::mix(r0, r1, u);
            p[b + 1] = q0;
            p[b + 2] = r0;
            const glm::dvec2 insert[3] = {m, r1, q2};
            p.insert(p.begin() + static_cast<std::ptrdiff_t>(b + 3), insert, insert + 3);
            p[b + 6] = p3;
            // Tangents kept from a Hermite life stay one per point (the new ones start at zero).
            if (with_tangents)
                s.curve.tangents.insert(s.curve.tangents.begin() +
                                            static_cast<std::ptrdiff_t>(b + 3),
                                        3, glm::dvec2(0.0));
            new_index = 3 * seg + 3;
        } else {
            Scene& s = doc.modify();
            const bool with_tangents = tangents_in_step(s.curve);
            s.curve.points.insert(s.curve.points.begin() + new_index, hit.position);
            if (with_tangents) {
                // A Hermite split cannot keep the shape exactly with shared end tangents; half the
                // derivative is the exact value for the middle of the segment.
                const glm::dvec2 d = curve->segment(seg).derivative(hit.u);
                s.curve.tangents.insert(s.curve.tangents.begin() + new_index, 0.5 * d);
            }
        }
        m_index = new_index;
        m_selected = new_index;
        m_drag = Drag::move_point;
        m_base_points.clear();
        if (c.kind == CurveKind::bezier) {
            const auto& p = doc.scene().curve.points;
            for (int j = new_index - 1; j <= new_index + 1; ++j)
                m_base_points.push_back(p[static_cast<std::size_t>(j)]);
        }
        m_grab_offset = hit.position - at;
        m_moved = true; // the insert is the edit; any drag just positions it
        m_done_text =
            "Inserted point " + std::to_string(new_index) + " on segment " + std::to_string(seg);
        result.message = info_message(m_done_text);
        return;
    }
    case CanvasHit::Kind::none:
        break;
    }

    // Empty canvas: append.
    const int index = static_cast<int>(c.points.size());
    if (c.kind == CurveKind::bezier) {
        doc.begin_edit("Add Bezier point");
        m_base_points = {c.points.empty() ? glm::dvec2(0.0) : c.points.back(), at};
        m_drag = Drag::bezier_pen;
    } else {
        doc.begin_edit("Add point");
        m_drag = Drag::move_point;
        m_base_points.clear();
    }
    Scene& s = doc.modify();
    const bool with_tangents = tangents_in_step(s.curve);
    s.curve.points.push_back(at);
    if (with_tangents || s.curve.kind == CurveKind::hermite) {
        s.curve.tangents.resize(s.curve.points.size() - 1, glm::dvec2(0.0));
        // A new Hermite end point points away from its neighbour; a neighbour that never had a
        // tangent (the lone first point) gets the same chord, so the first segment is not a line
        // with zero end speeds.
        glm::dvec2 t(0.0);
        if (index > 0) {
            t = at - s.curve.points[static_cast<std::size_t>(index - 1)];
            glm::dvec2& prev = s.curve.tangents[static_cast<std::size_t>(index - 1)];
            if (prev == glm::dvec2(0.0)) prev = t;
        }
        s.curve.tangents.push_back(t);
    }
    m_index = index;
    m_selected = index;
    m_grab_offset = glm::dvec2(0.0);
    // The pen waits for the drag threshold before it turns the click into a smooth anchor; the
    // other kinds' new point simply follows the pointer.
    m_moved = m_drag != Drag::bezier_pen;
    m_done_text = "Added point " + std::to_string(index) + " at " + fmt_point(at);
    result.message = info_message(m_done_text);
}

void CanvasTools::drag(Document& doc, ViewTransform& view, const CanvasInput& in) {
    if (m_drag == Drag::pan) {
        const glm::dvec2 delta = in.mouse - m_last_px;
        if (delta != glm::dvec2(0.0)) {
            view = view.panned(delta);
            view.center = clamp_coordinates(view.center);
            if (in.space_down) m_space_panned = true;
        }
        m_last_px = in.mouse;
        return;
    }
    const bool past_threshold =
        glm::length(in.mouse - m_press_px) > drag_threshold * in.pixel_scale;
    m_step = decimal_step(view);
    const glm::dvec2 at = tidy(view.to_scene(in.mouse), m_step);

    switch (m_drag) {
    case Drag::press_on_point:
        if (!past_threshold) return;
        m_moved = true;
        if (m_hermite_pull) {
            m_drag = Drag::move_tangent;
            m_grab_offset = glm::dvec2(0.0); // the arrow's tip follows the pointer from the point
        } else {
            m_drag = Drag::move_point;
        }
        drag(doc, view, in);
        return;
    case Drag::move_point:
        if (in.mouse == m_last_px && !past_threshold) return;
        m_last_px = in.mouse;
        move_point_to(doc, tidy(at + m_grab_offset, m_step), in.alt);
        return;
    case Drag::move_tangent:
        m_last_px = in.mouse;
        set_tangent_towards(doc, tidy(at + m_grab_offset, m_step));
        return;
    case Drag::bezier_pen: {
        if (!m_moved && !past_threshold) return;
        m_moved = true;
        // Re-applied from the base every frame: [.., A, H] with the in handle mirrored, so the
        // joint at the new anchor is C1 whatever the pointer does.
        const glm::dvec2 a = m_base_points[1];
        const glm::dvec2 h = at;
        const glm::dvec2 mirror = 2.0 * a - h;
        Scene& s = doc.modify();
        auto& p = s.curve.points;
        // Back to the base (the `m_index` points before the press, the last one as it was).
        const int base = m_index;
        p.resize(static_cast<std::size_t>(base));
        if (base > 0) p.back() = m_base_points[0];
        if (base == 0) {
            p.push_back(a);
            p.push_back(h);
        } else if (base % 3 == 0) {
            p.back() = mirror; // the in handle already placed becomes the mirror image
            p.push_back(a);
            p.push_back(h);
        } else if (base % 3 == 1) {
            // The previous anchor has no out handle yet: a third of the way, a straight start.
            const glm::dvec2 prev = p.back();
            p.push_back(prev + (a - prev) / 3.0);
            p.push_back(mirror);
            p.push_back(a);
            p.push_back(h);
        } else {
            p.push_back(mirror);
            p.push_back(a);
            p.push_back(h);
        }
        if (!s.curve.tangents.empty()) s.curve.tangents.resize(p.size(), glm::dvec2(0.0));
        m_selected = static_cast<int>(p.size()) - 2;
        m_done_text = "Bezier: smooth anchor " + std::to_string(m_selected) +
                      " with mirrored handles (C1 joint)";
        return;
    }
    case Drag::none:
    case Drag::pan:
        return;
    }
}

void CanvasTools::move_point_to(Document& doc, glm::dvec2 target, bool alt) {
    const CurveSpec& c = doc.scene().curve;
    const int n = static_cast<int>(c.points.size());
    if (m_index < 0 || m_index >= n) return;
    const std::size_t i = static_cast<std::size_t>(m_index);
    if (c.kind != CurveKind::bezier || m_base_points.size() != 3) {
        doc.modify_point(m_index).curve.points[i] = target;
        return;
    }
    const BezierRole role = bezier_role(m_index);
    if (role == BezierRole::anchor) {
        // The anchor carries its handles (they belong to the segments the anchor touches, so the
        // change is still local to the anchor).
        Scene& s = doc.modify_point(m_index);
        const glm::dvec2 delta = target - m_base_points[1];
        s.curve.points[i] = target;
        if (!alt) {
            if (m_index - 1 >= 0) s.curve.points[i - 1] = m_base_points[0] + delta;
            if (m_index + 1 < n) s.curve.points[i + 1] = m_base_points[2] + delta;
        }
        return;
    }
    const int anchor = role == BezierRole::handle_out ? m_index - 1 : m_index + 1;
    const int other = 2 * anchor - m_index;
    if (m_mirrored && !alt && anchor >= 0 && anchor < n && other >= 0 && other < n) {
        Scene& s = doc.modify_point(anchor);
        const glm::dvec2 a = s.curve.points[static_cast<std::size_t>(anchor)];
        s.curve.points[i] = target;
        s.curve.points[static_cast<std::size_t>(other)] = 2.0 * a - target;
        return;
    }
    doc.modify_point(m_index).curve.points[i] = target;
}

void CanvasTools::set_tangent_towards(Document& doc, glm::dvec2 tip) {
    const CurveSpec& c = doc.scene().curve;
    if (m_index < 0 || m_index >= static_cast<int>(c.points.size()) || !tangents_in_step(c)) return;
    const std::size_t i = static_cast<std::size_t>(m_index);
    const glm::dvec2 t = tidy((tip - c.points[i]) / m_tangent_scale, m_step);
    doc.modify_point(m_index).curve.tangents[i] = t;
}

void CanvasTools::release(Document& doc, Result& result) {
    const Drag was = m_drag;
    m_drag = Drag::none;
    if (was == Drag::pan) return;
    const bool changed = doc.end_edit();
    result.edit_committed = changed;
    const CurveSpec& c = doc.scene().curve;
    if (changed) {
        std::string text = m_done_text;
        if (was == Drag::move_tangent && m_index >= 0 &&
            m_index < static_cast<int>(c.tangents.size()))
            text += ": " + fmt_point(c.tangents[static_cast<std::size_t>(m_index)]);
        else if (was == Drag::move_point && m_index >= 0 &&
                 m_index < static_cast<int>(c.points.size()) && m_done_text.rfind("Moved", 0) == 0)
            text += " to " + fmt_point(c.points[static_cast<std::size_t>(m_index)]);
        if (was == Drag::bezier_pen && !m_moved) {
            const int k = static_cast<int>(c.points.size()) - 1;
            const BezierRole role = bezier_role(k);
            text = std::string("Bezier: placed ") +
                   (role == BezierRole::anchor       ? "anchor "
                    : role == BezierRole::handle_out ? "out handle "
                                                     : "in handle ") +
                   std::to_string(k);
            if (role == BezierRole::anchor && k > 0)
                text += " (segment " + std::to_string(k / 3 - 1) + " complete)";
        }
        result.message = info_message(text);
    } else if (was == Drag::press_on_point) {
        result.message = info_message("Selected point " + std::to_string(m_index));
    }
}

} // namespace mp
