// The editor's model: everything the editor knows, with no ImGui in it, so it is tested without a
// window (tests/ui/editor_model_test.cpp) and benchmarked (bench/model_bench.cpp).
//
//   Document        the Scene, its file, undo history; changed only by typed SceneEdits
//   DerivedData     Motion (curve + arc length + timing), plot series, joint continuity:
//                   rebuilt from the SceneChange the edits recorded, as little as they touched
//   playback        Playback clock, this frame's MotionSample (computed once, here, and handed
//                   to the renderer), the speed measured from the positions shown
//   status          the status bar's message and advice
//
// Views (src/ui/*_panel.cpp, canvas_tools, velocity_plot, status_bar, menu_bar) read it and return
// edits; the Editor (editor.hpp) is the ImGui shell that runs them each frame.
#pragma once

#include "document.hpp"
#include "playback.hpp"
#include "scene_edit.hpp"
#include "status_bar.hpp"

#include "core/motion.hpp"
#include "core/motion_plot.hpp"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mp {

// Data derived from a Scene, rebuilt from what changed. Every rebuild path gives the same result
// as a fresh build, bitwise (tests/ui/editor_model_test.cpp checks each edit type).
class DerivedData {
public:
    // Brings everything up to date with `scene` after `change`. Returns the Error when the scene
    // does not validate (only a full rebuild checks the whole scene; a point edit was checked by
    // apply_edit). Cost: a point run: O(segments it touches) quadrature + O(n / 64) prefix sums +
    // O(plot samples * log n); a timing edit: O(plot samples); anything else: O(n).
    Status rebuild(const Scene& scene, const SceneChange& change);

    // Null when the scene is invalid.
    const Motion* motion() const { return m_motion ? &*m_motion : nullptr; }
    const PlotSeries& plot() const { return m_plot; }
    // Continuity at each joint, and the summary the curve panel shows ("8 x C2, 1 x G1").
    const std::vector<Continuity>& joints() const { return m_joints; }
    const std::string& continuity_summary() const { return m_summary; }

private:
    void summarize();

    std::optional<Motion> m_motion;
    PlotSeries m_plot;
    std::vector<Continuity> m_joints;
    std::array<int, 4> m_joint_counts{};
    std::string m_summary;
};

class EditorModel {
public:
    // How many displayed-frame speed samples the plot keeps (about 20 s at 60 fps).
    static constexpr std::size_t max_live_samples = 1200;

    Document& document() { return m_doc; }
    const Document& document() const { return m_doc; }
    const Scene& scene() const { return m_doc.scene(); }

    // ---------------------------------------------------------------------------------------------
    // Derived data
    // Rebuilds what the edits since the last call changed (nothing when nothing did). A scene
    // that does not validate leaves motion() null and says why in the status bar.
    void rebuild();
    // True when motion() and the rest were built from the scene as it is now.
    bool up_to_date() const { return m_built_revision == m_doc.revision(); }
    const DerivedData& derived() const { return m_derived; }
    const Motion* motion() const { return m_derived.motion(); }

    // ---------------------------------------------------------------------------------------------
    // Playback
    Playback& playback() { return m_playback; }
    const Playback& playback() const { return m_playback; }
    // Advances the clock to `now` (seconds, monotonic) and computes this frame's sample and the
    // measured speed. Call after rebuild(). Cost: one Motion::at_time.
    void advance(double now);
    double now() const { return m_now; }
    bool has_sample() const { return m_has_sample; }
    const MotionSample& sample() const { return m_sample; }
    // Playback clock in seconds (unbounded for loop and ping-pong) and the ball's own time on the
    // motion, t * duration (what the time read-out shows: wrapped in loop and ping-pong).
    double clock_time() const { return m_clock_time; }
    double shown_time() const;
    // (t, v) measured from the positions the ball was drawn at in consecutive frames.
    const std::vector<glm::dvec2>& live_velocity() const { return m_live_v; }
    // Forgets the measured speed (after an edit, a rewind, a new scene): old positions no longer
    // belong to the path.
    void restart_measurement();
    // After an edit: playback keeps going from the current time on the new path.
    void on_edit_committed() { restart_measurement(); }

    // ---------------------------------------------------------------------------------------------
    // Status
    StatusBar& status() { return m_status; }
    const StatusBar& status() const { return m_status; }
    void say(StatusMessage m) { m_status.set(std::move(m), m_now); }

private:
    Document m_doc;
    DerivedData m_derived;
    std::uint64_t m_built_revision = 0;

    Playback m_playback;
    double m_now = 0.0;
    double m_clock_time = 0.0;
    MotionSample m_sample;
    bool m_has_sample = false;
    std::vector<glm::dvec2> m_live_v;
    bool m_prev_valid = false;
    double m_prev_time = 0.0;
    MotionSample m_prev_sample;
    // The exact distance at m_prev_sample.param when the last frame measured it (each frame's
    // distance is the next frame's start, so a playing frame measures one, not two).
    std::optional<double> m_prev_distance;

    StatusBar m_status;
};

} // namespace mp
