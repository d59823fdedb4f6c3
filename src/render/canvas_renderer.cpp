#include "canvas_renderer.hpp"

#include "painter.hpp"

#include <core/curve_edit.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace mp {

namespace {

// ---- Curve tessellation -------------------------------------------------------------------------

// Largest distance, in pixels, between the drawn polyline and the true curve. A quarter pixel is
// below what anti-aliased 2.5 px lines can show.
constexpr double flatness_px = 0.25;
constexpr double max_chunk_px = 4096.0; // longer visible pieces are split (and culled) first
constexpr int max_pieces_per_chunk = 2048;
constexpr int max_split_depth = 24;

// Closer vertices than this (pixels) are merged: a zoomed-out curve of 10 000 segments on a few
// hundred pixels would otherwise draw several sub-pixel quads per segment, each costing llvmpipe
// about as much as a long one. A merged vertex is within 1 px of the line drawn, under the
// 2.5 px line width.
constexpr float min_vertex_spacing_px = 1.0f;

// Polylines in canvas pixels: points of all strips back to back, strip i is
// [starts[i], starts[i + 1]) (the last ends at points.size()).
struct Strips {
    std::vector<glm::vec2> points;
    std::vector<std::size_t> starts;
    std::optional<glm::vec2>
        held; // a vertex merged into the previous one, kept for the strip's end

    void clear() {
        points.clear();
        starts.clear();
        held.reset();
    }
    // Ends the current strip (the next point starts a new one), keeping its true last vertex.
    void break_strip() {
        if (held) points.push_back(*held);
        held.reset();
        if (starts.empty() || starts.back() != points.size()) starts.push_back(points.size());
    }
    void add(glm::vec2 p) {
        if (starts.empty()) starts.push_back(points.size());
        if (points.size() > starts.back()) {
            const glm::vec2 d = p - points.back();
            if (d.x * d.x + d.y * d.y < min_vertex_spacing_px * min_vertex_spacing_px) {
                held = p; // also drops the exact repeat at the start of each chunk
                return;
            }
        }
        held.reset();
        points.push_back(p);
    }
    template <class F>
    void for_each(F&& f) const {
        for (std::size_t i = 0; i < starts.size(); ++i) {
            const std::size_t end = i + 1 < starts.size() ? starts[i + 1] : points.size();
            if (end - starts[i] >= 2)
                f(std::span<const glm::vec2>(points.data() + starts[i], end - starts[i]));
        }
    }
};

class Tessellator {
public:
    Tessellator(const ViewTransform& view, double pad_px, Strips& out)
        : m_view(view), m_pad(pad_px), m_out(out) {}

    // Appends segment `s` over local u in [u0, u1].
    void add(const CubicSegment& s, double u0, double u1, int depth = 0) {
        if (!(u1 > u0)) return;
        const double h = u1 - u0;
        const glm::dvec2 q0 = s.position(u0), q3 = s.position(u1);
        // The cubic restricted to [u0, u1] as a Bezier: its control polygon bounds the piece
        // (convex hull) and its length bounds the piece's length in pixels.
        const std::array<glm::dvec2, 4> hull = {
            m_view.to_pixels(q0), m_view.to_pixels(q0 + s.derivative(u0) * (h / 3.0)),
            m_view.to_pixels(q3 - s.derivative(u1) * (h / 3.0)), m_view.to_pixels(q3)};
        glm::dvec2 lo = hull[0], hi = hull[0];
        for (const glm::dvec2& p : hull) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const glm::dvec2 size = m_view.canvas_size;
        if (hi.x < -m_pad || hi.y < -m_pad || lo.x > size.x + m_pad || lo.y > size.y + m_pad) {
            m_out.break_strip();
            return;
        }
        const double length = glm::distance(hull[0], hull[1]) + glm::distance(hull[1], hull[2]) +
                              glm::distance(hull[2], hull[3]);
        if (length > max_chunk_px && depth < max_split_depth) {
            const double mid = u0 + 0.5 * h;
            add(s, u0, mid, depth + 1);
            add(s, mid, u1, depth + 1);
            return;
        }
        // Chord error of n equal pieces of a cubic Bezier with control points b0..b3 (pixels):
        //   max |Q - polyline| <= max|Q''| / (8 n^2),  max|Q''| <= 6 max(|b0 - 2 b1 + b2|,
        //   |b1 - 2 b2 + b3|),
        // so n = ceil(sqrt(0.75 M / flatness)) keeps it within flatness_px. The count follows the
        // curvature on screen: a straight segment (M = 0) gets one piece, zooming in adds pieces.
        const double m = std::max(glm::length(hull[0] - 2.0 * hull[1] + hull[2]),
                                  glm::length(hull[1] - 2.0 * hull[2] + hull[3]));
        const int pieces = static_cast<int>(std::clamp(std::ceil(std::sqrt(0.75 * m / flatness_px)),
                                                       1.0, double(max_pieces_per_chunk)));
        for (int i = 0; i <= pieces; ++i) {
            const double u = i == pieces ? u1 : u0 + h * i / pieces;
            m_out.add(glm::vec2(m_view.to_pixels(s.position(u))));
        }
    }

private:
    const ViewTransform& m_view;
    double m_pad;
    Strips& m_out;
};

// The curve between `from` and `to` (from <= to; both inside the curve's segments).
void tessellate(const Curve& curve, const ViewTransform& view, double pad_px, CurveParam from,
                CurveParam to, Strips& out) {
    out.clear();
    Tessellator t(view, pad_px, out);
    for (int i = from.segment; i <= to.segment; ++i) {
        const double u0 = i == from.segment ? from.u : 0.0;
        const double u1 = i == to.segment ? to.u : 1.0;
        t.add(curve.segment(i), u0, u1);
    }
    out.break_strip(); // flushes a held last vertex, so the strip ends exactly at `to`
}

glm::vec4 with_alpha(glm::vec4 c, float a) {
    return {c.r, c.g, c.b, c.a * a};
}

} // namespace

// ---- CanvasRenderer -----------------------------------------------------------------------------

struct CanvasRenderer::Gl {
    std::unique_ptr<Painter> painter;
    Strips strips;                         // scratch, reused frame to frame
    std::vector<glm::vec2> scratch_points; // control polygon, grid and arrow endpoints
    // The reference image and the sprite: one texture each (image_quad.hpp).
    std::unique_ptr<ImageQuad> reference, sprite;
};

std::unique_ptr<CanvasRenderer> CanvasRenderer::create(std::string* error) {
    auto gl = std::make_unique<Gl>();
    gl->painter = Painter::create(error);
    if (!gl->painter) return nullptr;
    gl->reference = ImageQuad::create(error);
    if (!gl->reference) return nullptr;
    gl->sprite = ImageQuad::create(error);
    if (!gl->sprite) return nullptr;
    std::unique_ptr<CanvasRenderer> r(new CanvasRenderer());
    r->m_gl = std::move(gl);
    return r;
}

CanvasRenderer::~CanvasRenderer() = default;

namespace {

void draw_grid(Painter& painter, std::vector<glm::vec2>& scratch, const ViewTransform& view,
               const CanvasStyle& style) {
    const GridSpacing grid = grid_spacing(view.pixels_per_unit, style.grid_min_step_px);
    const glm::dvec2 top_left = view.to_scene({0.0, 0.0});
    const glm::dvec2 bottom_right = view.to_scene(view.canvas_size);
    const double major_every = std::round(grid.major / grid.minor); // 5 or 2
    const glm::vec2 size(view.canvas_size);
    // Three passes (minor, major, axis) so each colour is one batch and brighter lines lie on top.
    for (int pass = 0; pass < 3; ++pass) {
        scratch.clear();
        for (int axis = 0; axis < 2; ++axis) {
            const double lo = axis == 0 ? top_left.x : bottom_right.y;
            const double hi = axis == 0 ? bottom_right.x : top_left.y;
            const double k0 = std::ceil(lo / grid.minor), k1 = std::floor(hi / grid.minor);
            // grid_min_step_px bounds the count on screen; the guard only matters for broken input.
            if (!(k1 - k0 < 100000.0)) continue;
            for (double k = k0; k <= k1; k += 1.0) {
                const bool is_axis = k == 0.0;
                const bool is_major = !is_axis && std::fmod(std::fabs(k), major_every) == 0.0;
                const int kind = is_axis ? 2 : is_major ? 1 : 0;
                if (kind != pass) continue;
                const double scene = k * grid.minor;
                if (axis == 0) {
                    // Snapped to a pixel centre so a one-pixel line stays crisp.
                    const float x =
                        static_cast<float>(std::floor(view.to_pixels({scene, 0.0}).x) + 0.5);
                    scratch.push_back({x, 0.0f});
                    scratch.push_back({x, size.y});
                } else {
                    const float y =
                        static_cast<float>(std::floor(view.to_pixels({0.0, scene}).y) + 0.5);
                    scratch.push_back({0.0f, y});
                    scratch.push_back({size.x, y});
                }
            }
        }
        const glm::vec4 color = pass == 0   ? style.grid
                                : pass == 1 ? style.grid_major
                                            : style.grid_axis;
        painter.segments(scratch, 1.0f, color);
    }
}

void draw_control_polygon(Painter& painter, std::vector<glm::vec2>& scratch, const CurveSpec& spec,
                          const ViewTransform& view, const CanvasStyle& style) {
    const int n = static_cast<int>(spec.points.size());
    if (style.show_control_polygon && spec.kind != CurveKind::linear && n >= 2) {
        scratch.clear();
        for (glm::dvec2 p : spec.points)
            scratch.push_back(glm::vec2(view.to_pixels(p)));
        painter.polyline(scratch, style.control_polygon_width_px, style.control_polygon);
    }
    if (spec.kind == CurveKind::bezier) {
        // Each handle is tied to its anchor (P0-P1 and P2-P3 of every segment), as in a pen tool.
        scratch.clear();
        const int segments = segment_count(spec);
        for (int k = 0; k < segments; ++k) {
            const int i = 3 * k;
            for (const auto& [a, h] : {std::pair{i, i + 1}, std::pair{i + 3, i + 2}}) {
                scratch.push_back(
                    glm::vec2(view.to_pixels(spec.points[static_cast<std::size_t>(a)])));
                scratch.push_back(
                    glm::vec2(view.to_pixels(spec.points[static_cast<std::size_t>(h)])));
            }
        }
        painter.segments(scratch, style.control_polygon_width_px,
                         with_alpha(style.handle_point, 0.7f));
    }
}

void draw_tangents(Painter& painter, std::vector<glm::vec2>& scratch, const CanvasFrame& frame,
                   const ViewTransform& view, const CanvasStyle& style) {
    const CurveSpec& spec = frame.scene->curve;
    constexpr float shaft_width = 1.75f;
    constexpr double head_length = 9.0, head_half_width = 4.5; // pixels
    const double handle_radius = style.point_radius_px;
    const double pad = head_length + handle_radius + 2.0;
    scratch.clear();
    std::vector<std::pair<glm::dvec2, int>> handles;
    for (std::size_t i = 0; i < spec.points.size(); ++i) {
        const glm::dvec2 p = view.to_pixels(spec.points[i]);
        const glm::dvec2 q =
            view.to_pixels(spec.points[i] + spec.tangents[i] * double(style.tangent_scale));
        if (!view.on_canvas(p, pad) && !view.on_canvas(q, pad) &&
            !view.on_canvas(0.5 * (p + q), pad))
            continue;
        handles.emplace_back(q, static_cast<int>(i));
        const double length = glm::distance(p, q);
        if (length <= handle_radius + 1.0) continue; // the handle ring alone shows a tiny tangent
        const glm::dvec2 dir = (q - p) / length;
        const glm::dvec2 across{-dir.y, dir.x};
        const glm::dvec2 tip = q - dir * handle_radius; // the arrow ends at the handle's ring
        scratch.push_back(glm::vec2(p));
        scratch.push_back(glm::vec2(tip));
        const double head = std::min(head_length, 0.5 * (length - handle_radius));
        for (const double side : {-1.0, 1.0}) {
            scratch.push_back(glm::vec2(tip));
            scratch.push_back(glm::vec2(tip - dir * head +
                                        across * (side * head_half_width * head / head_length)));
        }
    }
    // In handles of the points whose in tangent is their own: a shaft from P back to
    // P - T_in * scale (the equivalent Bezier in handle), no head: the tangent arrives at P.
    std::vector<std::pair<glm::dvec2, int>> in_handles;
    for (std::size_t i = 0; i < spec.points.size(); ++i) {
        const int index = static_cast<int>(i);
        if (!hermite_in_handle_shown(spec, index)) continue;
        const glm::dvec2 t_in = hermite_in_tangent(spec, index);
        if (t_in == glm::dvec2(0.0)) continue;
        const glm::dvec2 p = view.to_pixels(spec.points[i]);
        const glm::dvec2 q = view.to_pixels(spec.points[i] - t_in * double(style.tangent_scale));
        if (!view.on_canvas(p, pad) && !view.on_canvas(q, pad)) continue;
        in_handles.emplace_back(q, index);
        const double length = glm::distance(p, q);
        if (length <= handle_radius + 1.0) continue;
        scratch.push_back(glm::vec2(p));
        scratch.push_back(glm::vec2(q + (p - q) * (handle_radius / length)));
    }
    painter.segments(scratch, shaft_width, style.tangent);
    const auto draw_handle = [&](glm::dvec2 q, bool selected, bool hovered) {
        if (hovered)
            painter.disc({glm::vec2(q),
                          float(handle_radius) + 4.0f,
                          1.5f,
                          0.0f,
                          with_alpha(style.selected_point, 0.8f),
                          {}});
        painter.disc({glm::vec2(q),
                      float(handle_radius),
                      selected ? 0.0f : 2.0f,
                      0.0f,
                      selected ? style.selected_point : style.tangent,
                      {}});
    };
    for (const auto& [q, i] : handles)
        draw_handle(q, i == frame.selected_tangent && !frame.selected_tangent_in,
                    i == frame.hovered_tangent && !frame.hovered_tangent_in);
    for (const auto& [q, i] : in_handles)
        draw_handle(q, i == frame.selected_tangent && frame.selected_tangent_in,
                    i == frame.hovered_tangent && frame.hovered_tangent_in);
}

void draw_points(Painter& painter, const CanvasFrame& frame, const ViewTransform& view,
                 const CanvasStyle& style) {
    const CurveSpec& spec = frame.scene->curve;
    const float r = style.point_radius_px;
    const glm::vec4 outline = style.background;
    for (std::size_t k = 0; k < spec.points.size(); ++k) {
        const int i = static_cast<int>(k);
        const glm::dvec2 p = view.to_pixels(spec.points[k]);
        if (!view.on_canvas(p, r + 6.0)) continue;
        const glm::vec2 c(p);
        const bool selected = i == frame.selected_point;
        if (i == frame.hovered_point)
            painter.disc({c, r + 4.0f, 1.5f, 0.0f, with_alpha(style.selected_point, 0.8f), {}});
        switch (point_role(spec, i)) {
        case PointRole::point:
        case PointRole::anchor:
            painter.disc({c, selected ? r + 1.0f : r, 0.0f, 1.5f,
                          selected ? style.selected_point : style.point, outline});
            break;
        case PointRole::handle:
            painter.disc({c, selected ? 0.8f * r + 1.0f : 0.8f * r, 0.0f, 1.25f,
                          selected ? style.selected_point : style.handle_point, outline});
            break;
        case PointRole::pending:
            // Hollow: placed, but not yet part of a segment the ball moves along.
            painter.disc({c,
                          r,
                          selected ? 0.0f : 1.75f,
                          0.0f,
                          selected ? style.selected_point : style.pending_point,
                          {}});
            break;
        }
    }
}

} // namespace

void CanvasRenderer::draw(const CanvasFrame& frame, const ViewTransform& view,
                          const CanvasStyle& style, glm::ivec2 viewport_origin) {
    Painter& painter = *m_gl->painter;
    const glm::ivec2 size(glm::round(view.canvas_size));
    if (!frame.scene || size.x <= 0 || size.y <= 0) {
        painter.flush(viewport_origin, size, &style.background);
        return;
    }
    const CurveSpec& spec = frame.scene->curve;
    const bool hermite_ok =
        spec.kind != CurveKind::hermite || spec.tangents.size() == spec.points.size();

    std::optional<Curve> own_curve;
    const Curve* curve = nullptr;
    if (frame.motion) {
        curve = &frame.motion->curve();
    } else if (hermite_ok) {
        own_curve.emplace(spec);
        curve = &*own_curve;
    }

    if (style.show_grid) draw_grid(painter, m_gl->scratch_points, view, style);
    // The reference image lies over the grid and under the path: the grid is flushed first.
    const bool reference = frame.reference && !frame.reference->pixels.empty();
    if (reference) {
        painter.flush(viewport_origin, size, &style.background);
        m_gl->reference->draw(frame.reference->pixels, reference_corners(*frame.reference, view),
                              frame.reference->opacity, viewport_origin, size);
    }
    draw_control_polygon(painter, m_gl->scratch_points, spec, view, style);

    std::optional<MotionSample> ball;
    if (frame.motion)
        ball = frame.sample != nullptr ? *frame.sample
                                       : frame.motion->at(std::clamp(frame.t, 0.0, 1.0));

    // The trace replaces the curve over [0, t] rather than covering it: each part is drawn once,
    // which halves the fill work of a long trace on llvmpipe.
    const double pad = std::max(style.curve_width_px, style.trace_width_px) + 2.0;
    const int segments = curve && hermite_ok ? curve->segment_count() : 0;
    const bool trace = ball && style.show_trace && frame.t > 0.0 && segments > 0;
    const CurveParam start{0, 0.0}, end{segments - 1, 1.0};
    if (segments > 0) {
        const CurveParam split = trace ? ball->param : start;
        tessellate(*curve, view, pad, split, end, m_gl->strips);
        m_gl->strips.for_each([&](std::span<const glm::vec2> strip) {
            painter.polyline(strip, style.curve_width_px, style.curve);
        });
    }
    if (trace) {
        tessellate(*curve, view, pad, start, ball->param, m_gl->strips);
        m_gl->strips.for_each([&](std::span<const glm::vec2> strip) {
            painter.polyline(strip, style.trace_width_px, style.trace);
        });
        for (int k = 0; !frame.spacing && style.trace_tick_count > 0 && k <= style.trace_tick_count;
             ++k) {
            const double tk = static_cast<double>(k) / style.trace_tick_count;
            if (tk > frame.t) break;
            const glm::dvec2 p = view.to_pixels(frame.motion->at(tk).position);
            if (view.on_canvas(p, 4.0))
                painter.disc(
                    {glm::vec2(p), style.trace_tick_radius_px, 0.0f, 0.0f, style.trace_tick, {}});
        }
    }

    if (frame.spacing) draw_spacing_overlay(painter, *frame.spacing, view);

    if (spec.kind == CurveKind::hermite && hermite_ok && style.show_tangents)
        draw_tangents(painter, m_gl->scratch_points, frame, view, style);
    draw_points(painter, frame, view, style);

    if (frame.onion) draw_onion_skin(painter, *frame.onion, view);
    const ObjectShape shape = frame.object ? frame.object->shape : ObjectShape::ball;
    const bool sprite = shape == ObjectShape::sprite && !frame.object->sprite.empty();
    const glm::dvec2 ball_px = ball ? view.to_pixels(ball->position) : glm::dvec2(0.0);
    if (ball && frame.show_ball && shape == ObjectShape::ball) {
        if (view.on_canvas(ball_px, style.ball_radius_px + 2.0))
            painter.disc({glm::vec2(ball_px), style.ball_radius_px, 0.0f, 1.5f, style.ball,
                          with_alpha(style.background, 0.9f)});
    } else if (ball && frame.show_ball && !sprite) { // an arrow, or a sprite that did not load
        const float length = arrow_length_per_ball_radius * style.ball_radius_px;
        record_arrow(painter, arrow_geometry(glm::vec2(ball_px), frame.object->heading, length),
                     arrow_line_width_px, style.ball);
    }

    painter.flush(viewport_origin, size, reference ? nullptr : &style.background);
    if (ball && frame.show_ball && sprite) {
        const ImagePixels& px = frame.object->sprite;
        m_gl->sprite->draw(px,
                           sprite_corners(glm::vec2(ball_px), frame.object->heading, px.width,
                                          px.height,
                                          sprite_size_per_ball_radius * style.ball_radius_px),
                           1.0f, viewport_origin, size);
    }
}

} // namespace mp
