#include "editor.hpp"

#include "panels.hpp"
#include "theme.hpp"
#include "widgets.hpp"

#include "core/motion_plot.hpp"
#include "io/file_io.hpp"
#include "io/scene_file.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace mp {

namespace {

// The editor opens what it saves, and it saves curves still being built (one point, a Bezier
// short of its first segment); everything else the reader checks still applies.
constexpr SceneReadOptions editor_read_options{false};

// How many displayed-frame speed samples the plot keeps (about 20 s at 60 fps).
constexpr std::size_t max_live_samples = 1200;

std::string continuity_summary(const Curve& curve) {
    if (curve.segment_count() < 2) return {};
    int counts[4] = {0, 0, 0, 0};
    for (Continuity c : curve.joint_continuity())
        ++counts[static_cast<int>(c)];
    std::string out;
    // Strongest first: a smooth curve reads "9 x C2", a kinked one "7 x C2, 2 x C0".
    for (int i = 3; i >= 0; --i) {
        if (counts[i] == 0) continue;
        if (!out.empty()) out += ", ";
        out +=
            std::to_string(counts[i]) + " x " + std::string(to_string(static_cast<Continuity>(i)));
    }
    return out;
}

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
    return m_file_dialog.is_open() || m_pending != Pending::none || m_recovery.has_value() ||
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
    m_playback.pause(m_now);
    m_playback.rewind(m_now);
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
    m_playback.rewind(m_now);
    m_fit_pending = true;
    say(info_message("Opened " + path.string()));
}

void Editor::do_save(const std::filesystem::path& path) {
    if (Status s = m_doc.save(path); !s) {
        say(error_message("Save failed: " + s.error().describe(),
                          "Pick another place with File > Save As"));
        m_pending = Pending::none;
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
    if (m_pending != Pending::none) continue_pending();
}

void Editor::export_samples_csv(const std::filesystem::path& path) {
    const Motion* m = motion();
    if (m == nullptr) {
        say(error_message("Nothing to export: the scene has no valid motion"));
        return;
    }
    // The paper's loop (steps 1-5) at 200 steps, the last sample exactly at t = 1, in the format
    // of `motionpath sample` (header t,s,u,x,y,v; %.17g), so both exports read the same.
    std::string csv = "t,s,u,x,y,v\n";
    MotionStepper stepper(*m, 200);
    char line[256];
    while (!stepper.done()) {
        const MotionSample s = stepper.next();
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.t, s.s,
                      s.param.global(), s.position.x, s.position.y, s.v);
        csv += line;
    }
    if (Status st = write_file_atomically(path, csv); !st)
        say(error_message("Export failed: " + st.error().describe()));
    else
        say(info_message("Exported 201 samples (t, s, u, x, y, v) to " + path.string()));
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
    }
}

void Editor::confirm_then(Pending pending) {
    m_pending = pending;
    if (m_doc.dirty()) {
        m_open_confirm = true;
        return;
    }
    continue_pending();
}

void Editor::continue_pending() {
    const Pending p = m_pending;
    m_pending = Pending::none;
    switch (p) {
    case Pending::new_scene:
        do_new();
        break;
    case Pending::open:
        m_file_dialog.open(FileDialog::Purpose::open, m_doc.path());
        break;
    case Pending::quit:
        // Quitting clean or discarding on purpose: no recovery copy should be offered next time.
        m_autosave.clear();
        m_quit = true;
        break;
    case Pending::none:
        break;
    }
}

void Editor::request_quit() {
    if (m_quit) return;
    confirm_then(Pending::quit);
}

// -------------------------------------------------------------------------------------------------
// Actions

void Editor::run_action(EditorAction action) {
    using A = EditorAction;
    switch (action) {
    case A::new_scene:
        confirm_then(Pending::new_scene);
        break;
    case A::open:
        confirm_then(Pending::open);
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
    case A::quit:
        request_quit();
        break;
    case A::undo:
    case A::redo: {
        const bool undo = action == A::undo;
        const std::string label(undo ? m_doc.undo_label() : m_doc.redo_label());
        if (undo ? m_doc.undo() : m_doc.redo()) {
            m_tools.on_document_changed(m_doc);
            on_edit_committed();
            say(info_message(std::string(undo ? "Undid: " : "Redid: ") + label));
        } else {
            say(info_message(undo ? "Nothing to undo" : "Nothing to redo"));
        }
        break;
    }
    case A::delete_point:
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
        m_playback.toggle(m_now);
        say(info_message(m_playback.playing() ? "Playing" : "Paused"));
        break;
    case A::rewind:
        m_playback.rewind(m_now);
        m_prev_valid = false;
        say(info_message("Rewound to t = 0"));
        break;
    case A::kind_linear:
        say(switch_curve_kind(m_doc, CurveKind::linear));
        on_edit_committed();
        break;
    case A::kind_catmull_rom:
        say(switch_curve_kind(m_doc, CurveKind::catmull_rom));
        on_edit_committed();
        break;
    case A::kind_bezier:
        say(switch_curve_kind(m_doc, CurveKind::bezier));
        on_edit_committed();
        break;
    case A::kind_hermite:
        say(switch_curve_kind(m_doc, CurveKind::hermite));
        on_edit_committed();
        break;
    case A::show_shortcuts:
        m_open_shortcuts = true;
        break;
    case A::show_about:
        m_open_about = true;
        break;
    }
}

void Editor::on_edit_committed() {
    // The curve or motion changed: a playing ball starts over on the new path instead of jumping
    // to where the same t happens to be on it.
    if (m_playback.playing()) m_playback.rewind(m_now);
    m_live_v.clear();
    m_prev_valid = false;
}

void Editor::fit_view() {
    // The curve's own box (it can leave the points' box) when it is built for this scene.
    SceneBounds b;
    const Scene& scene = m_doc.scene();
    if (m_motion && m_built_revision == m_doc.revision()) {
        b = scene_bounds(scene, m_motion->curve(), m_style.tangent_scale);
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

void Editor::rebuild_if_needed() {
    if (m_built_revision == m_doc.revision()) return;
    const DocumentChange change = m_doc.take_change();
    m_built_revision = m_doc.revision();
    m_live_v.clear();
    m_prev_valid = false;
    const Scene& scene = m_doc.scene();
    if (Status v = validate(scene); !v) {
        // Only a loaded file could get here (edits are clamped); keep drawing the points.
        m_motion.reset();
        m_plot = {};
        m_continuity.clear();
        say(error_message("The scene is invalid: " + v.error().describe()));
        return;
    }
    // What the change touched decides what else is redone: the profile's series depend on the
    // timing alone, the continuity report on the curve alone, and one moved point only rebuilds
    // the segments it touches.
    const bool fresh = !m_motion;
    const bool curve_changed = fresh || change.structural || change.moved_point >= 0;
    const bool timing_changed = fresh || change.motion;
    if (!fresh && !change.structural && !change.motion && change.moved_point >= 0)
        m_motion->update_point(scene, change.moved_point);
    else
        m_motion.emplace(scene);
    refresh_motion_plot_data(m_plot, *m_motion, timing_changed);
    if (curve_changed) m_continuity = continuity_summary(m_motion->curve());
}

void Editor::update_sample() {
    m_playback.update(m_now, m_doc.scene().motion.duration);
    m_motion_time = m_playback.time(m_now);
    const Motion* m = motion();
    m_has_sample = m != nullptr && !m_doc.scene().curve.points.empty();
    if (!m_has_sample) {
        m_sample = {};
        m_prev_valid = false;
        return;
    }
    m_sample = m->at_time(m_motion_time, m_playback.mode());

    // The speed the ball shows on screen, from the positions drawn in consecutive frames. Pairs
    // across a loop wrap or a ping-pong turn are skipped: there the chord is not the path.
    const double duration = m->duration();
    if (m_prev_valid && m->length() > 0.0 && duration > 0.0) {
        const double dt = std::abs(m_sample.t - m_prev_sample.t);
        const double expected = std::abs(m_motion_time - m_prev_time) / duration;
        if (dt > 1e-9 && std::abs(dt - expected) <= 1e-9 + 1e-6 * expected) {
            const double v =
                glm::length(m_sample.position - m_prev_sample.position) / (m->length() * dt);
            if (std::isfinite(v)) {
                if (m_live_v.size() >= max_live_samples) m_live_v.erase(m_live_v.begin());
                m_live_v.emplace_back(0.5 * (m_sample.t + m_prev_sample.t), v);
            }
        }
    }
    m_prev_sample = m_sample;
    m_prev_time = m_motion_time;
    m_prev_valid = true;
}

// -------------------------------------------------------------------------------------------------
// Frame

void Editor::frame(double now) {
    m_now = now;
    ImGuiIO& io = ImGui::GetIO();
    m_fb_scale = io.DisplayFramebufferScale.x > 0.0f ? io.DisplayFramebufferScale.x : 1.0f;
    if (!m_started) start_up();
    if (m_screenshot_delay > 0) --m_screenshot_delay;

    MenuState ms;
    ms.can_undo = m_doc.can_undo() && !m_doc.editing();
    ms.can_redo = m_doc.can_redo() && !m_doc.editing();
    ms.undo_label = m_doc.undo_label();
    ms.redo_label = m_doc.redo_label();
    ms.has_selection = m_tools.selected_point() >= 0;
    ms.playing = m_playback.playing();
    ms.style = &m_style;
    float menu_h = 0.0f;
    std::vector<EditorAction> actions = draw_menu_bar(ms, &menu_h);

    const bool keys_free = !io.WantTextInput && !modal_open();
    if (keys_free) {
        for (EditorAction a : shortcut_actions())
            actions.push_back(a);
        // Space is play/pause when released without having panned (Space+drag pans).
        if (ImGui::IsKeyReleased(ImGui::GetKeyIndex(ImGuiKey_Space)) && !m_tools.space_panned())
            actions.push_back(EditorAction::toggle_play);
    }

    layout(menu_h);
    draw_left_panel();
    draw_canvas_window();
    for (EditorAction a : actions)
        run_action(a);
    rebuild_if_needed();
    if (m_fit_pending) fit_view();
    update_sample();
    draw_right_panel();

    m_status.set_advice(next_step_advice(m_doc.scene().curve));
    m_status.draw(0.0f, static_cast<float>(io.DisplaySize.y) - m_status_height, io.DisplaySize.x,
                  m_status_height, m_now);
    draw_modals();
    rebuild_if_needed(); // a modal may have opened or restored a scene
    if (m_fit_pending) fit_view();

    // A continuous edit is closed by the widget or gesture that opened it; should one be missed
    // (a widget that vanished while held), close it here so undo is never blocked.
    if (m_doc.editing() && !ImGui::IsAnyItemActive() && !m_tools.dragging()) {
        if (m_doc.end_edit()) on_edit_committed();
    }

    if (auto written = m_autosave.tick(m_now, m_doc); written && !*written)
        say(warning_message("Autosave failed: " + written->error().describe()));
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
    m_canvas_min = {m_left_width, m_menu_height};
    m_canvas_size = {std::max(1.0f, w - m_left_width - m_right_width), body_h};
    m_plot_min = {w - m_right_width, m_menu_height};
    m_plot_size = {m_right_width, body_h};

    const glm::dvec2 fb_size = m_canvas_size * m_fb_scale;
    // A pending fit waits for the motion of the new scene (rebuilt later this frame) unless it
    // is already current, so the curve's own box is what gets framed.
    if (m_fit_pending && m_built_revision == m_doc.revision()) {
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
    ImGui::SetNextWindowSize(ImVec2(m_left_width, static_cast<float>(m_canvas_size.y)));
    ImGui::Begin("##controls", nullptr, fixed_window | ImGuiWindowFlags_NoTitleBar);
    PanelContext ctx{m_doc, m_status, m_tools, m_playback, motion(), m_continuity, m_now};
    section_header("CURVE");
    draw_curve_panel(ctx);
    section_header("MOTION");
    draw_motion_panel(ctx);
    section_header("PLAYBACK");
    draw_playback_panel(ctx, m_motion_time);
    if (ctx.committed) on_edit_committed();
    ImGui::End();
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
    const Curve* curve =
        m_motion && m_built_revision == m_doc.revision() ? &m_motion->curve() : nullptr;
    CanvasTools::Result r = m_tools.update(m_doc, m_view, in, curve);
    if (r.message) say(std::move(*r.message));
    if (r.edit_committed) on_edit_committed();
    if (r.view_changed) m_view_is_fit = false;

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
    char buf[128];
    if (hovered) {
        const glm::dvec2 at = m_view.to_scene(in.mouse);
        std::snprintf(buf, sizeof buf, "x %.2f   y %.2f   zoom %.3g px/unit", at.x, at.y,
                      m_view.pixels_per_unit / m_fb_scale);
        dl->AddText(ImVec2(lo.x + fs * 0.6f, hi.y - fs * 1.5f), theme::plot_text, buf);
    }
    const int hp = m_tools.hovered_point();
    if (hp >= 0 && hp < static_cast<int>(m_doc.scene().curve.points.size())) {
        const glm::dvec2 p =
            scene_to_window(m_doc.scene().curve.points[static_cast<std::size_t>(hp)]);
        std::snprintf(buf, sizeof buf, "%d", hp);
        dl->AddText(
            ImVec2(static_cast<float>(p.x) + fs * 0.6f, static_cast<float>(p.y) - fs * 1.3f),
            ImGui::GetColorU32(ImGuiCol_Text), buf);
        ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    }
    if (m_tools.dragging()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    ImGui::End();
}

void Editor::draw_right_panel() {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(m_plot_min.x), m_menu_height));
    ImGui::SetNextWindowSize(ImVec2(m_right_width, static_cast<float>(m_plot_size.y)));
    ImGui::Begin("##plots", nullptr,
                 fixed_window | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    PlotCursor cursor;
    const Motion* m = motion();
    if (m != nullptr && m->curve().segment_count() > 0 && m_has_sample) {
        cursor.valid = true;
        cursor.t = m_sample.t;
        cursor.s = m_sample.s;
        cursor.v = m_sample.v;
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    draw_motion_plots(m_plot, cursor, m_live_v, m_doc.scene().motion.duration, avail.x, avail.y);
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
        const char* before = m_pending == Pending::quit        ? "quitting"
                             : m_pending == Pending::new_scene ? "starting a new scene"
                                                               : "opening another scene";
        ImGui::Text("Save the changes to %s before %s?", m_doc.display_name().c_str(), before);
        ImGui::TextColored(theme::dim_text, "Your changes are lost if you don't save them.");
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(fs * 7, 0))) {
            ImGui::CloseCurrentPopup();
            if (m_doc.path().empty())
                m_file_dialog.open(FileDialog::Purpose::save_as, "scene.json");
            else
                do_save({});
        }
        ImGui::SameLine();
        if (ImGui::Button("Don't save", ImVec2(fs * 7, 0))) {
            ImGui::CloseCurrentPopup();
            continue_pending();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            m_pending = Pending::none;
        }
        ImGui::EndPopup();
    }

    if (auto chosen = m_file_dialog.draw(m_recent)) on_file_chosen(*chosen);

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
            do_save(m_replace_target);
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(fs * 7, 0)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            m_replace_visible = false;
            m_pending = Pending::none;
            say(info_message("Not saved: " + m_replace_target.string() + " was left as it is"));
        }
        ImGui::EndPopup();
    } else {
        m_replace_visible = false;
    }
    // Closing the Save As dialog without saving abandons what was waiting for the save.
    if (!m_file_dialog.is_open() && m_pending != Pending::none &&
        !ImGui::IsPopupOpen("Unsaved changes") && !m_open_replace && !m_replace_visible)
        m_pending = Pending::none;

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
    frame.t = m_sample.t;
    frame.show_ball = frame.motion != nullptr;
    frame.selected_point = m_tools.selected_point();
    frame.hovered_point = m_tools.hovered_point();
    const CanvasHit& hover = m_tools.hovered();
    if (hover.kind == CanvasHit::Kind::tangent_handle) {
        frame.hovered_tangent = hover.index;
        frame.hovered_point = -1;
    }
    frame.selected_tangent = m_tools.active_tangent();

    // Sizes in the style are logical pixels; the renderer draws in framebuffer pixels.
    CanvasStyle style = m_style;
    const float s = static_cast<float>(pixel_scale());
    style.ball_radius_px *= s;
    style.point_radius_px *= s;
    style.curve_width_px *= s;

    const glm::ivec2 origin(
        static_cast<int>(std::lround(m_canvas_min.x * m_fb_scale)),
        framebuffer_size.y -
            static_cast<int>(std::lround((m_canvas_min.y + m_canvas_size.y) * m_fb_scale)));
    renderer.draw(frame, m_view, style, origin);
}

} // namespace mp
