#include "editor_model.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace mp {

// -------------------------------------------------------------------------------------------------
// Derived data

Status DerivedData::rebuild(const Scene& scene, const SceneChange& change) {
    const bool fresh = !m_motion;
    const bool whole_curve =
        fresh || change.curve ||
        (change.motion && scene.motion.arc_length != m_motion->arc_length().options());
    if (whole_curve) {
        if (Status v = validate(scene); !v) {
            m_motion.reset();
            m_plot = {};
            m_joints.clear();
            m_joint_counts = {};
            m_summary.clear();
            return v;
        }
        m_motion.emplace(scene);
        m_joints = m_motion->curve().joint_continuity();
        m_joint_counts = {};
        for (Continuity c : m_joints)
            ++m_joint_counts[static_cast<std::size_t>(c)];
        refresh_plot_series(m_plot, *m_motion, true);
        summarize();
        return Status::ok();
    }
    // A point run and/or the timing: the curve keeps its segment count.
    if (change.motion) {
        // One key or one span: only its neighbours are re-solved (the same result, bitwise,
        // tests/ui/key_edits_test.cpp). The fps is kept by those, so they need the same fps.
        const bool same_fps = scene.motion.fps == m_motion->fps();
        const int keys = static_cast<int>(scene.motion.keys.size());
        const int spans = static_cast<int>(scene.motion.spans.size());
        if (same_fps && change.key >= 0 && change.span < 0 && change.key < keys &&
            keys == m_motion->timing().key_count())
            m_motion->update_key(scene, change.key);
        else if (same_fps && change.span >= 0 && change.key < 0 && change.span < spans &&
                 spans == m_motion->timing().span_count())
            m_motion->update_span(scene, change.span);
        else
            m_motion->update_timing(scene);
    }
    if (!change.points.empty()) {
        const SegmentRange range = segments_touched_by_points(scene.curve, change.points);
        m_motion->update_segments(scene, range);
        // Joints j sit between segments j and j + 1: those beside a rebuilt segment may change.
        const int last_joint = static_cast<int>(m_joints.size()) - 1;
        for (int j = std::max(range.first - 1, 0); j <= std::min(range.last, last_joint); ++j) {
            Continuity& c = m_joints[static_cast<std::size_t>(j)];
            --m_joint_counts[static_cast<std::size_t>(c)];
            c = m_motion->curve().joint_continuity_at(j);
            ++m_joint_counts[static_cast<std::size_t>(c)];
        }
        summarize();
    }
    // The measured series follow the curve, the profile series only the timing.
    refresh_plot_series(m_plot, *m_motion, change.motion);
    return Status::ok();
}

void DerivedData::summarize() {
    // O(1): from the counts, which the rebuild keeps in step with m_joints.
    m_summary.clear();
    if (m_joints.empty()) return;
    // Strongest first: a smooth curve reads "9 x C2", a kinked one "7 x C2, 2 x C0".
    for (int i = 3; i >= 0; --i) {
        const int count = m_joint_counts[static_cast<std::size_t>(i)];
        if (count == 0) continue;
        if (!m_summary.empty()) m_summary += ", ";
        m_summary +=
            std::to_string(count) + " x " + std::string(to_string(static_cast<Continuity>(i)));
    }
}

// -------------------------------------------------------------------------------------------------
// Model

void EditorModel::rebuild() {
    if (up_to_date()) return;
    const SceneChange change = m_doc.take_change();
    m_built_revision = m_doc.revision();
    restart_measurement();
    if (Status s = m_derived.rebuild(m_doc.scene(), change); !s)
        // Only a loaded file could get here (edits are checked); the points are still drawn.
        say(error_message("The scene is invalid: " + s.error().describe()));
}

void EditorModel::restart_measurement() {
    m_live_v.clear();
    m_prev_valid = false;
    m_prev_distance.reset();
}

double EditorModel::shown_time() const {
    const Motion* m = motion();
    if (m == nullptr || !m_has_sample) return m_clock_time;
    return m_sample.t * m->duration();
}

void EditorModel::advance(double now) {
    m_now = now;
    m_playback.update(now, m_doc.scene().motion.duration());
    m_clock_time = m_playback.time(now);
    const Motion* m = motion();
    m_has_sample = m != nullptr && !m_doc.scene().curve.points.empty();
    if (!m_has_sample) {
        m_sample = {};
        m_prev_valid = false;
        return;
    }
    // On ones / twos / threes the ball shows whole frames only (Playback::shown_seconds).
    m_sample = m_playback.frame_step() > 0
                   ? m->at_time(m_playback.shown_seconds(now, m->duration(), m->fps()),
                                Motion::Playback::once)
                   : m->at_time(m_clock_time, m_playback.mode());

    // The speed the ball shows on screen, from the places drawn in consecutive frames: the exact
    // arc length between their curve parameters (a chord would cut a corner between two frames).
    // Pairs across a loop wrap or a ping-pong turn are skipped: there the ball did not travel
    // the path between them.
    const double duration = m->duration();
    std::optional<double> distance;
    if (m_prev_valid && m->length() > 0.0 && duration > 0.0) {
        const double dt = std::abs(m_sample.t - m_prev_sample.t);
        const double expected = std::abs(m_clock_time - m_prev_time) / duration;
        if (dt > 1e-9 && std::abs(dt - expected) <= 1e-9 + 1e-6 * expected) {
            distance = m->exact_distance_at(m_sample.param);
            const double before =
                m_prev_distance ? *m_prev_distance : m->exact_distance_at(m_prev_sample.param);
            const double travelled = std::abs(*distance - before);
            const double v = travelled / (m->exact_length() * dt);
            if (std::isfinite(v)) {
                if (m_live_v.size() >= max_live_samples) m_live_v.erase(m_live_v.begin());
                m_live_v.emplace_back(0.5 * (m_sample.t + m_prev_sample.t), v);
            }
        }
    }
    m_prev_sample = m_sample;
    m_prev_distance = distance;
    m_prev_time = m_clock_time;
    m_prev_valid = true;
}

} // namespace mp
