#include "editor.hpp"

#include "handle_type_menu.hpp"

#include "panels.hpp"
#include "theme.hpp"
#include "widgets.hpp"

#include "core/format_number.hpp"
#include "core/motion_plot.hpp"
#include "core/sample_csv.hpp"
#include "core/scene_json.hpp"
#include "export/svg_import.hpp"
#include "io/file_io.hpp"
#include "io/image_file.hpp"
#include "io/scene_file.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <imgui.h>
#include <imgui_internal.h> // ClosePopupsExceptModals, GetTopMostPopupModal

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <system_error>

namespace mp {

namespace {

// The editor opens what it saves, and it saves curves still being built (one point, a Bezier
// short of its first segment); everything else the reader checks still applies.
constexpr SceneReadOptions editor_read_options{false};

// The scene's path as the document keeps it: absolute, resolved once when it is opened, so a
// working directory deleted later cannot break Save or autosave (issue 12). When the working
// directory is already gone the path stays as given.
std::filesystem::path resolved(const std::filesystem::path& p) {
    Expected<std::filesystem::path> absolute = absolute_path(p);
    return absolute ? *absolute : p;
}

std::filesystem::path with_extension(const std::filesystem::path& p, const char* ext,
                                     const char* fallback) {
    if (p.empty()) return fallback;
    std::filesystem::path out = p;
    out.replace_extension(ext);
    return out;
}

} // namespace

Editor::Editor(EditorOptions options)
    : m_options(std::move(options)), m_tools(CanvasStyle{}.tangent_scale),
      m_autosave(m_options.state_dir, m_options.autosave_interval), m_recent(m_options.state_dir) {}

glm::dvec2 Editor::scene_to_window(glm::dvec2 scene) const {
    return m_canvas_min + m_view.to_pixels(scene) / m_fb_scale;
}

bool Editor::modal_open() const {
    return m_file_dialog.is_open() || !m_unsaved.idle() || m_recovery.has_value() ||
           ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
}

void Editor::report(StatusMessage message) {
    say(std::move(message));
}

std::optional<std::filesystem::path> Editor::take_screenshot_request() {
    if (!m_screenshot_path || m_screenshot_delay > 0) return std::nullopt;
    auto p = std::move(m_screenshot_path);
    m_screenshot_path.reset();
    return p;
}

// -------------------------------------------------------------------------------------------------
// Start-up, files

void Editor::start_up() {
    m_started = true;
    const std::filesystem::path& path = m_options.scene_path;
    if (!path.empty()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            if (m_options.scene_given) {
                m_doc.reset(Scene{}, resolved(path));
                say(info_message("New scene: " + path.string() +
                                 " does not exist yet; Save (Ctrl+S) creates it"));
            } else {
                say(warning_message(path.string() + " not found: starting with an empty scene"));
            }
        } else {
            Expected<Scene> scene = read_scene_file(path, editor_read_options);
            if (scene) {
                m_doc.reset(std::move(scene).value(), resolved(path));
                m_recent.add(path);
                say(info_message("Opened " + path.string()));
            } else {
                say(error_message("Could not open " + scene.error().describe(),
                                  "Starting with an empty scene; the file was not changed"));
            }
        }
    }
    if (auto recovery = m_autosave.find_recovery()) {
        if (*recovery) {
            m_recovery = std::move(*recovery).value();
            m_open_recovery = true;
        } else {
            say(warning_message("A recovery copy exists but cannot be read: " +
                                recovery->error().describe()));
        }
    }
    m_fit_pending = true;
}

void Editor::do_new() {
    m_doc.reset(Scene{}, {});
    m_autosave.clear();
    m_tools.on_document_changed(m_doc);
    m_tools.select(-1);
    m_model.playback().pause(m_now);
    m_model.playback().rewind(m_now);
    m_fit_pending = true;
    say(info_message("New scene"));
}

void Editor::open_file(const std::filesystem::path& path) {
    Expected<Scene> scene = read_scene_file(path, editor_read_options);
    if (!scene) {
        // The current scene stays as it was (issue 5): only the message changes.
        say(error_message("Could not open " + scene.error().describe(),
                          "Your current scene is unchanged"));
        return;
    }
    m_doc.reset(std::move(scene).value(), resolved(path));
    m_recent.add(path);
    m_autosave.clear();
    m_tools.on_document_changed(m_doc);
    m_tools.select(-1);
    m_model.playback().rewind(m_now);
    m_fit_pending = true;
    say(info_message("Opened " + path.string()));
}

void Editor::do_save(const std::filesystem::path& path) {
    if (Status s = m_doc.save(path); !s) {
        say(error_message("Save failed: " + s.error().describe(),
                          "Pick another place with File > Save As"));
        carry_out(m_unsaved.saved(false));
        return;
    }
    m_recent.add(m_doc.path());
    m_autosave.clear();
    if (Status complete = check_curve_complete(m_doc.scene().curve); !complete)
        say(info_message("Saved " + m_doc.path().string(),
                         "Note: " + complete.error().message +
                             " before the command-line tools can play it"));
    else
        say(info_message("Saved " + m_doc.path().string()));
    carry_out(m_unsaved.saved(true));
}

void Editor::export_samples_csv(const std::filesystem::path& path) {
    const Motion* m = motion();
    if (m == nullptr) {
        say(error_message("Nothing to export: the scene has no valid motion"));
        return;
    }
    // The paper's loop (steps 1-5) at 200 steps, the last sample exactly at t = 1, through the one
    // CSV writer `motionpath sample` uses, so both exports read the same.
    std::ostringstream out;
    write_sample_csv(*m, 200, out);
    const std::string csv = std::move(out).str();
    if (Status st = write_file_atomically(path, csv); !st)
        say(error_message("Export failed: " + st.error().describe()));
    else
        say(info_message("Exported 201 samples (t, s, u, x, y, v) to " + path.string()));
}

void Editor::export_motion(const std::filesystem::path& path, exporting::ExportFormat format) {
    const Scene& scene = m_doc.scene();
    if (motion() == nullptr) {
        say(error_message("Nothing to export: the scene has no valid motion"));
        return;
    }
    if (Status complete = check_curve_complete(scene.curve); !complete) {
        say(error_message("Nothing to export: " + complete.error().message));
        return;
    }
    exporting::ExportOptions options;
    options.format = format;
    options.fps = scene.motion.fps;
    Expected<exporting::ExportResult> r = exporting::export_motion_file(scene, options, path);
    if (!r)
        say(error_message("Export failed: " + r.error().describe()));
    else
        say(info_message("Exported " + path.filename().string() + ". " + r->summary()));
}

void Editor::import_svg(const std::filesystem::path& path) {
    Expected<Scene> imported = exporting::import_svg_file(path);
    if (!imported) {
        say(error_message("Import failed: " + imported.error().describe()));
        return;
    }
    const std::size_t points = imported->curve.points.size();
    Expected<bool> r = m_doc.apply("Import SVG path", SetCurve{std::move(imported->curve)});
    if (!r) {
        say(error_message("Import refused: " + r.error().describe()));
        return;
    }
    m_tools.on_document_changed(m_doc);
    on_edit_committed();
    m_fit_pending = true;
    say(info_message("Imported " + path.filename().string() + ": a Bezier of " +
                         std::to_string(points) + " points",
                     "Undo brings the previous curve back"));
}

void Editor::on_file_chosen(const std::filesystem::path& path) {
    switch (m_file_dialog.purpose()) {
    case FileDialog::Purpose::open:
        open_file(path);
        break;
    case FileDialog::Purpose::save_as: {
        // Replacing another existing file needs a yes (issue 12); the scene's own file does not.
        std::error_code ec;
        const std::filesystem::path target = resolved(path);
        if (std::filesystem::exists(target, ec) && target != m_doc.path()) {
            m_replace_target = target;
            m_open_replace = true;
        } else {
            do_save(target);
        }
        break;
    }
    case FileDialog::Purpose::export_csv:
        export_samples_csv(path);
        break;
    case FileDialog::Purpose::export_png:
        // Two frames later, so the closing dialog is not in the picture.
        m_screenshot_path = path;
        m_screenshot_delay = 2;
        break;
    case FileDialog::Purpose::export_motion:
        export_motion(path, m_export_format);
        break;
    case FileDialog::Purpose::import_svg:
        import_svg(path);
        break;
    case FileDialog::Purpose::reference_image:
        choose_reference_image(path);
        break;
    case FileDialog::Purpose::sprite_image:
        choose_sprite(path);
        break;
    }
}

ReferenceImageSpec Editor::fresh_reference_spec() const {
    ReferenceImageSpec spec;
    const glm::dvec2 a = m_view.to_scene({0.0, m_view.canvas_size.y});
    const glm::dvec2 b = m_view.to_scene({m_view.canvas_size.x, 0.0});
    const glm::dvec2 lo = glm::min(a, b);
    const double width = std::abs(b.x - a.x);
    const bool fits = std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(width) &&
                      width > 0.0 && width <= max_coordinate && std::abs(lo.x) <= max_coordinate &&
                      std::abs(lo.y) <= max_coordinate;
    if (fits) {
        spec.origin = lo;
        spec.width = width;
    }
    return spec;
}

void Editor::choose_reference_image(const std::filesystem::path& path) {
    ReferenceImageSpec spec = m_doc.scene().reference_image.value_or(fresh_reference_spec());
    spec.path = relative_to_scene(m_doc.path(), path);
    if (!apply_once("Reference image", SetReferenceImage{spec})) return;
    on_edit_committed();
    // Said over an older warning about the image this one replaces (a read failure is said
    // after this, by the look, when it loads the file).
    say(info_message("Reference image: " + spec.path, "View > Reference image places it"));
}

void Editor::choose_sprite(const std::filesystem::path& path) {
    MovingObject object = m_doc.scene().object;
    object.shape = ObjectShape::sprite;
    object.sprite = relative_to_scene(m_doc.path(), path);
    if (!apply_once("Object sprite", SetObject{object})) return;
    on_edit_committed();
    say(info_message("Sprite: " + object.sprite, "View > Moving object turns and offsets it"));
}

namespace {

// Where an image picker starts: at the image the scene names when it is there, else in that
// image's folder when that is there, else in the scene file's folder (the working directory for
// a scene not saved yet).
std::filesystem::path image_dialog_start(const std::filesystem::path& scene_file,
                                         const std::string& image_path) {
    std::error_code ec;
    if (!image_path.empty()) {
        const std::filesystem::path image = resolve_scene_relative(scene_file, image_path);
        if (std::filesystem::is_regular_file(image, ec)) return image;
        if (std::filesystem::is_directory(image.parent_path(), ec)) return image.parent_path();
    }
    return scene_file.parent_path();
}

} // namespace

void Editor::carry_out(UnsavedChanges::Step step) {
    using Step = UnsavedChanges::Step;
    switch (step) {
    case Step::none:
        break;
    case Step::run:
        if (auto action = m_unsaved.pending_run()) perform(*action);
        break;
    case Step::ask:
        m_open_confirm = true;
        break;
    case Step::save:
        do_save({});
        break;
    case Step::choose_file:
        m_file_dialog.open(FileDialog::Purpose::save_as, "scene.json");
        break;
    }
}

void Editor::perform(PendingAction action) {
    switch (action) {
    case PendingAction::new_scene:
        do_new();
        break;
    case PendingAction::open:
        m_file_dialog.open(FileDialog::Purpose::open, m_doc.path());
        break;
    case PendingAction::quit:
        // Quitting clean or discarding on purpose: no recovery copy should be offered next time.
        m_autosave.clear();
        m_quit = true;
        break;
    }
}

void Editor::request_quit() {
    if (m_quit) return;
    carry_out(m_unsaved.request(PendingAction::quit, m_doc.dirty()));
}

// -------------------------------------------------------------------------------------------------
// Actions

void Editor::run_action(EditorAction action) {
    using A = EditorAction;
    switch (action) {
    case A::new_scene:
        carry_out(m_unsaved.request(PendingAction::new_scene, m_doc.dirty()));
        break;
    case A::open:
        carry_out(m_unsaved.request(PendingAction::open, m_doc.dirty()));
        break;
    case A::save:
        if (m_doc.path().empty())
            m_file_dialog.open(FileDialog::Purpose::save_as, "scene.json");
        else
            do_save({});
        break;
    case A::save_as:
        m_file_dialog.open(FileDialog::Purpose::save_as, m_doc.path().empty()
                                                             ? std::filesystem::path("scene.json")
                                                             : m_doc.path());
        break;
    case A::export_csv:
        m_file_dialog.open(FileDialog::Purpose::export_csv,
                           with_extension(m_doc.path(), ".csv", "samples.csv"));
        break;
    case A::export_png:
        m_file_dialog.open(FileDialog::Purpose::export_png,
                           with_extension(m_doc.path(), ".png", "screenshot.png"));
        break;
    case A::export_lottie:
    case A::export_css:
    case A::export_svg:
    case A::export_ae_keys:
    case A::export_frames_csv: {
        using F = exporting::ExportFormat;
        m_export_format = action == A::export_lottie    ? F::lottie
                          : action == A::export_css     ? F::css
                          : action == A::export_svg     ? F::svg
                          : action == A::export_ae_keys ? F::ae_keys
                                                        : F::csv;
        // Never the scene's own name: a Lottie file is .json too.
        const std::string suffix = m_export_format == F::lottie    ? ".lottie.json"
                                   : m_export_format == F::ae_keys ? ".ae-keys.txt"
                                   : m_export_format == F::csv
                                       ? ".frames.csv"
                                       : std::string(exporting::default_extension(m_export_format));
        const std::string stem = m_doc.path().empty() ? "motion" : m_doc.path().stem().string();
        m_file_dialog.open(FileDialog::Purpose::export_motion,
                           m_doc.path().empty() ? std::filesystem::path(stem + suffix)
                                                : m_doc.path().parent_path() / (stem + suffix));
        break;
    }
    case A::import_svg:
        m_file_dialog.open(FileDialog::Purpose::import_svg, "path.svg");
        break;
    case A::quit:
        request_quit();
        break;
    case A::undo:
    case A::redo: {
        const bool undo = action == A::undo;
        const std::string label(undo ? m_doc.undo_label() : m_doc.redo_label());
        const MotionSpec before = m_doc.scene().motion;
        if (undo ? m_doc.undo() : m_doc.redo()) {
            m_timeline.follow_keys(before, m_doc.scene().motion); // the key, not the index

            m_tools.on_document_changed(m_doc);
            on_edit_committed();
            say(info_message(std::string(undo ? "Undid: " : "Redid: ") + label));
        } else {
            say(info_message(undo ? "Nothing to undo" : "Nothing to redo"));
        }
        break;
    }
    case A::delete_point:
        if (m_timeline.selected_key() >= 0) { // Delete with a key selected deletes the key
            const StatusMessage m = m_timeline.delete_selected_key(m_doc);
            if (m.severity == Severity::info) on_edit_committed();
            say(m);
            break;
        }
        if (auto m = m_tools.delete_selected(m_doc)) {
            if (m->severity == Severity::info) on_edit_committed();
            say(std::move(*m));
        }
        break;
    case A::reset_view:
        fit_view();
        say(info_message("View reset to fit the curve"));
        break;
    case A::toggle_play:
        m_model.playback().toggle(m_now);
        say(info_message(m_model.playback().playing() ? "Playing" : "Paused"));
        break;
    case A::rewind:
        m_model.playback().rewind(m_now);
        m_model.restart_measurement();
        say(info_message("Rewound to t = 0"));
        break;
    case A::kind_linear:
        switch_kind(CurveKind::linear);
        break;
    case A::kind_catmull_rom:
        switch_kind(CurveKind::catmull_rom);
        break;
    case A::kind_bezier:
        switch_kind(CurveKind::bezier);
        break;
    case A::kind_hermite:
        switch_kind(CurveKind::hermite);
        break;
    case A::show_shortcuts:
        m_open_shortcuts = true;
        break;
    case A::show_about:
        m_open_about = true;
        break;
    case A::show_object_window:
        m_show_object_window = true;
        break;
    case A::show_reference_window:
        m_show_reference_window = true;
        break;
    }
}

void Editor::switch_kind(CurveKind kind) {
    say(curve_kind_message(m_doc.scene().curve, kind));
    if (m_doc.scene().curve.kind == kind) return;
    if (Expected<bool> r =
            m_doc.apply(std::string("Curve kind: ") + curve_kind_label(kind), SetCurveKind{kind});
        r && *r)
        on_edit_committed();
}

void Editor::on_edit_committed() {
    // The curve or motion changed: playback goes on from the current time, on the new path.
    m_model.on_edit_committed();
}

void Editor::fit_view() {
    // The curve's own box (it can leave the points' box) when it is built for this scene.
    SceneBounds b;
    const Scene& scene = m_doc.scene();
    if (motion() != nullptr && m_model.up_to_date()) {
        b = scene_bounds(scene, motion()->curve(), m_style.tangent_scale);
    } else if (!scene.curve.points.empty()) {
        b.lo = b.hi = scene.curve.points.front();
        for (const glm::dvec2& p : scene.curve.points)
            b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
    }
    const glm::dvec2 size = glm::max(m_canvas_size * m_fb_scale, glm::dvec2(1.0));
    m_view = ViewTransform::fit(b.lo, b.hi, size, 48.0 * pixel_scale());
    m_fit_pending = false;
    m_view_is_fit = true;
}

// -------------------------------------------------------------------------------------------------
// Derived data

// -------------------------------------------------------------------------------------------------
// Frame

void Editor::frame(double now) {
    m_now = now;
    ImGuiIO& io = ImGui::GetIO();
    m_fb_scale = io.DisplayFramebufferScale.x > 0.0f ? io.DisplayFramebufferScale.x : 1.0f;
    if (!m_started) guarded("Start-up", [&] { start_up(); });
    if (m_screenshot_delay > 0) --m_screenshot_delay;

    // Escape closes an open menu. ImGui closes popups on Escape only with keyboard navigation,
    // which the editor leaves off (Space is play/pause, not "activate"); without this a menu
    // stayed open after Escape and the next click on another menu title toggled that one shut.
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false) &&
        ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) &&
        ImGui::GetTopMostPopupModal() == nullptr)
        ImGui::ClosePopupsExceptModals();

    MenuState ms;
    ms.can_undo = m_doc.can_undo() && !m_doc.editing();
    ms.can_redo = m_doc.can_redo() && !m_doc.editing();
    ms.undo_label = m_doc.undo_label();
    ms.redo_label = m_doc.redo_label();
    ms.has_selection = m_tools.selected_point() >= 0;
    ms.playing = m_model.playback().playing();
    ms.style = &m_style;
    float menu_h = 0.0f;
    std::vector<EditorAction> actions = draw_menu_bar(ms, &menu_h);

    // The V menu (handle_type_menu.hpp) has the number keys while it is open.
    const bool keys_free = !io.WantTextInput && !modal_open() && !m_handle_menu_open;
    if (keys_free) {
        for (EditorAction a : shortcut_actions())
            if (!(a == EditorAction::reset_view && m_graphs.hovered)) // F over a graph fits it
                actions.push_back(a);
        // Space is play/pause when released without having panned (Space+drag pans).
        if (ImGui::IsKeyReleased(ImGui::GetKeyIndex(ImGuiKey_Space)) && !m_tools.space_panned())
            actions.push_back(EditorAction::toggle_play);
    }

    layout(menu_h);
    draw_left_panel();
    draw_canvas_window();
    for (EditorAction a : actions)
        guarded("That command", [&] { run_action(a); });
    m_model.rebuild();
    if (keys_free) key_shortcuts(); // after the rebuild: K keys the motion as it is now
    if (keys_free) spacing_shortcuts(m_spacing, m_model.status(), m_now);
    m_model.rebuild();
    if (m_fit_pending) fit_view();
    m_timeline.range().keep_playing_within(m_model.playback(), m_now, m_doc.scene().motion);
    m_model.advance(m_now);
    draw_timeline_window();
    draw_right_panel();
    draw_look_windows();
    // Images read (or their failure said) before the status bar is drawn this frame.
    m_look.sync(m_doc.scene(), m_doc.path(), motion(), m_doc.revision(), m_model.status(), m_now);

    m_model.status().set_advice(next_step_advice(m_doc.scene().curve));
    m_model.status().draw(0.0f, static_cast<float>(io.DisplaySize.y) - m_status_height,
                          io.DisplaySize.x, m_status_height, m_now);
    draw_modals();
    m_model.rebuild(); // a modal may have opened or restored a scene
    if (m_fit_pending) fit_view();

    // A continuous edit is closed by the widget or gesture that opened it; should one be missed
    // (a widget that vanished while held), close it here so undo is never blocked.
    if (m_doc.editing() && !ImGui::IsAnyItemActive() && !m_tools.dragging() &&
        !m_timeline.dragging() && !m_graphs.editor.dragging()) {
        if (m_doc.end_edit()) on_edit_committed();
    }

    guarded("Autosave failed", [&] {
        if (auto written = m_autosave.tick(m_now, m_doc); written && !*written)
            say(warning_message("Autosave failed: " + written->error().describe()));
    });
}

void Editor::layout(float menu_height) {
    const ImGuiIO& io = ImGui::GetIO();
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    const float fs = ImGui::GetFontSize();
    m_menu_height = menu_height;
    // Two lines (the message, the advice) and the padding around them.
    m_status_height = ImGui::GetTextLineHeight() * 2.0f + 10.0f * m_options.ui_scale;
    // Panels take a share of the width within comfortable limits; the canvas gets the rest and
    // never less than a quarter of the window.
    m_left_width = std::clamp(w * 0.21f, fs * 18.5f, fs * 23.0f);
    m_right_width = std::clamp(w * 0.28f, fs * 20.0f, fs * 34.0f);
    const float min_canvas = w * 0.25f;
    if (w - m_left_width - m_right_width < min_canvas) {
        const float f = std::max(0.0f, (w - min_canvas) / (m_left_width + m_right_width));
        m_left_width *= f;
        m_right_width *= f;
    }
    const float body_h = std::max(1.0f, h - m_menu_height - m_status_height);
    // The timeline takes a strip under the canvas (at most a third of its column).
    const float timeline_h = std::min(fs * 3.6f, body_h / 3.0f);
    m_canvas_min = {m_left_width, m_menu_height};
    m_canvas_size = {std::max(1.0f, w - m_left_width - m_right_width),
                     std::max(1.0f, body_h - timeline_h)};
    m_timeline_min = {m_left_width, m_menu_height + m_canvas_size.y};
    m_timeline_size = {m_canvas_size.x, timeline_h};
    m_plot_min = {w - m_right_width, m_menu_height};
    m_plot_size = {m_right_width, body_h};

    const glm::dvec2 fb_size = m_canvas_size * m_fb_scale;
    // A pending fit waits for the motion of the new scene (rebuilt later this frame) unless it
    // is already current, so the curve's own box is what gets framed.
    if (m_fit_pending && m_model.up_to_date()) {
        fit_view();
    } else if (fb_size != m_view.canvas_size) {
        // Until the user pans or zooms, the view follows the window and keeps the curve framed;
        // after that, resizing keeps their centre and zoom so nothing jumps under them.
        if (m_view_is_fit)
            fit_view();
        else
            m_view.canvas_size = fb_size;
    }
}

namespace {

constexpr ImGuiWindowFlags fixed_window =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

void section_header(const char* title) {
    ImGui::Spacing();
    ImGui::PushStyleColor(ImGuiCol_Text, theme::accent);
    ImGui::TextUnformatted(title);
    ImGui::PopStyleColor();
    ImGui::Separator();
    ImGui::Spacing();
}

} // namespace

void Editor::draw_left_panel() {
    ImGui::SetNextWindowPos(ImVec2(0.0f, m_menu_height));
    ImGui::SetNextWindowSize(ImVec2(m_left_width, static_cast<float>(m_plot_size.y)));
    ImGui::Begin("##controls", nullptr, fixed_window | ImGuiWindowFlags_NoTitleBar);
    PanelContext ctx{m_doc.scene(), m_model.status(),
                     m_tools,       m_model.playback(),
                     motion(),      m_model.derived().continuity_summary(),
                     m_now,         {}};
    ctx.joints = m_model.derived().joints();
    section_header("CURVE");
    draw_curve_panel(ctx);
    section_header("MOTION");
    m_timeline.keep_valid(m_doc.scene().motion);
    ctx.selected_span = m_timeline.selected_span();
    ctx.selected_key = m_timeline.selected_key();
    draw_motion_panel(ctx);
    section_header("PLAYBACK");
    draw_playback_panel(ctx, m_model.shown_time());
    apply_panel_edits(ctx.edits);
    section_header("SPACING");
    SpacingPanelContext spacing{m_spacing, m_model.playback(), m_doc, m_chart_drag,
                                m_model.status()};
    spacing.motion = m_model.up_to_date() ? motion() : nullptr;
    spacing.selected_span = m_timeline.selected_span();
    spacing.now = m_now;
    draw_spacing_panel(spacing);
    m_chart_geometry = spacing.chart;
    if (spacing.committed) on_edit_committed();
    ImGui::End();
}

void Editor::draw_look_windows() {
    if (!m_show_object_window && !m_show_reference_window) return;
    PanelContext ctx{m_doc.scene(), m_model.status(),
                     m_tools,       m_model.playback(),
                     motion(),      m_model.derived().continuity_summary(),
                     m_now,         {}};
    const bool browse_sprite =
        m_show_object_window &&
        draw_object_window(ctx, m_look, m_model.sample().t, &m_show_object_window);
    const bool browse_reference =
        m_show_reference_window &&
        draw_reference_window(ctx, m_look, m_doc.path(), fresh_reference_spec(),
                              &m_show_reference_window);
    apply_panel_edits(ctx.edits);
    const Scene& scene = m_doc.scene();
    if (browse_sprite)
        m_file_dialog.open(FileDialog::Purpose::sprite_image,
                           image_dialog_start(m_doc.path(), scene.object.sprite));
    if (browse_reference)
        m_file_dialog.open(FileDialog::Purpose::reference_image,
                           image_dialog_start(m_doc.path(), scene.reference_image
                                                                ? scene.reference_image->path
                                                                : std::string()));
}

bool Editor::apply_once(const std::string& label, const SceneEdit& edit) {
    const Expected<bool> r = m_doc.apply(label, edit);
    if (!r) say(error_message(r.error().describe()));
    return r && *r;
}

void Editor::apply_panel_edits(const std::vector<PanelEdit>& edits) {
    bool committed = false;
    for (const PanelEdit& e : edits) {
        switch (e.kind) {
        case PanelEdit::Kind::once:
            committed = apply_once(e.label, *e.edit) || committed;
            break;
        case PanelEdit::Kind::live:
            if (!m_doc.editing()) m_doc.begin_edit(e.label);
            if (Status s = m_doc.apply_in_edit(*e.edit); !s)
                say(error_message(s.error().describe()));
            break;
        case PanelEdit::Kind::end:
            if (m_doc.editing() && !m_tools.dragging()) committed = m_doc.end_edit() || committed;
            break;
        }
    }
    if (committed) on_edit_committed();
}

void Editor::draw_canvas_window() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(
        ImVec2(static_cast<float>(m_canvas_min.x), static_cast<float>(m_canvas_min.y)));
    ImGui::SetNextWindowSize(
        ImVec2(static_cast<float>(m_canvas_size.x), static_cast<float>(m_canvas_size.y)));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##canvas", nullptr,
                 fixed_window | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    ImGui::InvisibleButton(
        "canvas", ImVec2(static_cast<float>(m_canvas_size.x), static_cast<float>(m_canvas_size.y)),
        ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
            ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();

    CanvasInput in;
    const glm::dvec2 mouse(io.MousePos.x, io.MousePos.y);
    in.mouse = (mouse - m_canvas_min) * m_fb_scale;
    in.hovered = hovered;
    in.left_pressed = hovered && io.MouseClicked[0];
    in.left_down = io.MouseDown[0];
    in.left_released = io.MouseReleased[0];
    in.right_pressed = hovered && io.MouseClicked[1];
    in.middle_pressed = hovered && io.MouseClicked[2];
    in.middle_down = io.MouseDown[2];
    in.wheel = hovered ? io.MouseWheel : 0.0;
    in.space_down = !io.WantTextInput && ImGui::IsKeyDown(ImGui::GetKeyIndex(ImGuiKey_Space));
    in.shift = io.KeyShift;
    in.ctrl = io.KeyCtrl;
    in.alt = io.KeyAlt;
    in.escape_pressed = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    in.pixel_scale = pixel_scale();

    // The curve for inserting on it only when it was built from the scene as it is now.
    const Curve* curve = motion() != nullptr && m_model.up_to_date() ? &motion()->curve() : nullptr;
    // A key's diamond takes the press before the tools do (it sits above the path, off its points).
    if (!key_diamond_gesture(in.mouse, hovered)) {
        if (in.left_pressed) m_timeline.clear_key();
        CanvasTools::Result r = m_tools.update(m_doc, m_view, in, curve);
        if (r.message) say(std::move(*r.message));
        if (r.edit_committed) on_edit_committed();
        if (r.view_changed) m_view_is_fit = false;
    }
    HandleTypeMenuFrame menu =
        draw_handle_type_menu(m_doc, m_tools, !io.WantTextInput && !modal_open());
    m_handle_menu_open = menu.open;
    if (menu.message) say(std::move(*menu.message));
    if (menu.edited) on_edit_committed();

    // Overlays: the pointer's scene position, zoom, and a hint on an empty board.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 lo(static_cast<float>(m_canvas_min.x), static_cast<float>(m_canvas_min.y));
    const ImVec2 hi(lo.x + static_cast<float>(m_canvas_size.x),
                    lo.y + static_cast<float>(m_canvas_size.y));
    const float fs = ImGui::GetFontSize();
    if (m_doc.scene().curve.points.empty()) {
        const char* hint = "Click anywhere to place the first point";
        const ImVec2 ts = ImGui::CalcTextSize(hint);
        dl->AddText(ImVec2((lo.x + hi.x - ts.x) * 0.5f, (lo.y + hi.y - ts.y) * 0.5f),
                    theme::plot_text, hint);
    }
    if (hovered) {
        const glm::dvec2 at = m_view.to_scene(in.mouse);
        const std::string where =
            "x " + format_readable(at.x, 5) + "   y " + format_readable(at.y, 5) + "   zoom " +
            format_readable(m_view.pixels_per_unit / m_fb_scale, 3) + " px/unit";
        dl->AddText(ImVec2(lo.x + fs * 0.6f, hi.y - fs * 1.5f), theme::plot_text, where.c_str());
    }
    const int hp = m_tools.hovered_point();
    if (hp >= 0 && hp < static_cast<int>(m_doc.scene().curve.points.size())) {
        const glm::dvec2 p =
            scene_to_window(m_doc.scene().curve.points[static_cast<std::size_t>(hp)]);
        const std::string label = std::to_string(hp);
        dl->AddText(
            ImVec2(static_cast<float>(p.x) + fs * 0.6f, static_cast<float>(p.y) - fs * 1.3f),
            ImGui::GetColorU32(ImGuiCol_Text), label.c_str());
        ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    }
    if (m_tools.dragging()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    draw_key_diamonds();
    ImGui::End();
}

void Editor::draw_right_panel() {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(m_plot_min.x), m_menu_height));
    ImGui::SetNextWindowSize(ImVec2(m_right_width, static_cast<float>(m_plot_size.y)));
    ImGui::Begin("##plots", nullptr,
                 fixed_window | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    PlotCursor cursor;
    const Motion* m = motion();
    if (m != nullptr && m->curve().segment_count() > 0 && m_model.has_sample()) {
        const MotionSample& sample = m_model.sample();
        cursor.valid = true;
        cursor.t = sample.t;
        cursor.s = sample.s;
        cursor.v = sample.v;
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const GraphContext graphs{&m_doc, &m_model.status(), m_now};
    if (draw_motion_plots(m_model.derived().plot(), cursor, m_model.live_velocity(),
                          m_doc.scene().motion.duration(), avail.x, avail.y, m_graphs, graphs))
        on_edit_committed();
    ImGui::End();
}

void Editor::draw_modals() {
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    const float fs = ImGui::GetFontSize();

    // Recovery offer first: it decides which scene the rest of the session is about.
    if (m_open_recovery) {
        ImGui::OpenPopup("Recover unsaved work?");
        m_open_recovery = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings)) {
        if (m_recovery) {
            const std::string what =
                m_recovery->source.empty() ? "an untitled scene" : m_recovery->source.string();
            ImGui::Text("motionpath was closed with unsaved changes to %s.", what.c_str());
            ImGui::Text("A recovery copy from %s has %zu points.", m_recovery->saved_at.c_str(),
                        m_recovery->scene.curve.points.size());
            ImGui::Spacing();
            if (ImGui::Button("Restore", ImVec2(fs * 8, 0))) {
                m_doc.reset(m_recovery->scene, m_recovery->source);
                m_doc.mark_dirty();
                m_tools.on_document_changed(m_doc);
                m_fit_pending = true;
                // This editor's own copy replaces the dead one's (a copy exists at every moment).
                if (Status s = m_autosave.adopt(*m_recovery, m_doc); !s)
                    say(warning_message("Restored the recovery copy, but " + s.error().describe(),
                                        "Save (Ctrl+S) to keep it"));
                else
                    say(info_message("Restored the recovery copy", "Save (Ctrl+S) to keep it"));
                m_recovery.reset();
                ImGui::CloseCurrentPopup();
            }
            tooltip("Open the recovered scene (it stays unsaved until you save it).");
            ImGui::SameLine();
            if (ImGui::Button("Discard", ImVec2(fs * 8, 0))) {
                m_autosave.discard(*m_recovery);
                m_recovery.reset();
                say(info_message("Discarded the recovery copy"));
                ImGui::CloseCurrentPopup();
                // Copies of other editors that are gone are offered one after another.
                if (auto next = m_autosave.find_recovery(); next && *next) {
                    m_recovery = std::move(*next).value();
                    m_open_recovery = true;
                }
            }
            tooltip("Delete the recovery copy and keep the scene that was opened.");
        } else {
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    if (m_open_confirm) {
        ImGui::OpenPopup("Unsaved changes");
        m_open_confirm = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    m_confirm_visible = false;
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings)) {
        m_confirm_visible = true;
        const std::optional<PendingAction> then = m_unsaved.waiting();
        const char* before = then == PendingAction::quit        ? "quitting"
                             : then == PendingAction::new_scene ? "starting a new scene"
                                                                : "opening another scene";
        ImGui::Text("Save the changes to %s before %s?", m_doc.display_name().c_str(), before);
        ImGui::TextColored(theme::dim_text, "Your changes are lost if you don't save them.");
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(fs * 7, 0))) {
            ImGui::CloseCurrentPopup();
            guarded("Save failed",
                    [&] { carry_out(m_unsaved.answer_save(!m_doc.path().empty())); });
        }
        ImGui::SameLine();
        if (ImGui::Button("Don't save", ImVec2(fs * 7, 0))) {
            ImGui::CloseCurrentPopup();
            guarded("That command", [&] { carry_out(m_unsaved.answer_dont_save()); });
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            m_unsaved.answer_cancel();
        }
        ImGui::EndPopup();
    }

    if (auto chosen = m_file_dialog.draw(m_recent))
        guarded("That file operation", [&] { on_file_chosen(*chosen); });

    if (m_open_replace) {
        ImGui::OpenPopup("Replace file?");
        m_open_replace = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Replace file?", nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings)) {
        m_replace_visible = true;
        ImGui::Text("%s already exists. Replace it?", m_replace_target.string().c_str());
        ImGui::TextColored(theme::dim_text, "Its contents are lost if you replace it.");
        ImGui::Spacing();
        if (ImGui::Button("Replace", ImVec2(fs * 7, 0))) {
            ImGui::CloseCurrentPopup();
            m_replace_visible = false;
            guarded("Saving", [&] { do_save(m_replace_target); });
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            m_replace_visible = false;
            m_unsaved.dialog_closed();
            say(info_message("Not saved: " + m_replace_target.string() + " was left as it is"));
        }
        ImGui::EndPopup();
    } else {
        m_replace_visible = false;
    }
    // Closing the Save As dialog without saving abandons what was waiting for the save (unless
    // the replace question still stands between the dialog and the save).
    if (!m_file_dialog.is_open() && !m_open_replace && !m_replace_visible)
        m_unsaved.dialog_closed();

    if (m_open_shortcuts) {
        ImGui::OpenPopup("Keyboard shortcuts");
        m_open_shortcuts = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    bool open = true;
    if (ImGui::BeginPopupModal("Keyboard shortcuts", &open,
                               ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const auto& [keys, what] : shortcut_table()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextColored(theme::accent, "%s", keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(what);
            }
            ImGui::EndTable();
        }
        if (ImGui::Button("Close", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    if (m_open_about) {
        ImGui::OpenPopup("About motionpath");
        m_open_about = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    open = true;
    if (ImGui::BeginPopupModal("About motionpath", &open,
                               ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::TextUnformatted("motionpath 0.1");
        ImGui::Spacing();
        ImGui::TextUnformatted(
            "Build a path from control points, choose how a ball moves along it,");
        ImGui::TextUnformatted("and watch its velocity-time graph while it plays.");
        ImGui::Spacing();
        ImGui::TextColored(theme::dim_text, "After Md. Baharul Islam, \"Motion analysis using "
                                            "distance and velocity-time function\" (2012),");
        ImGui::TextColored(theme::dim_text, "with its equations implemented and corrected "
                                            "(docs/equations.md).");
        ImGui::Spacing();
        if (ImGui::Button("Close", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

// -------------------------------------------------------------------------------------------------
// Canvas

void Editor::draw_canvas(CanvasRenderer& renderer, glm::ivec2 framebuffer_size) {
    CanvasFrame frame;
    frame.scene = &m_doc.scene();
    const Motion* m = motion();
    frame.motion = m != nullptr && !m_doc.scene().curve.points.empty() ? m : nullptr;
    // The sample the model computed this frame: the ball is evaluated once, not again here.
    frame.t = m_model.sample().t;
    frame.sample = &m_model.sample();
    frame.show_ball = frame.motion != nullptr;
    frame.selected_point = m_tools.selected_point();
    frame.hovered_point = m_tools.hovered_point();
    const CanvasHit& hover = m_tools.hovered();
    if (hover.kind == CanvasHit::Kind::tangent_handle) {
        frame.hovered_tangent = hover.index;
        frame.hovered_tangent_in = hover.side == TangentSide::in;
        frame.hovered_point = -1;
    }
    frame.selected_tangent = m_tools.active_tangent();
    frame.selected_tangent_in = m_tools.active_tangent_side() == TangentSide::in;
    // The reference image and the object's shape and heading (ui/scene_look.hpp).
    m_look.sync(m_doc.scene(), m_doc.path(), m, m_doc.revision(), m_model.status(), m_now);
    frame.reference = m_look.reference();
    ObjectDrawing object;
    if (frame.motion) object = m_look.object(m_doc.scene(), *frame.motion, m_model.sample());
    frame.object = &object;

    // Sizes in the style are logical pixels; the renderer draws in framebuffer pixels.
    CanvasStyle style = m_style;
    const float s = static_cast<float>(pixel_scale());
    style.ball_radius_px *= s;
    style.point_radius_px *= s;
    style.curve_width_px *= s;

    // The frame dots and the ghosts, at the frames playback shows (spacing_view.hpp).
    m_spacing_view.update(m_spacing, frame.motion, m_doc.revision(),
                          m_model.playback().frame_step(), m_model.shown_time(),
                          style.ball_radius_px, s);
    frame.spacing = m_spacing_view.overlay();
    frame.onion = m_spacing_view.onion();

    const glm::ivec2 origin(
        static_cast<int>(std::lround(m_canvas_min.x * m_fb_scale)),
        framebuffer_size.y -
            static_cast<int>(std::lround((m_canvas_min.y + m_canvas_size.y) * m_fb_scale)));
    renderer.draw(frame, m_view, style, origin);
}

} // namespace mp
