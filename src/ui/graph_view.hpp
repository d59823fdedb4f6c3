// The time window of the graphs beside the canvas (velocity, distance, acceleration): which part
// of the motion they show, zoomed and panned in time, and the frozen y scale of a drag. No ImGui:
// velocity_plot.cpp feeds it the wheel, the middle-drag and F; tests/ui/graph_edit_test.cpp
// drives it directly. Times are normalized over the whole motion (0 = first key, 1 = last key),
// the x axis the graphs have always had.
#pragma once

namespace mp {

class GraphView {
public:
    // The narrowest window (normalized time): about 1/10 000 of the motion, enough to see one
    // frame of a 1000 s motion at 10 fps spread over the graph.
    static constexpr double min_width = 1e-4;

    double t0() const { return m_t0; }
    double t1() const { return m_t1; }
    double width() const { return m_t1 - m_t0; }
    bool fitted() const { return m_t0 == 0.0 && m_t1 == 1.0; }

    // Screen x (pixels, the plot's left edge at x0, right edge at x1) of normalized time t and
    // back.
    double x_of(double t, double x0, double x1) const;
    double t_at(double x, double x0, double x1) const;

    // Zooms about normalized time `about` (kept under the pointer): factor > 1 zooms in. The window
    // stays inside [0, 1] and at least min_width wide.
    void zoom(double factor, double about);
    // The mouse wheel: one notch (wheel = +-1) zooms by 1.25 about `about`.
    void wheel(double notches, double about);
    // Shifts the window by dt (normalized time), stopping at 0 and 1.
    void pan(double dt);
    // F: the whole motion.
    void fit();
    // Sets the window directly (clamped as zoom does).
    void set(double t0, double t1);

private:
    double m_t0 = 0.0, m_t1 = 1.0;
};

} // namespace mp
