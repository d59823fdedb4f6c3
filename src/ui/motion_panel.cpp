#include "motion_edits.hpp"
#include "panels.hpp"

#include "theme.hpp"
#include "widgets.hpp"

#include <imgui.h>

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
    default: // the keyed-timing profiles are set in the scene file; this panel edits the paper's
        return "Other (set in the file)";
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
    default:
        return "A keyed-timing profile (hold, cubic-bezier, min-jerk, preset) from the scene file.";
    }
    return "";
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
    const MotionSpec& m = ctx.scene.motion;
    const TrapezoidParameter derived = m.spans.front().derived;

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Derive");
    ImGui::SameLine(label_width());
    for (TrapezoidParameter p :
         {TrapezoidParameter::t1, TrapezoidParameter::t2, TrapezoidParameter::v}) {
        const std::string name(to_string(p));
        if (ImGui::RadioButton(name.c_str(), derived == p) && derived != p) {
            const MotionSpec next = set_trapezoid_derived(m, p);
            ctx.apply("Derive " + name, SetMotion{next});
            ctx.say(info_message("Trapezoid: " + name + " is now derived from the other two"));
        }
        tooltip("Which of t1, t2, v is computed from the other two by eq. 15-17 (the constraint "
                "eq. 14: v (1 + t2 - t1) / 2 = 1).");
        if (p != TrapezoidParameter::v) ImGui::SameLine();
    }

    const TrapezoidProfile& tp = ctx.scene.motion.spans.front().trapezoid;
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
        if (changed) apply_motion(ctx, r.label, edit_trapezoid(ctx.scene.motion, r.p, value));
        ctx.end_if_released(r.label);
        tooltip(r.tip);
    }
}

} // namespace

void draw_motion_panel(PanelContext& ctx) {
    const MotionSpec& m = ctx.scene.motion;

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Profile");
    ImGui::SameLine(label_width());
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##profile", profile_label(m.spans.front().kind))) {
        for (ProfileKind k : {ProfileKind::linear, ProfileKind::sine, ProfileKind::sine_constant,
                              ProfileKind::trapezoid}) {
            if (ImGui::Selectable(profile_label(k), m.spans.front().kind == k) && m.spans.front().kind != k) {
                MotionSpec next = m;
                next.spans.front().kind = k;
                ctx.apply(std::string("Profile: ") + profile_label(k), SetMotion{next});
                ctx.say(info_message(std::string("Motion profile: ") + profile_label(k)));
            }
            tooltip(profile_tooltip(k));
        }
        ImGui::EndCombo();
    }
    tooltip(profile_tooltip(m.spans.front().kind));

    const MotionSpec& now = ctx.scene.motion;
    if (now.spans.front().kind == ProfileKind::sine_constant) {
        for (bool k1 : {true, false}) {
            double value = k1 ? now.spans.front().sine_constant.k1 : now.spans.front().sine_constant.k2;
            const char* name = k1 ? "k1" : "k2";
            const bool changed =
                labelled_slider(name, k1 ? "##k1" : "##k2", &value, 0.0, 1.0, "%.3f");
            if (changed) apply_motion(ctx, name, edit_sine_constant(ctx.scene.motion, k1, value));
            ctx.end_if_released(name);
            tooltip(k1 ? "End of the sine ease-in (normalized time); 0 <= k1 <= k2."
                       : "Start of the sine ease-out (normalized time); k1 <= k2 <= 1.");
        }
    } else if (now.spans.front().kind == ProfileKind::trapezoid) {
        trapezoid_controls(ctx);
    }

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
