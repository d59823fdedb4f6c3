// The velocity-time and distance-time plots of the headless `render --plot` (the paper's fig. 9),
// drawn with the same Painter and shaders as the canvas. The editor draws the same series with
// ImGui; both take their numbers from core/motion_plot.hpp.
#pragma once

#include <core/motion.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mp {

// Everything the plots show that does not depend on the current t: computed once per motion.
struct PlotSeries {
    KeyedTiming timing;                        // for the value under the cursor
    std::vector<glm::dvec2> profile_velocity;  // (t, v(t)), profile_velocity_series
    std::vector<glm::dvec2> measured_velocity; // (t, speed from real positions), normalized by L
    std::vector<glm::dvec2> profile_distance;  // (t, s(t))
    // (t_i, sum of chords |P(t_k) - P(t_k-1)| for k <= i, over L): how far the ball really got,
    // measured on its positions the same way as measured_velocity. 0 on a zero-length path.
    std::vector<glm::dvec2> measured_distance;
    double v_max = 1.0; // largest v in either velocity series (>= 1, the mean speed)

    // Precondition: n >= 1 (clamped). Cost: 2 (n + 1) Motion::at plus the profile evaluations.
    static PlotSeries compute(const Motion& motion, int n = 240);
};

struct PlotStyle {
    glm::vec4 background{0.10f, 0.11f, 0.13f, 1.0f};
    glm::vec4 frame{0.32f, 0.33f, 0.37f, 1.0f};
    glm::vec4 grid{0.17f, 0.18f, 0.21f, 1.0f};
    glm::vec4 text{0.78f, 0.79f, 0.83f, 1.0f};
    glm::vec4 profile{0.30f, 0.75f, 0.95f, 1.0f};  // the canvas's curve colour
    glm::vec4 measured{0.95f, 0.55f, 0.20f, 1.0f}; // the canvas's trace colour
    glm::vec4 cursor{0.98f, 0.25f, 0.45f, 1.0f};   // the canvas's ball colour
    float profile_width_px = 2.0f;
    float measured_width_px = 1.5f;
};

enum class PlotKind { velocity, distance };

// Where one plot's data area lies inside the plots' rectangle (pixels, origin top-left, y down)
// and how (t, value) maps into it: t in [0, 1] left to right, value in [0, y_max] bottom to top.
struct PlotLayout {
    glm::dvec2 lo{0.0}, hi{0.0}; // data area corners (top-left, bottom-right)
    double y_max = 1.0;
    int text_scale = 1;
    glm::dvec2 to_pixels(double t, double value) const;
};
// The velocity plot fills the top half of `size`, the distance plot the bottom half.
PlotLayout plot_layout(PlotKind kind, glm::ivec2 size, const PlotSeries& series);

class PlotRenderer {
public:
    // Precondition: load_gl() succeeded for the current context. nullptr and the shader log in
    // `error` when the shaders do not build. Draw and destroy it while that context is current.
    static std::unique_ptr<PlotRenderer> create(std::string* error = nullptr);
    ~PlotRenderer();
    PlotRenderer(const PlotRenderer&) = delete;
    PlotRenderer& operator=(const PlotRenderer&) = delete;

    // Draws both plots with the cursor at normalized time t (clamped to [0, 1]) into the
    // framebuffer rectangle at `viewport_origin` (GL window coordinates) of `size` pixels,
    // clearing it to style.background. The cursor is a 1.5 px line centred on the pixel column
    // floor(layout.to_pixels(t, 0).x), so that column is solid cursor colour. GL state is
    // restored as by CanvasRenderer::draw.
    void draw(const PlotSeries& series, double t, glm::ivec2 viewport_origin, glm::ivec2 size,
              const PlotStyle& style = {});

private:
    PlotRenderer() = default;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace mp
