#include "velocity_plot.hpp"

#include "theme.hpp"

#include "core/format_number.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

double nice_tick_step(double range, int target) {
    if (!(range > 0.0) || !std::isfinite(range) || target < 1) return 1.0;
    const double raw = range / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (raw <= m * mag) return m * mag;
    return 10.0 * mag;
}

namespace {

constexpr ImU32 handle_colour = theme::rgba(
    (graph_handle_rgb >> 16) & 0xff, (graph_handle_rgb >> 8) & 0xff, graph_handle_rgb & 0xff);
constexpr ImU32 key_colour = theme::rgba(255, 211, 74);
constexpr ImU32 highlight = theme::rgba(255, 255, 255);
constexpr float handle_radius = 5.0f; // logical pixels; the hit tolerance is a little more
constexpr float hit_pixels = 7.0f;

void text_line(const std::string& text) {
    ImGui::TextUnformatted(text.c_str());
}

// One graph's rectangle and its mapping: x over the view's time window, y over [y_lo, y_hi].
struct Axes {
    ImVec2 lo, hi; // plot rectangle in screen pixels
    double y_lo = 0.0, y_hi = 1.0;
    const GraphView* view = nullptr;
    ImVec2 at(double t, double y) const {
        const float x = static_cast<float>(view->x_of(t, lo.x, hi.x));
        const float py = hi.y - static_cast<float>((y - y_lo) / (y_hi - y_lo)) * (hi.y - lo.y);
        return {x, py};
    }
    glm::dvec2 graph_at(ImVec2 p) const {
        return {view->t_at(p.x, lo.x, hi.x), y_lo + (hi.y - p.y) / (hi.y - lo.y) * (y_hi - y_lo)};
    }
    // Graph units per screen pixel on each axis.
    glm::dvec2 per_pixel() const {
        return {view->width() / std::max(1.0f, hi.x - lo.x),
                (y_hi - y_lo) / std::max(1.0f, hi.y - lo.y)};
    }
};

void polyline(ImDrawList* dl, const Axes& ax, const std::vector<glm::dvec2>& pts, ImU32 colour,
              float thickness) {
    std::vector<ImVec2> screen;
    screen.reserve(pts.size());
    for (const glm::dvec2& p : pts)
        if (std::isfinite(p.x) && std::isfinite(p.y)) screen.push_back(ax.at(p.x, p.y));
    if (screen.size() >= 2)
        dl->AddPolyline(screen.data(), static_cast<int>(screen.size()), colour, ImDrawFlags_None,
                        thickness);
}

// One plot with its frame, grid, tick labels and axis labels.
Axes draw_frame(ImDrawList* dl, ImVec2 origin, ImVec2 size, double y_lo, double y_hi,
                const GraphView& view, const char* title, const char* y_label, double duration) {
    const float fs = ImGui::GetFontSize();
    const float left = fs * 3.2f, right = fs * 0.8f, top = fs * 1.7f, bottom = fs * 2.6f;
    Axes ax;
    ax.lo = ImVec2(origin.x + left, origin.y + top);
    ax.hi = ImVec2(origin.x + size.x - right, origin.y + size.y - bottom);
    ax.y_lo = y_lo;
    ax.y_hi = y_hi;
    ax.view = &view;
    dl->AddRectFilled(ax.lo, ax.hi, theme::plot_background, 3.0f);
    dl->AddText(ImVec2(origin.x + fs * 0.2f, origin.y + fs * 0.15f),
                ImGui::GetColorU32(ImGuiCol_Text), title);

    // Horizontal grid and y ticks (through 0 when the range holds it).
    const double ys = nice_tick_step(y_hi - y_lo, 4);
    for (double y = std::ceil(y_lo / ys - 1e-9) * ys; y <= y_hi + 1e-9 * ys; y += ys) {
        const ImVec2 p = ax.at(view.t0(), y);
        dl->AddLine(ImVec2(ax.lo.x, p.y), ImVec2(ax.hi.x, p.y),
                    std::fabs(y) < 1e-9 * ys ? theme::plot_axis : theme::plot_grid);
        const std::string label = format_readable(std::fabs(y) < 1e-9 * ys ? 0.0 : y, 3);
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        dl->AddText(ImVec2(ax.lo.x - ts.x - fs * 0.35f, p.y - ts.y * 0.5f), theme::plot_text,
                    label.c_str());
    }
    // Vertical grid and t ticks over the view's window (normalized time, seconds in the label).
    const double ts_step = nice_tick_step(view.width(), 10);
    int n = 0;
    for (double t = std::ceil(view.t0() / ts_step - 1e-9) * ts_step;
         t <= view.t1() + 1e-9 * ts_step; t += ts_step, ++n) {
        const ImVec2 p = ax.at(t, y_lo);
        dl->AddLine(ImVec2(p.x, ax.lo.y), ImVec2(p.x, ax.hi.y), theme::plot_grid);
        if (n % 2 != 0) continue;
        const std::string label = format_readable(t, 3);
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        dl->AddText(ImVec2(p.x - ts.x * 0.5f, ax.hi.y + fs * 0.2f), theme::plot_text,
                    label.c_str());
    }
    dl->AddLine(ImVec2(ax.lo.x, ax.hi.y), ax.hi, theme::plot_axis, 1.0f);
    dl->AddLine(ax.lo, ImVec2(ax.lo.x, ax.hi.y), theme::plot_axis, 1.0f);

    std::string x_label = "t  (normalized time; 1 = " + format_readable(duration) + " s)";
    if (!view.fitted()) x_label += "  zoomed: F fits";
    const ImVec2 xs = ImGui::CalcTextSize(x_label.c_str());
    dl->AddText(ImVec2((ax.lo.x + ax.hi.x - xs.x) * 0.5f, ax.hi.y + fs * 1.35f), theme::plot_text,
                x_label.c_str());
    const ImVec2 ys_size = ImGui::CalcTextSize(y_label);
    dl->AddText(ImVec2(ax.hi.x - ys_size.x - fs * 0.3f, ax.lo.y + fs * 0.25f), theme::plot_text,
                y_label);
    return ax;
}

void legend_entry(ImDrawList* dl, ImVec2& at, ImU32 colour, const char* label, float width) {
    const float fs = ImGui::GetFontSize();
    const float mid = at.y + fs * 0.5f;
    dl->AddLine(ImVec2(at.x, mid), ImVec2(at.x + fs * 1.2f, mid), colour, width);
    dl->AddText(ImVec2(at.x + fs * 1.5f, at.y), theme::plot_text, label);
    at.x += fs * 1.5f + ImGui::CalcTextSize(label).x + fs;
}

// The time cursor, two whole pixels wide so it stays crisp wherever it is.
void cursor_line(ImDrawList* dl, float x, const Axes& ax) {
    const float left = std::floor(x) - 1.0f;
    dl->AddRectFilled(ImVec2(left, ax.lo.y), ImVec2(left + 2.0f, ax.hi.y), theme::cursor);
}

glm::dvec2 series_range(const std::vector<glm::dvec2>& s) {
    glm::dvec2 r(0.0);
    for (const glm::dvec2& p : s)
        if (std::isfinite(p.y)) r = {std::min(r.x, p.y), std::max(r.y, p.y)};
    return r;
}

// The profile line of `q` over [t0, t1]: the one sampled before when it covers that window with
// that many samples (draw_motion_plots drops them all when the timing changes), else sampled now.
const std::vector<glm::dvec2>& sampled(SampledLine& line, const KeyedTiming& timing, PlotQuantity q,
                                       double t0, double t1, int samples) {
    if (line.samples != samples || line.t0 != t0 || line.t1 != t1) {
        line.points = profile_series(timing, q, t0, t1, samples);
        line.t0 = t0;
        line.t1 = t1;
        line.samples = samples;
    }
    return line.points;
}

void hover_readout(const Axes& ax, const KeyedTiming& timing, const PlotSeries& data,
                   double duration, PlotQuantity q) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (mouse.x < ax.lo.x || mouse.x > ax.hi.x || mouse.y < ax.lo.y || mouse.y > ax.hi.y) return;
    const double t = std::clamp(ax.graph_at(mouse).x, 0.0, 1.0);
    const TimingSample x = timing.evaluate(t);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddLine(ImVec2(mouse.x, ax.lo.y), ImVec2(mouse.x, ax.hi.y), theme::plot_axis);
    ImGui::BeginTooltip();
    if (q == PlotQuantity::velocity && !data.measured_velocity.empty()) {
        // Both speeds at one t: the measured sample nearest the pointer (at its interval's
        // midpoint) and the profile evaluated at that same t.
        const auto& measured = data.measured_velocity;
        const std::size_t j =
            std::min(measured.size() - 1, static_cast<std::size_t>(t * measured.size()));
        const double tj = measured[j].x;
        text_line("t = " + format_readable(tj, 4) + "  (" + format_readable(tj * duration) + " s)");
        text_line("v(t) = " + format_readable(timing.evaluate(tj).v));
        text_line("measured = " + format_readable(measured[j].y));
    } else {
        text_line("t = " + format_readable(t, 4) + "  (" + format_readable(t * duration) + " s)");
        if (q == PlotQuantity::velocity)
            text_line("v(t) = " + format_readable(x.v));
        else if (q == PlotQuantity::distance)
            text_line("s(t) = " + format_readable(x.s));
        else
            text_line("a(t) = " + format_readable(x.a));
    }
    ImGui::EndTooltip();
}

// The keys: a thin line at each inner key's time, and where the speed jumps at a key a red
// line with the speeds on both sides marked (velocity plot only). The spans lie between them.
void key_marks(ImDrawList* dl, const Axes& ax, const KeyedTiming& timing, bool velocity) {
    const double d = timing.duration();
    if (!(d > 0.0)) return;
    constexpr ImU32 key_line = theme::rgba(255, 211, 74, 110);
    constexpr ImU32 jump_line = theme::rgba(255, 90, 90, 200);
    for (int i = 0; i < timing.key_count(); ++i) {
        const double t = timing.key(i).time / d;
        const KeySpeeds sp = timing.speeds(i);
        const bool inner = i > 0 && i + 1 < timing.key_count();
        const bool jump = velocity && inner && sp.jump;
        const ImVec2 top = ax.at(t, ax.y_hi);
        if (inner || jump)
            dl->AddLine(ImVec2(top.x, ax.lo.y), ImVec2(top.x, ax.hi.y), jump ? jump_line : key_line,
                        jump ? 1.5f : 1.0f);
        if (jump) {
            // v in normalized time is fractions per second times the duration.
            for (double v : {sp.before * d, sp.after * d})
                if (std::isfinite(v)) dl->AddCircle(ax.at(t, v), 4.0f, jump_line, 12, 1.5f);
        }
    }
}

void draw_handles(ImDrawList* dl, const Axes& ax, const std::vector<PlacedHandle>& handles,
                  const std::optional<GraphHandle>& lit) {
    for (const PlacedHandle& h : handles) {
        const ImVec2 p = ax.at(h.at.x, h.at.y);
        const bool is_lit = lit && *lit == h.handle;
        const float r = handle_radius;
        switch (h.handle.kind) {
        case HandleKind::key_time: {
            // A key's time grip: a small triangle on the time axis under its line.
            const ImVec2 base(p.x, ax.hi.y);
            dl->AddTriangleFilled(ImVec2(base.x - r, base.y), ImVec2(base.x + r, base.y),
                                  ImVec2(base.x, base.y - 1.6f * r), key_colour);
            if (is_lit) dl->AddLine(ImVec2(p.x, ax.lo.y), ImVec2(p.x, ax.hi.y), highlight, 1.5f);
            break;
        }
        case HandleKind::key:
            dl->AddQuadFilled(ImVec2(p.x, p.y - r * 1.3f), ImVec2(p.x + r * 1.3f, p.y),
                              ImVec2(p.x, p.y + r * 1.3f), ImVec2(p.x - r * 1.3f, p.y), key_colour);
            break;
        case HandleKind::bezier_out:
        case HandleKind::bezier_in: {
            dl->AddLine(ax.at(h.anchor.x, h.anchor.y), p, handle_colour, 1.5f);
            dl->AddCircleFilled(p, r, handle_colour, 16);
            break;
        }
        default:
            dl->AddRectFilled(ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r), handle_colour);
            break;
        }
        if (is_lit && h.handle.kind != HandleKind::key_time)
            dl->AddCircle(p, r + 3.0f, highlight, 20, 1.5f);
    }
}

// Input of one graph: the invisible button over its rectangle takes the left drag (a handle) and
// the middle drag (pan); the wheel zooms about the pointer. Returns true when a drag committed.
bool graph_input(const char* id, const Axes& ax, GraphKind kind, const GraphScene& scene,
                 GraphPanel& panel, const GraphContext& ctx, std::optional<GraphHandle>& lit) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetCursorScreenPos(ax.lo);
    ImGui::InvisibleButton(
        id, ImVec2(std::max(1.0f, ax.hi.x - ax.lo.x), std::max(1.0f, ax.hi.y - ax.lo.y)),
        ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    const bool active = ImGui::IsItemActive();
    panel.hovered = panel.hovered || hovered || active;
    const glm::dvec2 g = ax.graph_at(io.MousePos);
    const glm::dvec2 tol = ax.per_pixel() * static_cast<double>(hit_pixels);
    bool committed = false;

    if (hovered && io.MouseWheel != 0.0f) panel.view.wheel(io.MouseWheel, g.x);
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
        panel.panning = true;
        panel.pan_x = io.MousePos.x;
    }
    if (panel.panning && active && ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        const double dx = io.MousePos.x - panel.pan_x;
        panel.view.pan(-dx * ax.per_pixel().x);
        panel.pan_x = io.MousePos.x;
    }

    GraphRect& rect = panel.rects[static_cast<std::size_t>(kind)];
    rect = {true, {ax.lo.x, ax.lo.y}, {ax.hi.x, ax.hi.y}, ax.y_lo, ax.y_hi};

    const bool mine = panel.editor.dragging() && panel.editor.handle().graph == kind;
    if (ctx.doc != nullptr && hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (const auto hit = hit_test(scene, kind, g, tol)) {
            panel.editor.begin(*ctx.doc, scene, *hit, g, tol);
            panel.frozen_y = glm::dvec2(ax.y_lo, ax.y_hi);
        }
    }
    if (mine) {
        lit = panel.editor.handle();
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
            panel.editor.cancel();
            if (ctx.status) ctx.status->set(info_message("Graph drag cancelled"), ctx.now);
        } else if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            committed = panel.editor.end();
        } else {
            if (auto msg = panel.editor.drag(scene, g); msg && ctx.status)
                ctx.status->set(std::move(*msg), ctx.now);
            ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
            // The value being changed, beside the pointer (above the plots' clipping).
            const std::string& text = panel.editor.readout();
            if (!text.empty()) {
                ImDrawList* fg = ImGui::GetForegroundDrawList();
                const ImVec2 size = ImGui::CalcTextSize(text.c_str());
                // Right of the pointer, kept inside the graphs' panel.
                const float right = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x - 6.0f;
                const ImVec2 at(std::max(ImGui::GetWindowPos().x + 6.0f,
                                         std::min(io.MousePos.x + 14.0f, right - size.x)),
                                io.MousePos.y - ImGui::GetFontSize() * 1.6f);
                fg->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f),
                                  ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                                  theme::rgba(20, 22, 26, 230), 3.0f);
                fg->AddText(at, theme::rgba(235, 238, 245), text.c_str());
            }
        }
    } else if (hovered && !panel.editor.dragging()) {
        lit = hit_test(scene, kind, g, tol);
        if (lit) {
            ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
            ImGui::SetTooltip("Drag: %s", describe(*lit).c_str());
        }
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) panel.panning = false;
    return committed;
}

// The y range of a graph: its frozen range during a drag on it, else from its series. A drag
// whose value is the pointer's height (a plateau, a bezier's speed or value, a key's place) keeps
// the range it began with: a scale following the value would move the value under the pointer.
// A sideways drag (a corner, k1, k2, a key's time) lets the range grow with what it changes.
glm::dvec2 y_range(const GraphPanel& panel, GraphKind kind, glm::dvec2 fitted) {
    if (!panel.frozen_y || !panel.editor.dragging() || panel.editor.handle().graph != kind)
        return fitted;
    const HandleKind h = panel.editor.handle().kind;
    const bool sideways = h == HandleKind::trapezoid_t1 || h == HandleKind::trapezoid_t2 ||
                          h == HandleKind::sine_k1 || h == HandleKind::sine_k2 ||
                          h == HandleKind::key_time;
    if (!sideways) return *panel.frozen_y;
    return {std::min(panel.frozen_y->x, fitted.x), std::max(panel.frozen_y->y, fitted.y)};
}

} // namespace

bool draw_motion_plots(const PlotSeries& data, const PlotCursor& cursor,
                       const std::vector<glm::dvec2>& live_v, double duration, float width,
                       float height, GraphPanel& panel, const GraphContext& ctx) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImGuiIO& io = ImGui::GetIO();
    if (!panel.editor.dragging()) panel.frozen_y.reset();

    // The switches above the graphs.
    ImGui::Checkbox("Acceleration", &panel.show_acceleration);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show a(t) = dv/dt under the other graphs");
    ImGui::SameLine();
    if (ImGui::SmallButton("Fit time (F)")) panel.view.fit();
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Drag a handle to edit the timing (one undo step per drag).\n"
                          "Wheel over a graph: zoom in time; middle drag: pan; F: fit.");
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float info_h = fs * 3.4f;
    const float plots_h = std::max(height - info_h - fs * 1.6f, fs * 12.0f);
    const float v_h = plots_h * (panel.show_acceleration ? 0.42f : 0.56f);
    const float s_h = panel.show_acceleration ? plots_h * 0.29f : plots_h - v_h;
    const float a_h = plots_h - v_h - s_h;
    const KeyedTiming& timing = data.timing;
    const int samples = std::clamp(static_cast<int>(width * 1.5f), 64, 2000);
    const GraphView& view = panel.view;
    if (!(panel.lines_timing == timing)) {
        panel.lines_timing = timing;
        for (SampledLine& line : panel.lines)
            line.samples = 0;
    }
    auto line = [&](std::size_t i, PlotQuantity q, double t0, double t1) -> const auto& {
        return sampled(panel.lines[i], timing, q, t0, t1, samples);
    };
    constexpr auto v_line = static_cast<std::size_t>(GraphKind::velocity);
    constexpr auto s_line = static_cast<std::size_t>(GraphKind::distance);
    constexpr auto a_line = static_cast<std::size_t>(GraphKind::acceleration);
    constexpr std::size_t a_whole = 3;

    GraphScene scene;
    scene.spec = ctx.doc != nullptr ? &ctx.doc->scene().motion : nullptr;
    scene.timing = &timing;
    scene.length = data.length;
    for (GraphRect& r : panel.rects)
        r.drawn = false;
    const bool was_hovered = panel.hovered;
    panel.hovered = false;
    bool committed = false;

    // Velocity: the scale follows the whole profile (not the window, so zooming keeps the
    // height), with room for the measured speed; a wild measurement (a very coarse table) is
    // clipped rather than flattening the profile.
    const glm::dvec2 pr = series_range(data.profile_velocity);
    const double profile_max = std::max(pr.y, 1e-6);
    const double measured_max = std::min(series_range(data.measured_velocity).y, 3.0 * profile_max);
    const double v_top = std::max({profile_max, measured_max, 1.0}) * 1.15;
    const double v_bottom = pr.x < 0.0 ? pr.x * 1.15 : 0.0;
    const glm::dvec2 vy = y_range(panel, GraphKind::velocity, {v_bottom, v_top});
    Axes va = draw_frame(dl, origin, ImVec2(width, v_h), vy.x, vy.y, view, "Velocity-time",
                         "v = ds/dt", duration);
    const auto& v_profile = line(v_line, PlotQuantity::velocity, view.t0(), view.t1());
    std::optional<GraphHandle> v_lit;
    committed =
        graph_input("##velocity_graph", va, GraphKind::velocity, scene, panel, ctx, v_lit) ||
        committed;
    dl->PushClipRect(va.lo, va.hi, true);
    // The measured speed is drawn thin over a wide profile: where they agree the profile's edges
    // frame it, where they do not the thin line stands alone.
    polyline(dl, va, v_profile, theme::profile_line, 3.5f);
    polyline(dl, va, data.measured_velocity, theme::measured_line, 1.4f);
    key_marks(dl, va, timing, true);
    for (const glm::dvec2& p : live_v)
        if (std::isfinite(p.y)) dl->AddCircleFilled(va.at(p.x, p.y), 1.8f, theme::measured_line);
    if (cursor.valid) {
        const ImVec2 c = va.at(cursor.t, cursor.v);
        cursor_line(dl, c.x, va);
        dl->AddCircleFilled(c, 5.0f, theme::cursor);
    }
    dl->PopClipRect();
    dl->PushClipRect(ImVec2(va.lo.x - 8.0f, va.lo.y - 8.0f), ImVec2(va.hi.x + 8.0f, va.hi.y + 2.0f),
                     true);
    draw_handles(dl, va, graph_handles(scene, GraphKind::velocity), v_lit);
    dl->PopClipRect();
    ImVec2 legend(va.lo.x + fs * 0.5f, va.hi.y - fs * 1.4f);
    legend_entry(dl, legend, theme::profile_line, "profile v(t)", 3.5f);
    legend_entry(dl, legend, theme::measured_line, "on screen", 1.4f);
    if (!v_lit && !panel.editor.dragging() && ImGui::IsWindowHovered())
        hover_readout(va, timing, data, duration, PlotQuantity::velocity);

    // Distance.
    const ImVec2 s_origin(origin.x, origin.y + v_h);
    const glm::dvec2 sy = y_range(panel, GraphKind::distance, {0.0, 1.1});
    Axes sa = draw_frame(dl, s_origin, ImVec2(width, s_h), sy.x, sy.y, view, "Distance-time",
                         "s(t)", duration);
    std::optional<GraphHandle> s_lit;
    committed =
        graph_input("##distance_graph", sa, GraphKind::distance, scene, panel, ctx, s_lit) ||
        committed;
    dl->PushClipRect(sa.lo, sa.hi, true);
    polyline(dl, sa, line(s_line, PlotQuantity::distance, view.t0(), view.t1()),
             theme::profile_line, 3.0f);
    key_marks(dl, sa, timing, false);
    if (cursor.valid) {
        const ImVec2 c = sa.at(cursor.t, cursor.s);
        cursor_line(dl, c.x, sa);
        dl->AddCircleFilled(c, 5.0f, theme::cursor);
    }
    dl->PopClipRect();
    dl->PushClipRect(ImVec2(sa.lo.x - 8.0f, sa.lo.y - 8.0f), ImVec2(sa.hi.x + 8.0f, sa.hi.y + 8.0f),
                     true);
    draw_handles(dl, sa, graph_handles(scene, GraphKind::distance), s_lit);
    dl->PopClipRect();
    if (!s_lit && !panel.editor.dragging() && ImGui::IsWindowHovered())
        hover_readout(sa, timing, data, duration, PlotQuantity::distance);

    // Acceleration (read-only): the profiles' closed-form a(t), scaled to the whole motion.
    if (panel.show_acceleration) {
        glm::dvec2 ar = series_range(line(a_whole, PlotQuantity::acceleration, 0.0, 1.0));
        const double span = std::max(ar.y - ar.x, 1e-6);
        ar = {ar.x - 0.1 * span, ar.y + 0.1 * span};
        const ImVec2 a_origin(origin.x, origin.y + v_h + s_h);
        Axes aa = draw_frame(dl, a_origin, ImVec2(width, a_h), ar.x, ar.y, view,
                             "Acceleration-time", "a = dv/dt", duration);
        std::optional<GraphHandle> a_lit;
        committed = graph_input("##acceleration_graph", aa, GraphKind::acceleration, scene, panel,
                                ctx, a_lit) ||
                    committed;
        dl->PushClipRect(aa.lo, aa.hi, true);
        polyline(dl, aa, line(a_line, PlotQuantity::acceleration, view.t0(), view.t1()),
                 theme::profile_line, 2.5f);
        key_marks(dl, aa, timing, false);
        if (cursor.valid) cursor_line(dl, aa.at(cursor.t, 0.0).x, aa);
        dl->PopClipRect();
        if (!panel.editor.dragging() && ImGui::IsWindowHovered())
            hover_readout(aa, timing, data, duration, PlotQuantity::acceleration);
    }

    // F over a graph fits its time window to the motion.
    if ((panel.hovered || was_hovered) && !io.WantTextInput && ImGui::IsKeyPressed('F', false))
        panel.view.fit();

    ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + plots_h));
    if (cursor.valid)
        text_line("t = " + format_readable(cursor.t, 3) + "   s = " + format_readable(cursor.s, 3) +
                  "   v = " + format_readable(cursor.v, 3));
    else
        ImGui::TextColored(theme::dim_text, "No motion: place at least two points");
    text_line(
        "Path length " + format_readable(data.length) + "   speed v L / T = " +
        format_readable(cursor.valid && duration > 0.0 ? cursor.v * data.length / duration : 0.0) +
        " units/s");
    if (cursor.valid) {
        ImGui::PushStyleColor(ImGuiCol_Text,
                              data.max_deviation > 0.02 ? theme::warning_text : theme::dim_text);
        text_line("max |on screen - v(t)| = " + format_readable(data.max_deviation, 3));
        ImGui::PopStyleColor();
    }
    return committed;
}

} // namespace mp
