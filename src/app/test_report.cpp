#include "test_report.hpp"

#include "core/message_text.hpp"
#include "ui/editor.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace mp::app {

namespace {

// GLFW callbacks carry no user data we can spare (ImGui's backend owns the window pointer), so the
// counters are process-wide; there is one editor window per process.
struct InputCounts {
    long keys = 0;
    long buttons = 0;
    double mouse_x = -1.0, mouse_y = -1.0;
    GLFWkeyfun next_key = nullptr;
    GLFWmousebuttonfun next_button = nullptr;
    GLFWcursorposfun next_cursor = nullptr;
};
InputCounts g_input;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    if (action == GLFW_RELEASE) ++g_input.keys;
    if (g_input.next_key) g_input.next_key(window, key, scancode, action, mods);
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
    if (action == GLFW_RELEASE) ++g_input.buttons;
    if (g_input.next_button) g_input.next_button(window, button, action, mods);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    g_input.mouse_x = x;
    g_input.mouse_y = y;
    if (g_input.next_cursor) g_input.next_cursor(window, x, y);
}

} // namespace

TestReport::TestReport() {
    const char* path = std::getenv("MOTIONPATH_TEST_REPORT");
    if (path == nullptr || path[0] == '\0') return;
    m_file = std::fopen(path, "a");
    if (m_file == nullptr)
        std::perror(("motionpath: MOTIONPATH_TEST_REPORT " + std::string(path)).c_str());
}

TestReport::~TestReport() {
    if (m_file) std::fclose(m_file);
}

void TestReport::install(GLFWwindow* window) {
    if (!active()) return;
    g_input.next_key = glfwSetKeyCallback(window, on_key);
    g_input.next_button = glfwSetMouseButtonCallback(window, on_button);
    g_input.next_cursor = glfwSetCursorPosCallback(window, on_cursor);
}

void TestReport::after_frame(int frame, Editor& editor) {
    if (!active()) return;
    const Document& doc = editor.document();
    const Playback& playback = editor.playback();
    const bool gesture = editor.tools().dragging() || editor.timeline().dragging() ||
                         editor.graphs().editor.dragging() || editor.chart_dragging();
    char numbers[512];
    std::snprintf(numbers, sizeof numbers,
                  "frame=%d keys=%ld buttons=%ld mouse=%.0f,%.0f revision=%llu dirty=%d points=%zu "
                  "selected=%d dragging=%d playing=%d t=%.6f modal=%d asking=%d motion_keys=%zu "
                  "key=%d range=%ld,%ld replacing=%d",
                  frame, g_input.keys, g_input.buttons, g_input.mouse_x, g_input.mouse_y,
                  static_cast<unsigned long long>(doc.revision()), doc.dirty() ? 1 : 0,
                  doc.scene().curve.points.size(), editor.tools().selected_point(), gesture ? 1 : 0,
                  playback.playing() ? 1 : 0, editor.ball_t(), editor.modal_open() ? 1 : 0,
                  editor.asking_to_save() ? 1 : 0, doc.scene().motion.keys.size(),
                  editor.timeline().selected_key(),
                  editor.timeline().range().active() ? editor.timeline().range().in_frame() : -1L,
                  editor.timeline().range().active() ? editor.timeline().range().out_frame() : -1L,
                  editor.asking_to_replace() ? 1 : 0);
    // The spacing display and onion skin (spacing_e2e.sh): how many dots and ghosts were drawn,
    // the frame shown, and the scene -> window map (window = (ox + k x, oy - k y)).
    const SpacingView& spacing = editor.spacing_view();
    const glm::dvec2 origin = editor.scene_to_window({0.0, 0.0});
    const double k = editor.scene_to_window({1.0, 0.0}).x - origin.x;
    const SpacingChartGeometry& chart = editor.spacing_chart();
    char more[320];
    std::snprintf(
        more, sizeof more,
        " dots=%zu ghosts=%zu shown_frame=%ld map=%.6f,%.6f,%.9f chart=%d,%d,%.3f,%.3f,%.3f",
        spacing.overlay() ? spacing.overlay()->ticks.size() : std::size_t{0},
        spacing.onion() ? spacing.onion()->ghosts.size() : std::size_t{0}, spacing.current_frame(),
        origin.x, origin.y, k, chart.shown ? 1 : 0, chart.span, chart.x0, chart.x1, chart.y);
    // Where the canvas draws (orient_e2e.sh computes pixels from these): the ball in scene
    // units, the view's centre and zoom, the canvas rectangle in window pixels.
    char placement[256];
    const ViewTransform& view = editor.view();
    std::snprintf(placement, sizeof placement,
                  " ball=%.6f,%.6f view=%.6f,%.6f,%.9f canvas=%.1f,%.1f,%.1f,%.1f",
                  editor.ball_position().x, editor.ball_position().y, view.center.x, view.center.y,
                  view.pixels_per_unit, editor.canvas_origin().x, editor.canvas_origin().y,
                  editor.canvas_size().x, editor.canvas_size().y);
    const std::string line = std::string(numbers) + more + placement +
                             " status=" + printable_text(editor.status().message().text) + " .\n";
    std::fputs(line.c_str(), m_file);
    std::fflush(m_file);
}

} // namespace mp::app
