#include "motion_edits.hpp"
#include "panels.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include <imgui.h>

#include "core/format_number.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace mp {

namespace {

const char* profile_label(ProfileKind k) {
    switch (k) {
    case ProfileKind::linear:
        return "Linear (constant speed)";
    case ProfileKind::sine:
        return "Sine ease in/out";
    case ProfileKind::sine_constant:
        return "Sine - constant - sine";
    case ProfileKind::trapezoid:
        return "Trapezoid velocity";
    case ProfileKind::hold:
        return "Hold (stay, then jump)";
    case ProfileKind::cubic_bezier:
        return "Cubic Bezier (CSS)";
    case ProfileKind::min_jerk:
        return "Minimum jerk";
    case ProfileKind::preset:
        return "Preset (named ease)";
    }
    return "";
}

const char* profile_tooltip(ProfileKind k) {
    switch (k) {
    case ProfileKind::linear:
        return "s(t) = t: the ball moves at constant speed, starting and "
               "stopping abruptly.";
    case ProfileKind::sine:
        return "Eq. 2-3: s(t) = (sin(pi t - pi/2) + 1) / 2. Starts slowly, speeds up, slows down; "
               "never at constant speed.";
    case ProfileKind::sine_constant:
        return "Eq. 4-12: a sine ease-in until k1, constant speed until k2, a sine ease-out to the "
               "end, normalized so the ball arrives at t = 1.";
    case ProfileKind::trapezoid:
        return "Eq. 13-17: velocity ramps up until t1, stays at v until t2, ramps down. The area "
               "is 1, so two of t1, t2, v fix the third.";
    case ProfileKind::hold:
        return "The ball stays at the span's first key and is at the next key only at its time.";
    case ProfileKind::cubic_bezier:
        return "CSS cubic-bezier(x1, y1, x2, y2), solved exactly: x1, x2 in [0, 1]; y may leave "
               "[0, 1] to overshoot (clamped to the path's ends).";
    case ProfileKind::min_jerk:
        return "10 t^3 - 15 t^4 + 6 t^5: rest to rest with the least jerk (Flash and Hogan).";
    case ProfileKind::preset:
        return "A named ease: CSS ease, ease-in, ease-out, ease-in-out, and Penner's in/out/in-out "
               "of quad, cubic, quart, quint, sine, expo, circ, back, elastic, bounce.";
    }
    return "";
}

// The selected span as the one span of a MotionSpec, so the paper's clamping edits
// (motion_edits.hpp, which edit spans.front()) apply to it unchanged.
MotionSpec span_spec(const PanelContext& ctx) {
    MotionSpec one;
    one.spans = {ctx.scene.motion.spans[static_cast<std::size_t>(ctx.selected_span)]};
    return one;
}
const TimingFunction& selected(const PanelContext& ctx) {
    return ctx.scene.motion.spans[static_cast<std::size_t>(ctx.selected_span)];
}

// A clamped/refused edit of the selected span from a continuous widget, as a live edit.
void apply_span(PanelContext& ctx, const char* label, const MotionEdit& e) {
    if (e.message) ctx.say(*e.message);
    if (!e.accepted || e.motion.spans.front() == selected(ctx)) return;
    ctx.live(label, SetSpan{ctx.selected_span, e.motion.spans.front()}, ImGui::IsItemActive());
}

// Returns a clamped/refused edit from a continuous widget (slider, drag) as a live edit; `label`
// names the undo step. Call right after the widget.
void apply_motion(PanelContext& ctx, const char* label, const MotionEdit& e) {
    if (e.message) ctx.say(*e.message);
    if (!e.accepted || e.motion == ctx.scene.motion) return;
    ctx.live(label, SetMotion{e.motion}, ImGui::IsItemActive());
}

float label_width() {
    return ImGui::GetFontSize() * 5.5f;
}

// A slider with its label on the left, full width.
bool labelled_slider(const char* label, const char* id, double* value, double lo, double hi,
                     const char* format, ImGuiSliderFlags flags = 0) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    return ImGui::SliderScalar(id, ImGuiDataType_Double, value, &lo, &hi, format, flags);
}

void trapezoid_controls(PanelContext& ctx) {
    const MotionSpec m = span_spec(ctx);
    const TrapezoidParameter derived = m.spans.front().derived;

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Derive");
    ImGui::SameLine(label_width());
    for (TrapezoidParameter p :
         {TrapezoidParameter::t1, TrapezoidParameter::t2, TrapezoidParameter::v}) {
        const std::string name(to_string(p));
        if (ImGui::RadioButton(name.c_str(), derived == p) && derived != p) {
            const MotionSpec next = set_trapezoid_derived(m, p);
            ctx.apply("Derive " + name, SetSpan{ctx.selected_span, next.spans.front()});
            ctx.say(info_message("Trapezoid: " + name + " is now derived from the other two"));
        }
        tooltip("Which of t1, t2, v is computed from the other two by eq. 15-17 (the constraint "
                "eq. 14: v (1 + t2 - t1) / 2 = 1).");
        if (p != TrapezoidParameter::v) ImGui::SameLine();
    }

    const TrapezoidProfile tp = m.spans.front().trapezoid;
    const struct {
        TrapezoidParameter p;
        const char* label;
        const char* id;
        double value, lo, hi;
        const char* tip;
    } rows[] = {
        {TrapezoidParameter::t1, "t1", "##t1", tp.t1, 0.0, 1.0,
         "End of the acceleration (normalized time). 0 <= t1 <= t2."},
        {TrapezoidParameter::t2, "t2", "##t2", tp.t2, 0.0, 1.0,
         "Start of the deceleration (normalized time). t1 <= t2 <= 1."},
        {TrapezoidParameter::v, "v", "##v", tp.v, 1.0, 2.0,
         "Peak velocity (normalized: 1 is the average speed). Between 1 and 2."},
    };
    for (const auto& r : rows) {
        double value = r.value;
        if (r.p == derived) {
            ImGui::BeginDisabled();
            const std::string label = std::string(r.label) + " =";
            labelled_slider(label.c_str(), r.id, &value, r.lo, r.hi, "%.4f (derived)");
            ImGui::EndDisabled();
            tooltip("Derived from the other two by eq. 15-17; it updates as you move them.");
            continue;
        }
        const bool changed = labelled_slider(r.label, r.id, &value, r.lo, r.hi, "%.3f");
        if (changed) apply_span(ctx, r.label, edit_trapezoid(m, r.p, value));
        ctx.end_if_released(r.label);
        tooltip(r.tip);
    }
}

void cubic_bezier_controls(PanelContext& ctx) {
    const CubicBezierProfile b = selected(ctx).cubic_bezier;
    const struct {
        const char* label;
        const char* id;
        double value, lo, hi;
        const char* tip;
    } rows[] = {
        {"x1", "##bx1", b.x1, 0.0, 1.0, "First handle's time (CSS: within [0, 1])."},
        {"y1", "##by1", b.y1, -1.0, 2.0, "First handle's progress (may overshoot)."},
        {"x2", "##bx2", b.x2, 0.0, 1.0, "Second handle's time (CSS: within [0, 1])."},
        {"y2", "##by2", b.y2, -1.0, 2.0, "Second handle's progress (may overshoot)."},
    };
    for (int i = 0; i < 4; ++i) {
        double value = rows[i].value;
        const bool changed =
            labelled_slider(rows[i].label, rows[i].id, &value, rows[i].lo, rows[i].hi, "%.3f");
        if (changed && std::isfinite(value)) {
            TimingFunction next = selected(ctx);
            double* fields[] = {&next.cubic_bezier.x1, &next.cubic_bezier.y1, &next.cubic_bezier.x2,
                                &next.cubic_bezier.y2};
            // x1, x2 outside [0, 1] would make x(theta) non-monotone: clamped (CSS does too).
            *fields[i] = i % 2 == 0 ? std::clamp(value, 0.0, 1.0) : std::clamp(value, -10.0, 10.0);
            if (next != selected(ctx))
                ctx.live(rows[i].label, SetSpan{ctx.selected_span, next}, ImGui::IsItemActive());
        }
        ctx.end_if_released(rows[i].label);
        tooltip(rows[i].tip);
    }
}

// The selected key: its frame (typed, clamped between its neighbours), place, smooth toggle and
// the speeds on both sides.
void key_controls(PanelContext& ctx) {
    const MotionSpec& m = ctx.scene.motion;
    const int ki = ctx.selected_key;
    if (ki < 0 || ki >= static_cast<int>(m.keys.size())) {
        // Wrapped: the left panel is narrower than the sentence.
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("No key selected: click a key on the timeline; K adds one");
        ImGui::PopStyleColor();
        return;
    }
    const Key& k = m.keys[static_cast<std::size_t>(ki)];
    const std::string title = "Key " + std::to_string(ki) + ": " + frame_label(k.time, m.fps);
    ImGui::TextUnformatted(title.c_str());

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Frame");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    int frame = static_cast<int>(nearest_frame(k.time, m.fps));
    ImGui::BeginDisabled(ki == 0);
    if (ImGui::InputInt("##keyframe", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue)) {
        const RetimeGesture g = retime_to_frame(m, ki, frame);
        if (g.message) ctx.say(*g.message);
        if (g.edit) ctx.apply("Retime key " + std::to_string(ki), *g.edit);
    }
    ImGui::EndDisabled();
    tooltip("The key's frame (seconds = frame / fps; the file keeps seconds). Clamped between the "
            "neighbouring keys; the first key stays at frame 0.");

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Place");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    // Refreshed every frame: while the field is being typed in, ImGui keeps its own copy.
    static char place_buf[64];
    const std::string place = place_text(k.place);
    std::snprintf(place_buf, sizeof place_buf, "%s", place.c_str());
    if (ImGui::InputText("##keyplace", place_buf, sizeof place_buf,
                         ImGuiInputTextFlags_EnterReturnsTrue) &&
        place != place_buf) { // Enter on the text as shown keeps the exact place
        if (const Expected<KeyPlace> typed = parse_key_place(place_buf); !typed)
            ctx.say(warning_message("Key " + std::to_string(ki) +
                                    " not moved: " + typed.error().message));
        else
            ctx.apply("Move key " + std::to_string(ki), MoveKeyPlace{ki, *typed});
    }
    tooltip("Type a place and press Enter: 35 % (of the path length), 0.35 (a fraction) or p3 "
            "(control point 3, which the key then follows). Or drag the key's diamond on the "
            "canvas; near a control point it snaps.");

    bool smooth = k.smooth;
    if (ImGui::Checkbox("Smooth (same speed both sides)", &smooth))
        ctx.apply(std::string(smooth ? "Smooth" : "Unsmooth") + " key " + std::to_string(ki),
                  SetKeySmooth{ki, smooth});
    tooltip("The core matches the speeds using what the neighbouring spans leave free "
            "(cubic-bezier handle slopes); rest-to-rest neighbours make it a stop.");

    if (ctx.motion != nullptr && ki < ctx.motion->timing().key_count()) {
        const KeySpeeds sp = ctx.motion->timing().speeds(ki);
        const double len = ctx.motion->length();
        const std::string speeds = "Speed " + format_readable(sp.before * len, 4) + " | " +
                                   format_readable(sp.after * len, 4) + " units/s";
        if (sp.jump)
            ImGui::TextColored(theme::warning_text, "%s (jump)", speeds.c_str());
        else
            ImGui::TextUnformatted(speeds.c_str());
        if (k.smooth) {
            const std::string c(to_string(sp.continuity));
            ImGui::TextColored(sp.continuity == KeyContinuity::impossible ? theme::warning_text
                                                                          : theme::dim_text,
                               "%s", c.c_str());
        }
    }
    if (ki > 0 && ki + 1 < static_cast<int>(m.keys.size()))
        ImGui::TextDisabled("Delete removes this key");
    ImGui::Spacing();
}

// Frames per second: the common rates, or any positive number typed.
void fps_control(PanelContext& ctx) {
    const MotionSpec& m = ctx.scene.motion;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("fps");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    const std::string current = format_readable(m.fps, 6);
    if (ImGui::BeginCombo("##fps", current.c_str())) {
        for (double f : {12.0, 24.0, 25.0, 30.0, 48.0, 50.0, 60.0}) {
            const std::string name = format_readable(f, 6);
            if (ImGui::Selectable(name.c_str(), f == m.fps) && f != m.fps) {
                MotionSpec next = m;
                next.fps = f;
                ctx.apply("fps " + name, SetMotion{next});
                ctx.say(info_message("Frames at " + name + " fps (key times keep their seconds)"));
            }
        }
        ImGui::EndCombo();
    }
    tooltip("Frame n is at n / fps seconds. Keys keep their times in seconds when this changes.");
}

} // namespace

void draw_motion_panel(PanelContext& ctx) {
    const MotionSpec& m = ctx.scene.motion;
    if (m.spans.empty()) return;
    ctx.selected_span = std::clamp(ctx.selected_span, 0, static_cast<int>(m.spans.size()) - 1);
    key_controls(ctx);

    const int si = ctx.selected_span;
    const Key& from = m.keys[static_cast<std::size_t>(si)];
    const Key& to = m.keys[static_cast<std::size_t>(si) + 1];
    ImGui::AlignTextToFramePadding();
    const std::string span_title = "Span " + std::to_string(si) + ": frames " +
                                   std::to_string(nearest_frame(from.time, m.fps)) + " - " +
                                   std::to_string(nearest_frame(to.time, m.fps));
    ImGui::TextUnformatted(span_title.c_str());
    tooltip("The span between two keys; click a span on the timeline to edit another.");

    const TimingFunction& span = selected(ctx);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Profile");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##profile", profile_label(span.kind))) {
        for (ProfileKind k : {ProfileKind::linear, ProfileKind::sine, ProfileKind::sine_constant,
                              ProfileKind::trapezoid, ProfileKind::hold, ProfileKind::cubic_bezier,
                              ProfileKind::min_jerk, ProfileKind::preset}) {
            if (ImGui::Selectable(profile_label(k), span.kind == k) && span.kind != k) {
                TimingFunction next = span;
                next.kind = k;
                ctx.apply(std::string("Span ") + std::to_string(si) + ": " + profile_label(k),
                          SetSpan{si, next});
                ctx.say(
                    info_message("Span " + std::to_string(si) + " profile: " + profile_label(k)));
            }
            tooltip(profile_tooltip(k));
        }
        ImGui::EndCombo();
    }
    tooltip(profile_tooltip(span.kind));

    const TimingFunction now = selected(ctx);
    if (now.kind == ProfileKind::sine_constant) {
        for (bool k1 : {true, false}) {
            double value = k1 ? now.sine_constant.k1 : now.sine_constant.k2;
            const char* name = k1 ? "k1" : "k2";
            const bool changed =
                labelled_slider(name, k1 ? "##k1" : "##k2", &value, 0.0, 1.0, "%.3f");
            if (changed) apply_span(ctx, name, edit_sine_constant(span_spec(ctx), k1, value));
            ctx.end_if_released(name);
            tooltip(k1 ? "End of the sine ease-in (normalized time); 0 <= k1 <= k2."
                       : "Start of the sine ease-out (normalized time); k1 <= k2 <= 1.");
        }
    } else if (now.kind == ProfileKind::trapezoid) {
        trapezoid_controls(ctx);
    } else if (now.kind == ProfileKind::cubic_bezier) {
        cubic_bezier_controls(ctx);
    } else if (now.kind == ProfileKind::preset) {
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted("Preset");
        ImGui::SameLine(label_width());
        ImGui::SetNextItemWidth(-1.0f);
        const std::string current(to_string(now.preset));
        if (ImGui::BeginCombo("##preset", current.c_str())) {
            for (int i = 0; i < preset_count; ++i) {
                const auto p = static_cast<Preset>(i);
                const std::string name(to_string(p));
                if (ImGui::Selectable(name.c_str(), p == now.preset) && p != now.preset) {
                    TimingFunction next = now;
                    next.preset = p;
                    ctx.apply("Span " + std::to_string(si) + " preset: " + name, SetSpan{si, next});
                    ctx.say(info_message("Span " + std::to_string(si) + " preset: " + name));
                }
            }
            ImGui::EndCombo();
        }
        tooltip(
            "Named eases by their CSS and Penner names (docs/keyed-timing.md has each formula).");
    }

    fps_control(ctx);

    double duration = ctx.scene.motion.duration();
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Duration");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    const double dmin = 0.05, dmax = 600.0;
    const bool dchanged = ImGui::DragScalar("##duration", ImGuiDataType_Double, &duration, 0.01f,
                                            &dmin, &dmax, "%.2f s");
    if (dchanged) apply_motion(ctx, "Duration", edit_duration(ctx.scene.motion, duration));
    ctx.end_if_released("Duration");
    tooltip("Seconds the ball takes from the first point to the last (t = 1). Drag, or "
            "Ctrl+click to type.");

    ImGui::Spacing();
    const ArcLengthOptions& al = ctx.scene.motion.arc_length;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Arc length");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    const char* method_labels[] = {"Exact", "Table (paper)"};
    int method = al.method == ArcLengthMethod::exact ? 0 : 1;
    if (ImGui::Combo("##method", &method, method_labels, 2)) {
        const ArcLengthMethod next = method == 0 ? ArcLengthMethod::exact : ArcLengthMethod::table;
        if (next != al.method) {
            MotionSpec spec = ctx.scene.motion;
            spec.arc_length.method = next;
            ctx.apply("Arc-length method", SetMotion{spec});
            ctx.say(info_message(std::string("Arc length: ") + method_labels[method]));
        }
    }
    tooltip("How distance along the curve is turned into the curve parameter (section 1.3). "
            "Exact: Gauss-Legendre quadrature and Newton polishing. Table: the paper's table of s "
            "at regular u steps with linear interpolation; its error shows in the velocity plot.");
    if (ctx.scene.motion.arc_length.method == ArcLengthMethod::table) {
        double res = ctx.scene.motion.arc_length.resolution;
        const bool changed = labelled_slider("Resolution", "##res", &res, 0.0001, 1.0, "%.4f",
                                             ImGuiSliderFlags_Logarithmic);
        if (changed) apply_motion(ctx, "Resolution", edit_resolution(ctx.scene.motion, res));
        ctx.end_if_released("Resolution");
        tooltip("The table's u step per segment (the paper uses 0.05). Coarse steps make the "
                "ball's on-screen speed wobble around v(t) and, as the paper found, stop short.");
    }
}

} // namespace mp
