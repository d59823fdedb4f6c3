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

void text_line(const std::string& text) {
    ImGui::TextUnformatted(text.c_str());
}

struct Axes {
    ImVec2 lo, hi; // plot rectangle in screen pixels
    double y_max = 1.0;
    ImVec2 at(double t, double y) const {
        const float x = lo.x + static_cast<float>(t) * (hi.x - lo.x);
        const float py = hi.y - static_cast<float>(y / y_max) * (hi.y - lo.y);
        return {x, py};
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
Axes draw_frame(ImDrawList* dl, ImVec2 origin, ImVec2 size, double y_max, const char* title,
                const char* y_label, double duration) {
    const float fs = ImGui::GetFontSize();
    const float left = fs * 3.2f, right = fs * 0.8f, top = fs * 1.7f, bottom = fs * 2.6f;
    Axes ax;
    ax.lo = ImVec2(origin.x + left, origin.y + top);
    ax.hi = ImVec2(origin.x + size.x - right, origin.y + size.y - bottom);
    ax.y_max = y_max;
    dl->AddRectFilled(ax.lo, ax.hi, theme::plot_background, 3.0f);
    dl->AddText(ImVec2(origin.x + fs * 0.2f, origin.y + fs * 0.15f),
                ImGui::GetColorU32(ImGuiCol_Text), title);

    // Horizontal grid and y ticks.
    const double ys = nice_tick_step(y_max, 4);
    for (double y = 0.0; y <= y_max + 1e-9; y += ys) {
        const ImVec2 p = ax.at(0.0, y);
        dl->AddLine(ImVec2(ax.lo.x, p.y), ImVec2(ax.hi.x, p.y), theme::plot_grid);
        const std::string label = format_readable(y, 3);
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        dl->AddText(ImVec2(ax.lo.x - ts.x - fs * 0.35f, p.y - ts.y * 0.5f), theme::plot_text,
                    label.c_str());
    }
    // Vertical grid and t ticks (normalized time, seconds in the axis label).
    for (int i = 0; i <= 10; ++i) {
        const double t = i / 10.0;
        const ImVec2 p = ax.at(t, 0.0);
        dl->AddLine(ImVec2(p.x, ax.lo.y), ImVec2(p.x, ax.hi.y), theme::plot_grid);
        if (i % 2 != 0) continue;
        const std::string label = format_readable(t, 2);
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        dl->AddText(ImVec2(p.x - ts.x * 0.5f, ax.hi.y + fs * 0.2f), theme::plot_text,
                    label.c_str());
    }
    dl->AddLine(ImVec2(ax.lo.x, ax.hi.y), ax.hi, theme::plot_axis, 1.0f);
    dl->AddLine(ax.lo, ImVec2(ax.lo.x, ax.hi.y), theme::plot_axis, 1.0f);

    const std::string x_label = "t  (normalized time; 1 = " + format_readable(duration) + " s)";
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

double series_max(const std::vector<glm::dvec2>& s) {
    double m = 0.0;
    for (const glm::dvec2& p : s)
        if (std::isfinite(p.y)) m = std::max(m, p.y);
    return m;
}

void hover_readout(const Axes& ax, const PlotSeries& data, double duration, bool velocity) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (mouse.x < ax.lo.x || mouse.x > ax.hi.x || mouse.y < ax.lo.y || mouse.y > ax.hi.y) return;
    if (!ImGui::IsWindowHovered()) return;
    const double t = std::clamp((mouse.x - ax.lo.x) / (ax.hi.x - ax.lo.x), 0.0f, 1.0f);
    const auto& profile = velocity ? data.profile_velocity : data.profile_distance;
    if (profile.size() < 2) return;
    const std::size_t i = std::min(profile.size() - 1,
                                   static_cast<std::size_t>(std::lround(t * (profile.size() - 1))));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddLine(ImVec2(mouse.x, ax.lo.y), ImVec2(mouse.x, ax.hi.y), theme::plot_axis);
    ImGui::BeginTooltip();
    if (velocity && !data.measured_velocity.empty()) {
        // Both speeds at one t: the measured sample nearest the pointer (at its interval's
        // midpoint) and the profile evaluated at that same t.
        const auto& measured = data.measured_velocity;
        const std::size_t j =
            std::min(measured.size() - 1, static_cast<std::size_t>(t * measured.size()));
        const double tj = measured[j].x;
        text_line("t = " + format_readable(tj, 3) + "  (" + format_readable(tj * duration) + " s)");
        text_line("v(t) = " + format_readable(evaluate(data.timing, tj).v));
        text_line("measured = " + format_readable(measured[j].y));
    } else {
        text_line("t = " + format_readable(profile[i].x, 3) + "  (" +
                  format_readable(profile[i].x * duration) + " s)");
        text_line((velocity ? "v(t) = " : "s(t) = ") + format_readable(profile[i].y));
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
        const ImVec2 top = ax.at(t, ax.y_max);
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

} // namespace

void draw_motion_plots(const PlotSeries& data, const PlotCursor& cursor,
                       const std::vector<glm::dvec2>& live_v, double duration, float width,
                       float height) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float info_h = fs * 3.4f;
    const float plots_h = std::max(height - info_h, fs * 12.0f);
    const float v_h = plots_h * 0.56f;
    const float s_h = plots_h - v_h;

    // Velocity: the scale follows the profile, with room for the measured speed; a wild
    // measurement (a very coarse table) is clipped rather than flattening the profile.
    const double profile_max = std::max(series_max(data.profile_velocity), 1e-6);
    const double measured_max = std::min(series_max(data.measured_velocity), 3.0 * profile_max);
    const double v_top = std::max({profile_max, measured_max, 1.0}) * 1.15;
    Axes va =
        draw_frame(dl, origin, ImVec2(width, v_h), v_top, "Velocity-time", "v = ds/dt", duration);
    dl->PushClipRect(va.lo, va.hi, true);
    // The measured speed is drawn thin over a wide profile: where they agree the profile's edges
    // frame it, where they do not the thin line stands alone.
    polyline(dl, va, data.profile_velocity, theme::profile_line, 3.5f);
    polyline(dl, va, data.measured_velocity, theme::measured_line, 1.4f);
    key_marks(dl, va, data.timing, true);
    for (const glm::dvec2& p : live_v)
        if (std::isfinite(p.y)) dl->AddCircleFilled(va.at(p.x, p.y), 1.8f, theme::measured_line);
    if (cursor.valid) {
        const ImVec2 c = va.at(cursor.t, cursor.v);
        cursor_line(dl, c.x, va);
        dl->AddCircleFilled(c, 5.0f, theme::cursor);
    }
    dl->PopClipRect();
    ImVec2 legend(va.lo.x + fs * 0.5f, va.hi.y - fs * 1.4f);
    legend_entry(dl, legend, theme::profile_line, "profile v(t)", 3.5f);
    legend_entry(dl, legend, theme::measured_line, "on screen", 1.4f);
    hover_readout(va, data, duration, true);

    const ImVec2 s_origin(origin.x, origin.y + v_h);
    Axes sa = draw_frame(dl, s_origin, ImVec2(width, s_h), 1.1, "Distance-time", "s(t)", duration);
    dl->PushClipRect(sa.lo, sa.hi, true);
    polyline(dl, sa, data.profile_distance, theme::profile_line, 3.0f);
    key_marks(dl, sa, data.timing, false);
    if (cursor.valid) {
        const ImVec2 c = sa.at(cursor.t, cursor.s);
        cursor_line(dl, c.x, sa);
        dl->AddCircleFilled(c, 5.0f, theme::cursor);
    }
    dl->PopClipRect();
    hover_readout(sa, data, duration, false);

    ImGui::Dummy(ImVec2(width, plots_h));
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
}

} // namespace mp
