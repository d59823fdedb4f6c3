#include "plot_renderer.hpp"

#include "bitmap_font.hpp"
#include "painter.hpp"

#include <core/motion_plot.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mp {

glm::dvec2 PlotLayout::to_pixels(double t, double value) const {
    return {lo.x + (hi.x - lo.x) * t, hi.y - (hi.y - lo.y) * (value / y_max)};
}

namespace {

// Ticks on the value axis: 0.5 apart (v tops out near 2 for the trapezoid, s at 1).
constexpr double value_tick = 0.5;

int text_scale_for(glm::ivec2 size) {
    return size.x >= 360 && size.y >= 520 ? 2 : 1;
}

} // namespace

PlotLayout plot_layout(PlotKind kind, glm::ivec2 size, const PlotSeries& series) {
    PlotLayout l;
    l.text_scale = text_scale_for(size);
    const double s = l.text_scale;
    const double pad = 4.0 + 2.0 * s;
    const double text_h = glyph_height * s;
    const double half = std::floor(size.y * 0.5);
    const double top = kind == PlotKind::velocity ? 0.0 : half;
    const double bottom = kind == PlotKind::velocity ? half : size.y;
    l.lo = {pad + text_width("0.0", l.text_scale) + 4.0, top + pad + text_h + pad};
    l.hi = {size.x - pad - 2.0 * s, bottom - pad - text_h - 4.0};
    // 15% headroom above the largest value so the curve's peak does not touch the frame.
    l.y_max = kind == PlotKind::velocity ? 1.15 * series.v_max : 1.15;
    return l;
}

struct PlotRenderer::Impl {
    std::unique_ptr<Painter> painter;
    std::vector<glm::vec2> points;
};

std::unique_ptr<PlotRenderer> PlotRenderer::create(std::string* error) {
    auto impl = std::make_unique<Impl>();
    impl->painter = Painter::create(error);
    if (!impl->painter) return nullptr;
    std::unique_ptr<PlotRenderer> r(new PlotRenderer());
    r->m_impl = std::move(impl);
    return r;
}

PlotRenderer::~PlotRenderer() = default;

namespace {

std::string format_tick(double v) {
    char text[16];
    std::snprintf(text, sizeof text, v == std::floor(v) ? "%.0f" : "%.1f", v);
    return text;
}

void draw_plot(Painter& painter, std::vector<glm::vec2>& points, PlotKind kind, const PlotLayout& l,
               const PlotSeries& series, double t, const PlotStyle& style) {
    const int scale = l.text_scale;
    const float text_h = static_cast<float>(glyph_height * scale);
    const bool velocity = kind == PlotKind::velocity;
    const glm::vec2 lo(l.lo), hi(l.hi);

    // Title and legend on the row above the data area.
    const float title_y = lo.y - text_h - 4.0f - 2.0f * scale;
    draw_text(painter, {lo.x - text_width("0.0", scale) - 4.0f, title_y},
              velocity ? "v(t)" : "s(t)", scale, style.text);
    const int swatch = 10 * scale, gap = 4 * scale;
    const int legend_w =
        2 * (swatch + gap) + text_width("profile", scale) + 3 * gap + text_width("measured", scale);
    float x = hi.x - static_cast<float>(legend_w);
    if (x > lo.x + static_cast<float>(text_width("s(t)", scale) + gap)) {
        const float mid = title_y + 0.5f * text_h;
        for (const auto& [label, color] :
             {std::pair{"profile", style.profile}, std::pair{"measured", style.measured}}) {
            painter.segment({x, mid}, {x + float(swatch), mid}, 2.0f, color);
            x += float(swatch + gap);
            draw_text(painter, {x, title_y}, label, scale, style.text);
            x += float(text_width(label, scale) + 3 * gap);
        }
    }

    if (hi.x - lo.x < 16.0f || hi.y - lo.y < 16.0f) return; // too small for data

    // Grid: t every 0.25, values every value_tick; labels at t = 0, 0.5, 1.
    points.clear();
    for (int k = 0; k <= 4; ++k) {
        const float gx = std::floor(static_cast<float>(l.to_pixels(k * 0.25, 0.0).x)) + 0.5f;
        points.push_back({gx, lo.y});
        points.push_back({gx, hi.y});
    }
    for (double v = 0.0; v <= l.y_max + 1e-9; v += value_tick) {
        const float gy = std::floor(static_cast<float>(l.to_pixels(0.0, v).y)) + 0.5f;
        points.push_back({lo.x, gy});
        points.push_back({hi.x, gy});
        if (v == 0.0) continue; // the t axis's "0" labels the origin for both axes
        const std::string label = format_tick(v);
        draw_text(painter, {lo.x - 4.0f - float(text_width(label, scale)), gy - 0.5f * text_h},
                  label, scale, style.text);
    }
    painter.segments(points, 1.0f, style.grid);
    for (const double tick : {0.0, 0.5, 1.0}) {
        const std::string label = format_tick(tick);
        const float gx = static_cast<float>(l.to_pixels(tick, 0.0).x);
        const float w = float(text_width(label, scale));
        const float left = std::clamp(gx - 0.5f * w, lo.x - 0.5f * w, hi.x - w);
        draw_text(painter, {left, hi.y + 4.0f}, label, scale, style.text);
    }
    // The axis name sits between the 0.5 and 1 labels, where the tick labels leave room.
    draw_text(painter,
              {static_cast<float>(l.to_pixels(0.75, 0.0).x) - 0.5f * float(text_width("t", scale)),
               hi.y + 4.0f},
              "t", scale, style.text);

    // The series, clipped to the data area by clamping (values never leave [0, y_max] except
    // for a measured spike, which then sits on the frame instead of drawing over the labels).
    auto line = [&](const std::vector<glm::dvec2>& series_points, float width, glm::vec4 color) {
        points.clear();
        for (const glm::dvec2& p : series_points) {
            if (!std::isfinite(p.y)) continue;
            points.push_back(glm::vec2(l.to_pixels(p.x, std::clamp(p.y, 0.0, l.y_max))));
        }
        painter.polyline(points, width, color);
    };
    line(velocity ? series.profile_velocity : series.profile_distance, style.profile_width_px,
         style.profile);
    line(velocity ? series.measured_velocity : series.measured_distance, style.measured_width_px,
         style.measured);

    // Cursor at the current t with a dot on the profile.
    const TimingSample now = evaluate(series.timing, t);
    // Snapped to a pixel centre like the grid, so the cursor is a crisp column.
    const float cx = std::floor(static_cast<float>(l.to_pixels(t, 0.0).x)) + 0.5f;
    painter.segment({cx, lo.y}, {cx, hi.y}, 1.5f, style.cursor);
    painter.disc({glm::vec2(l.to_pixels(t, std::clamp(velocity ? now.v : now.s, 0.0, l.y_max))),
                  4.0f,
                  0.0f,
                  0.0f,
                  style.cursor,
                  {}});

    // Frame last, over the grid's ends.
    painter.polyline(std::vector<glm::vec2>{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}, lo}, 1.0f,
                     style.frame);
}

} // namespace

void PlotRenderer::draw(const PlotSeries& series, double t, glm::ivec2 viewport_origin,
                        glm::ivec2 size, const PlotStyle& style) {
    Painter& painter = *m_impl->painter;
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    for (const PlotKind kind : {PlotKind::velocity, PlotKind::distance})
        draw_plot(painter, m_impl->points, kind, plot_layout(kind, size, series), series, t, style);
    // A separator between the two plots and along the canvas side.
    const float half = std::floor(size.y * 0.5f);
    painter.rect({0.0f, half - 1.0f}, {float(size.x), half}, style.frame);
    painter.rect({0.0f, 0.0f}, {1.0f, float(size.y)}, style.frame);
    painter.flush(viewport_origin, size, &style.background);
}

} // namespace mp
