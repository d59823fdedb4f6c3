// The editor: menu bar, button panel, drawing board, velocity/distance plots and status bar (the
// paper's section 4 layout), the ImGui shell around an EditorModel (editor_model.hpp: document,
// derived data, playback, status; no ImGui). Each frame it runs the views over the model, applies
// the edits they return, and draws the canvas with mp::CanvasRenderer from the model's sample;
// the window, the GL context and the ImGui backends belong to the caller (src/app), so tests
// drive it headlessly with synthetic ImGui input.
//
// Per frame:   ImGui::NewFrame(); editor.frame(now); ImGui::Render();
//              editor.draw_canvas(renderer, framebuffer_size);  then ImGui's draw data.
#pragma once

#include "autosave.hpp"
#include "canvas_tools.hpp"
#include "document.hpp"
#include "editor_model.hpp"
#include "file_dialog.hpp"
#include "look_windows.hpp"
#include "menu_bar.hpp"
#include "panels.hpp"
#include "playback.hpp"
#include "scene_look.hpp"
#include "spacing_panel.hpp"
#include "status_bar.hpp"
#include "timeline.hpp"
#include "unsaved_changes.hpp"
#include "velocity_plot.hpp"

#include "core/motion.hpp"
#include "export/export_motion.hpp"
#include "render/canvas_renderer.hpp"
#include "view/view_transform.hpp"

#include <glm/vec2.hpp>

#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mp {

struct EditorOptions {
    // The scene to open at start; empty starts with an empty scene. A missing file starts an empty
    // scene that saves to this path when `scene_given` (it was named on the command line); a bad
    // file starts an empty, untitled scene. Either way the status bar says why.
    std::filesystem::path scene_path;
    bool scene_given = false;
    // Where the recovery copy and the recent-files list live; empty disables both.
    std::filesystem::path state_dir;
    double autosave_interval = Autosave::default_interval;
    // Logical-pixel scale of the UI on HiDPI screens where window coordinates are pixels (X11).
    float ui_scale = 1.0f;
};

class Editor {
public:
    explicit Editor(EditorOptions options);

    // Builds this frame's UI and handles its input. `now`: seconds on a monotonic clock.
    // Never throws; every problem becomes a status-bar message.
    void frame(double now);
    // Draws the drawing board into the current GL context (after ImGui::Render(), before ImGui's
    // draw data, which paints the panels around and the overlays on top of it).
    void draw_canvas(CanvasRenderer& renderer, glm::ivec2 framebuffer_size);

    // Opens `path` at once (no unsaved-changes question: the caller has asked). A bad file leaves
    // the current scene as it was and says why in the status bar.
    void open_file(const std::filesystem::path& path);

    // File > Export samples CSV: 201 samples of the motion (the paper's loop, t = i / 200), in the
    // format of `motionpath sample`. The outcome goes to the status bar.
    void export_samples_csv(const std::filesystem::path& path);
    // File > Export motion: the motion in another tool's format (Lottie, CSS, SVG, After Effects
    // keys, frames CSV) at the scene's fps and render's default 800 x 600 framing, written
    // atomically; the status bar gets the export's own error line (docs/export.md).
    void export_motion(const std::filesystem::path& path, exporting::ExportFormat format);
    // File > Import SVG path: the file's first <path> becomes the curve (a Bezier) in one undoable
    // step; the motion settings stay. A bad file is a status-bar error and changes nothing.
    void import_svg(const std::filesystem::path& path);

    // View > Reference image > Browse... and Moving object > Browse...: `path` (relative paths are
    // from the working directory, as the file dialog's) becomes the reference image, or the
    // sprite (and the object's shape a sprite), stored relative to the scene file; one undo step.
    // An image that cannot be read is the look's usual status-bar message, and the path is kept.
    // A first reference image is placed over the part of the scene the canvas shows (its width
    // the view's; the height follows the image), so it appears under the path at a useful size.
    void choose_reference_image(const std::filesystem::path& path);
    void choose_sprite(const std::filesystem::path& path);

    // Window close and File > Quit: asks first when there are unsaved changes.
    void request_quit();
    bool should_quit() const { return m_quit; }

    // File > Export screenshot: the path to write the next rendered frame to (taken once).
    std::optional<std::filesystem::path> take_screenshot_request();
    // Lets the caller report an outcome (the screenshot's) in the status bar.
    void report(StatusMessage message);

    // --- State, for tests and the app's frame-time mode ------------------------------------------
    EditorModel& model() { return m_model; }
    const EditorModel& model() const { return m_model; }
    Document& document() { return m_model.document(); }
    const Document& document() const { return m_model.document(); }
    const StatusBar& status() const { return m_model.status(); }
    const CanvasTools& tools() const { return m_tools; }
    const SceneLook& look() const { return m_look; } // the images as read for the canvas
    Playback& playback() { return m_model.playback(); }
    const ViewTransform& view() const { return m_view; }
    const CanvasStyle& style() const { return m_style; }
    // The motion built from the current scene; null when the scene is invalid.
    const Motion* motion() const { return m_model.motion(); }
    const PlotSeries& plot_data() const { return m_model.derived().plot(); }
    const std::vector<glm::dvec2>& live_velocity() const { return m_model.live_velocity(); }
    // The ball's normalized time this frame.
    double ball_t() const { return m_model.sample().t; }
    glm::dvec2 ball_position() const { return m_model.sample().position; }
    // Canvas and plot rectangles in logical window pixels (after the first frame).
    glm::dvec2 canvas_origin() const { return m_canvas_min; }
    glm::dvec2 canvas_size() const { return m_canvas_size; }
    glm::dvec2 plot_origin() const { return m_plot_min; }
    glm::dvec2 plot_size() const { return m_plot_size; }
    // The timeline under the canvas (timeline_view.hpp) and its key selection.
    glm::dvec2 timeline_origin() const { return m_timeline_min; }
    glm::dvec2 timeline_size() const { return m_timeline_size; }
    const KeyTimeline& timeline() const { return m_timeline; }
    const GraphPanel& graphs() const { return m_graphs; }
    // The spacing display and onion skin (view settings, spacing_view.hpp) and what they drew.
    SpacingSettings& spacing_settings() { return m_spacing; }
    const SpacingView& spacing_view() const { return m_spacing_view; }
    const SpacingChartGeometry& spacing_chart() const { return m_chart_geometry; }
    bool chart_dragging() const { return m_chart_drag.dragging(); }
    // Where a scene point is in logical window pixels.
    glm::dvec2 scene_to_window(glm::dvec2 scene) const;
    // True while a modal (file dialog, confirmation, recovery offer, help) is open.
    bool modal_open() const;
    bool recovery_offered() const { return m_recovery.has_value(); }
    // True while the "save changes before ...?" question is on screen.
    bool asking_to_save() const { return m_confirm_visible; }
    // True while Save As asks whether to replace an existing file.
    bool asking_to_replace() const { return m_replace_visible || m_open_replace; }

private:
    void start_up();
    void run_action(EditorAction action);
    // Carries out what the unsaved-changes flow says to do next.
    void carry_out(UnsavedChanges::Step step);
    void perform(PendingAction action);
    void do_new();
    void do_save(const std::filesystem::path& path);
    void on_file_chosen(const std::filesystem::path& path);
    void on_edit_committed();
    void switch_kind(CurveKind kind);
    // One undoable edit; true when it changed the scene (a refused one is said in the status bar).
    bool apply_once(const std::string& label, const SceneEdit& edit);
    // Applies what the panels returned this frame, in order.
    void apply_panel_edits(const std::vector<PanelEdit>& edits);
    void fit_view();
    ReferenceImageSpec fresh_reference_spec() const; // see choose_reference_image

    void layout(float menu_height);
    void draw_left_panel();
    void draw_canvas_window();
    void draw_right_panel();
    void draw_look_windows(); // View > Moving object, Reference image (look_windows.hpp)
    // K, the frame steps and Delete with a key selected; the timeline; key diamonds on the canvas.
    void key_shortcuts();
    void draw_timeline_window();
    // A press on a key's diamond starts sliding its place; true when the canvas input is taken.
    bool key_diamond_gesture(glm::dvec2 mouse_px, bool hovered);
    void draw_key_diamonds();
    void draw_modals();
    void say(StatusMessage m) { m_model.status().set(std::move(m), m_now); }
    // Runs `f`; an exception from it (std::filesystem errors: a deleted working directory, a
    // path the OS refuses) becomes an error in the status bar instead of ending the frame loop.
    template <class F>
    void guarded(const char* what, F&& f) noexcept {
        try {
            f();
        } catch (const std::filesystem::filesystem_error& e) {
            say(error_message(std::string(what) + ": " + e.code().message() +
                                  (e.path1().empty() ? "" : " (" + e.path1().string() + ")"),
                              "Check the file's folder and permissions, then try again"));
        } catch (const std::exception& e) {
            say(error_message(std::string(what) + ": " + e.what()));
        }
    }
    double pixel_scale() const { return m_fb_scale * m_options.ui_scale; }

    EditorOptions m_options;
    EditorModel m_model;
    Document& m_doc = m_model.document(); // the model's, for brevity
    CanvasTools m_tools;
    Autosave m_autosave;
    RecentFiles m_recent;
    FileDialog m_file_dialog;
    SceneLook m_look; // the reference image, sprite and heading the canvas draws
    bool m_show_object_window = false;
    bool m_show_reference_window = false;
    exporting::ExportFormat m_export_format = exporting::ExportFormat::lottie;
    CanvasStyle m_style;
    ViewTransform m_view;

    // Layout (logical pixels).
    glm::dvec2 m_canvas_min{0.0}, m_canvas_size{0.0};
    glm::dvec2 m_plot_min{0.0}, m_plot_size{0.0};
    glm::dvec2 m_timeline_min{0.0}, m_timeline_size{0.0};
    KeyTimeline m_timeline;
    GraphPanel m_graphs; // the graphs' time window and drag (velocity_plot.hpp)
    SpacingSettings m_spacing;
    SpacingView m_spacing_view;
    SpacingChartDrag m_chart_drag;
    SpacingChartGeometry m_chart_geometry;
    float m_left_width = 0.0f, m_right_width = 0.0f, m_menu_height = 0.0f, m_status_height = 0.0f;
    double m_fb_scale = 1.0;

    double m_now = 0.0;
    bool m_started = false;
    bool m_fit_pending = true;
    bool m_handle_menu_open = false; // the V menu (handle_type_menu.hpp) is open
    bool m_view_is_fit = false;      // the view is a fit the user has not panned or zoomed since
    bool m_quit = false;
    UnsavedChanges m_unsaved;
    bool m_open_confirm = false; // the modal opens on the next draw
    bool m_confirm_visible = false;
    bool m_open_shortcuts = false;
    bool m_open_about = false;
    std::optional<Autosave::Recovery> m_recovery;
    std::filesystem::path m_replace_target; // Save As onto an existing file, asked first
    bool m_open_replace = false;
    bool m_replace_visible = false;
    bool m_open_recovery = false;
    std::optional<std::filesystem::path> m_screenshot_path;
    int m_screenshot_delay = 0;
};

} // namespace mp
