// Direct manipulation on the graphs beside the canvas (issue 10): the handles each graph shows,
// which one is under the pointer, and what dragging it to a point of the graph writes, as typed
// edits (key_edits.hpp: SetSpan, RetimeKey, MoveKeyPlace) on the Document, one undo step per drag.
// No ImGui: velocity_plot.cpp draws the handles and routes the pointer here, and
// tests/ui/graph_edit_test.cpp drives every gesture without a window.
//
// Graph coordinates are (t, y): t the normalized time over the whole motion (0 = first key,
// 1 = last key), y the graph's quantity in the same normalized units the plots draw: the place
// s (fraction of the path) on the distance graph, v = ds/dt on the velocity graph (fractions per
// normalized time; times L / duration for path units per second), a = dv/dt on the acceleration
// graph. Span i runs from t_i = T_i / D to t_{i+1}, width w = t_{i+1} - t_i, and moves
// delta = p_{i+1} - p_i, so a profile's local v(tau) is drawn at v delta / w.
//
// What each handle edits:
//   velocity graph
//     key_time       a key's time (its vertical line): retime to the nearest frame, between the
//                    neighbours (retime_to_frame)
//     sine_k1/_k2    k1 or k2 of a sine-constant span (eq. 4-12): the section boundary under the
//                    pointer, k1 in [0, k2], k2 in [k1, 1]
//     trapezoid_t1/_t2/_v  the trapezoid's corners (t1, t2) and its plateau (v, eq. 13-17). One
//                    other parameter follows so that eq. 14, v (1 + t2 - t1) / 2 = 1, holds
//                    exactly as solve_trapezoid derives it: the span's `derived` parameter, or
//                    when that is the one dragged, v for a corner and t2 for the plateau
//                    (trapezoid_follower()).
//     bezier_out/_in After Effects' speed and influence of a cubic-bezier span at its first key
//                    (handle (x1, y1)) or its last key ((x2, y2)): the handle sits at the key's
//                    speed, influence x1 (or 1 - x2) of the span away from the key; the pointer's
//                    height is the speed (y1 = slope x1 with slope = v w / delta), its distance
//                    from the key the influence, kept in [0.1 %, 100 %].
//   distance graph
//     key            a key's time (to a frame) and its place (a fraction in [0, 1]); each axis
//                    only once the pointer has left the press by the tolerance, so a horizontal
//                    drag keeps a key pinned to a control point
//     bezier_out/_in the handles of the value graph: (x1, y1) at (t_i + x1 w, p_i + y1 delta).
// A drag that had to be limited says why (GraphDrag::clamped, for the status bar).
#pragma once

#include "document.hpp"
#include "key_edits.hpp"
#include "status_bar.hpp"

#include "core/keyed_timing.hpp"
#include "core/scene.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mp {

enum class GraphKind { velocity, distance, acceleration };

enum class HandleKind {
    key_time,
    key,
    sine_k1,
    sine_k2,
    trapezoid_t1,
    trapezoid_t2,
    trapezoid_v,
    bezier_out,
    bezier_in,
};

struct GraphHandle {
    GraphKind graph = GraphKind::velocity;
    HandleKind kind = HandleKind::key_time;
    int index = 0; // the key for key_time and key, else the span
    bool operator==(const GraphHandle&) const = default;
};
// "k1 of span 0", "key 2", "speed and influence at key 1" (undo labels and tooltips).
std::string describe(const GraphHandle& h);

// What the handles are computed from: the scene's motion (key times in seconds, the profiles as
// given, fps) and the keyed timing built from it (the places resolved to fractions, the profiles
// as evaluated), and the path length for speeds in path units per second.
struct GraphScene {
    const MotionSpec* spec = nullptr;
    const KeyedTiming* timing = nullptr;
    double length = 1.0;
    // True when the timing was built from this spec (same key count and times).
    bool consistent() const;
};

// A handle where the graph draws it. `anchor` is where its line starts (the key of a Bezier
// handle); the same as `at` for the others.
struct PlacedHandle {
    GraphHandle handle;
    glm::dvec2 at{0.0};
    glm::dvec2 anchor{0.0};
};

// Every handle of `graph` (none on the acceleration graph, which is read-only), the span
// parameters first, then the keys. A handle whose position is not finite (a Bezier starting
// vertically, x1 = 0 with y1 != 0) is left out.
std::vector<PlacedHandle> graph_handles(const GraphScene& scene, GraphKind graph);

// The handle under `pointer` (graph coordinates): the nearest within `tolerance` (graph units per
// axis, an ellipse) among the span parameters, else a key (on the velocity graph anywhere along
// its vertical line within tolerance.x). Empty when none.
std::optional<GraphHandle> hit_test(const GraphScene& scene, GraphKind graph, glm::dvec2 pointer,
                                    glm::dvec2 tolerance);

// The trapezoid parameter that follows when `dragged` is dragged on a span whose derived
// parameter is `derived` (see the header comment).
TrapezoidParameter trapezoid_follower(TrapezoidParameter dragged, TrapezoidParameter derived);

// Which axes of a distance-graph key drag are live (the others keep the key as it was).
struct DragAxes {
    bool time = true;
    bool value = true;
};

// What dragging `handle` to `to` writes. `duration` is the motion's duration when the drag began
// (the graph's t is normalized by it, and it changes while the last key is dragged).
struct GraphDrag {
    std::vector<SceneEdit> edits;         // in order; empty when the drag is refused
    std::optional<StatusMessage> clamped; // why the value is not where the pointer is
    std::string readout;                  // the value being changed, for beside the pointer
};
GraphDrag drag_handle(const GraphScene& scene, const GraphHandle& handle, glm::dvec2 to,
                      double duration, DragAxes axes = {});

// One drag on a graph as one undo step: begin on a handle, drag each frame to the pointer, end
// (or cancel with Escape: the scene as it was, no step).
class GraphEditor {
public:
    // `start` is the press in graph coordinates; `tolerance` the hit tolerance (the dead zone of
    // a distance-graph key's axes).
    void begin(Document& doc, const GraphScene& scene, const GraphHandle& handle, glm::dvec2 start,
               glm::dvec2 tolerance);
    // Applies the drag to `to`; returns the clamping reason or an error to show.
    std::optional<StatusMessage> drag(const GraphScene& scene, glm::dvec2 to);
    // True when the drag recorded an undo step.
    bool end();
    void cancel();
    bool dragging() const { return m_scope.open(); }
    const GraphHandle& handle() const { return m_handle; }
    const std::string& readout() const { return m_readout; }

private:
    Document::EditScope m_scope;
    GraphHandle m_handle;
    glm::dvec2 m_start{0.0};
    glm::dvec2 m_tolerance{0.0};
    DragAxes m_axes{false, false};
    double m_duration = 1.0;
    std::string m_readout;
};

} // namespace mp
