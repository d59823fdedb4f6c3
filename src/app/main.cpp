// motionpath: `motionpath [SCENE]` opens the editor; `motionpath sample|info|render ...` runs a
// headless command (no display needed).
//
// The editor half: a GLFW window with a GL 3.3 core context, Dear ImGui's GLFW + OpenGL3
// backends, mp::load_gl through glfwGetProcAddress, and the frame loop around mp::Editor.
#include "app_options.hpp"
#include "frame_timer.hpp"
#include "key_latch.hpp"
#include "screenshot.hpp"
#include "test_report.hpp"

#include "cli/cli.hpp"
#include "render/canvas_renderer.hpp"
#include "render/gl_loader.hpp"
#include "ui/autosave.hpp"
#include "ui/editor.hpp"
#include "ui/theme.hpp"

#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

namespace {

void on_glfw_error(int code, const char* message) {
    std::fprintf(stderr, "motionpath: GLFW error %d: %s\n", code, message);
}

// The closing window asks the editor first (unsaved changes); the editor says when to quit.
void on_close_requested(GLFWwindow* window) {
    glfwSetWindowShouldClose(window, GLFW_FALSE);
    if (auto* editor = static_cast<mp::Editor*>(glfwGetWindowUserPointer(window)))
        editor->request_quit();
}

std::string window_title(const mp::Document& doc) {
    return doc.display_name() + (doc.dirty() ? " *" : "") + " - motionpath";
}

// --drag-test: presses on the middle control point and drags it around a circle of 60 logical
// pixels, one step per frame, through the same ImGui input the mouse would give.
class DragTest {
public:
    void before_new_frame(const mp::Editor& editor, int frame) {
        ImGuiIO& io = ImGui::GetIO();
        const auto& pts = editor.document().scene().curve.points;
        if (pts.empty()) return;
        if (frame == 0) return; // the first frame lays the window out
        if (frame == 1) {
            m_index = static_cast<int>(pts.size() / 2);
            m_start = editor.scene_to_window(pts[static_cast<std::size_t>(m_index)]);
            io.MousePos = ImVec2(static_cast<float>(m_start.x), static_cast<float>(m_start.y));
            io.MouseDown[0] = false;
            return;
        }
        const double a = 0.05 * (frame - 2);
        const glm::dvec2 p = m_start + 60.0 * glm::dvec2(std::cos(a) - 1.0, std::sin(a));
        io.MousePos = ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
        io.MouseDown[0] = true;
    }

private:
    int m_index = -1;
    glm::dvec2 m_start{0.0};
};

int run_editor(const mp::app::AppOptions& opts) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        std::fprintf(stderr, "motionpath: cannot initialise GLFW (is DISPLAY set?)\n");
        return mp::cli::exit_internal_error;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(opts.width, opts.height, "motionpath", nullptr, nullptr);
    if (window == nullptr) {
        std::fprintf(stderr, "motionpath: cannot create an OpenGL 3.3 core window\n");
        glfwTerminate();
        return mp::cli::exit_internal_error;
    }
    glfwMakeContextCurrent(window);
    // Frame-time mode measures work, not the display's refresh.
    glfwSwapInterval(opts.frames > 0 ? 0 : 1);
    const char* gl_error = nullptr;
    if (!mp::load_gl(glfwGetProcAddress, &gl_error)) {
        std::fprintf(stderr, "motionpath: %s\n", gl_error);
        glfwDestroyWindow(window);
        glfwTerminate();
        return mp::cli::exit_internal_error;
    }

    // HiDPI: where window coordinates are pixels (X11) the UI is scaled by the content scale;
    // where the framebuffer is larger than the window (macOS, Wayland) fonts are rasterized at the
    // framebuffer's density and ImGui's logical units stay window coordinates.
    float content_x = 1.0f, content_y = 1.0f;
    glfwGetWindowContentScale(window, &content_x, &content_y);
    int win_w = 0, win_h = 0, fb_w = 0, fb_h = 0;
    glfwGetWindowSize(window, &win_w, &win_h);
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    const float fb_scale = win_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(win_w) : 1.0f;
    const float ui_scale = std::max(1.0f, content_x / std::max(fb_scale, 1.0f));

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // the layout is computed, nothing to remember in the working dir
    mp::apply_dark_theme(ui_scale);
    mp::load_ui_font(15.0f * ui_scale, std::max(fb_scale, 1.0f));
    mp::app::KeyLatch key_latch;
    key_latch.install(window);       // before the backend, which chains to it
    mp::app::TestReport test_report; // MOTIONPATH_TEST_REPORT: the e2e tests' frame log
    test_report.install(window);     // chains to the latch; the backend chains to it
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    std::string renderer_error;
    std::unique_ptr<mp::CanvasRenderer> renderer = mp::CanvasRenderer::create(&renderer_error);
    if (!renderer) {
        std::fprintf(stderr, "motionpath: %s\n", renderer_error.c_str());
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
        return mp::cli::exit_internal_error;
    }

    mp::EditorOptions eo;
    eo.scene_path = opts.scene;
    eo.scene_given = opts.scene_given;
    // Scripted frame runs leave no recovery copy or recent-files entry behind.
    eo.state_dir = opts.frames > 0 ? std::filesystem::path{} : mp::default_state_dir();
    eo.ui_scale = ui_scale;
    mp::Editor editor(eo);
    glfwSetWindowUserPointer(window, &editor);
    glfwSetWindowCloseCallback(window, on_close_requested);

    mp::app::FrameTimer timer;
    int imgui_vertices = 0;
    DragTest drag;
    std::string title;
    for (int frame = 0; opts.frames == 0 || frame < opts.frames; ++frame) {
        // Idle frames wait for input (a shared machine stays quiet); playback, drags and the
        // measured mode run flat out.
        const bool busy = opts.frames > 0 || editor.playback().playing() ||
                          ImGui::IsAnyItemActive() || ImGui::IsAnyMouseDown();
        if (busy)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(0.1);

        timer.begin();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        key_latch.before_new_frame(window);
        if (opts.drag_test) drag.before_new_frame(editor, frame);
        ImGui::NewFrame();
        editor.frame(glfwGetTime());
        ImGui::Render();
        timer.mark("editor UI + motion");
        imgui_vertices = ImGui::GetDrawData()->TotalVtxCount;

        glfwGetFramebufferSize(window, &fb_w, &fb_h);
        glViewport(0, 0, fb_w, fb_h);
        glClearColor(0.135f, 0.142f, 0.160f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        editor.draw_canvas(*renderer, {fb_w, fb_h});
        timer.mark("canvas renderer");
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        timer.mark("ImGui draw");
        if (auto shot = editor.take_screenshot_request()) {
            mp::Status s = mp::app::write_framebuffer_png(*shot, fb_w, fb_h);
            editor.report(s ? mp::info_message("Screenshot saved to " + shot->string())
                            : mp::error_message("Screenshot failed: " + s.error().describe()));
        }
        glfwSwapBuffers(window);
        if (opts.report_frame_time) glFinish();
        timer.mark("swap + finish");
        timer.end();
        test_report.after_frame(frame, editor);

        const std::string t = window_title(editor.document());
        if (t != title) glfwSetWindowTitle(window, (title = t).c_str());
        if (editor.should_quit()) break;
    }

    if (opts.report_frame_time) {
        const auto& scene = editor.document().scene();
        std::printf("motionpath frame time: %zu control points (%s), %s, GL renderer %s\n",
                    scene.curve.points.size(), std::string(mp::to_string(scene.curve.kind)).c_str(),
                    opts.drag_test ? "dragging a point every frame" : "idle",
                    reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
        std::printf("ImGui vertices in the last frame: %d; a drag in progress at the end: %s\n",
                    imgui_vertices, editor.tools().dragging() ? "yes" : "no");
        std::fflush(stdout);
        timer.report(std::cout, 10);
    }

    renderer.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return mp::cli::exit_ok;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (!args.empty() && mp::cli::is_command(args[0]))
        return mp::cli::run(args, std::cout, std::cerr);
    // A mistyped command is not a scene name (`motionpath smaple x.json`).
    if (!args.empty()) {
        if (auto unknown = mp::cli::unknown_command_message(args[0])) {
            std::cerr << "motionpath: " << *unknown << "\n" << mp::app::app_usage();
            return mp::cli::exit_bad_input;
        }
    }

    std::string error;
    const auto opts = mp::app::parse_app_options(args, &error);
    if (!opts) {
        std::cerr << "motionpath: " << error << "\n" << mp::app::app_usage();
        return mp::cli::exit_bad_input;
    }
    if (opts->help) {
        std::cout << mp::app::app_usage();
        return mp::cli::exit_ok;
    }
    // Nothing may escape the frame loop as an exception; should one, it is our bug (exit 1).
    try {
        return run_editor(*opts);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "motionpath: internal error: %s\n", e.what());
        return mp::cli::exit_internal_error;
    }
}
