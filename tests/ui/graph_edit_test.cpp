// The graph gestures without a window (ui/graph_edit.hpp, ui/graph_view.hpp): each handle edits
// the parameter it stands for, the trapezoid keeps the area rule (eq. 14) to 1e-12 while dragged,
// a limited drag says why, one drag is one undo step, and the time window zooms about the pointer.
#include "ui/document.hpp"
#include "ui/graph_edit.hpp"
#include "ui/graph_view.hpp"

#include "core/keyed_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mp {
namespace {

// Four keys at 0, 1, 2, 4 s (24 fps) on places 0, 0.3, 0.6, 1 of a straight path 10 units long;
// spans: sine-constant, trapezoid, cubic-bezier.
Scene graph_scene() {
    Scene s;
    s.curve.kind = CurveKind::linear;
    s.curve.points = {{0.0, 0.0}, {10.0, 0.0}};
    s.curve.tangents.clear();
    MotionSpec& m = s.motion;
    m.fps = 24.0;
    m.keys = {
        Key{0.0, KeyPlace::at_fraction(0.0), false}, Key{1.0, KeyPlace::at_fraction(0.3), false},
        Key{2.0, KeyPlace::at_fraction(0.6), false}, Key{4.0, KeyPlace::at_fraction(1.0), false}};
    TimingFunction sc;
    sc.kind = ProfileKind::sine_constant;
    TimingFunction trap;
    trap.kind = ProfileKind::trapezoid;
    TimingFunction bez;
    bez.kind = ProfileKind::cubic_bezier;
    bez.cubic_bezier = {0.3, 0.2, 0.7, 0.9};
    m.spans = {sc, trap, bez};
    return s;
}

// The document and the keyed timing built from it (places are fractions, so no Motion needed).
struct Fixture {
    Document doc{graph_scene(), {}};
    KeyedTiming timing;
    Fixture() { rebuild(); }
    void rebuild() {
        const MotionSpec& m = doc.scene().motion;
        std::vector<ResolvedKey> keys;
        for (const Key& k : m.keys)
            keys.push_back({k.time, k.place.fraction, k.smooth});
        timing = KeyedTiming(keys, m.spans);
    }
    GraphScene scene() const { return {&doc.scene().motion, &timing, 10.0}; }
    const MotionSpec& spec() const { return doc.scene().motion; }
    const TimingFunction& span(int i) const { return spec().spans[static_cast<std::size_t>(i)]; }
    // Applies a drag's edits as one step (what GraphEditor does over many frames).
    GraphDrag drag(const GraphHandle& h, glm::dvec2 to, DragAxes axes = {}) {
        GraphDrag g = drag_handle(scene(), h, to, timing.duration(), axes);
        Document::EditScope scope(doc, "test drag");
        for (const SceneEdit& e : g.edits)
            EXPECT_TRUE(scope.apply(e).is_ok());
        scope.commit();
        rebuild();
        return g;
    }
};

// Span i's normalized start and width in the fixture: keys at 0, 1, 2, 4 s of 4 s.
constexpr double span_start[] = {0.0, 0.25, 0.5};
constexpr double span_width[] = {0.25, 0.25, 0.5};
constexpr double span_delta[] = {0.3, 0.3, 0.4};

double at_tau(int span, double tau) {
    return span_start[span] + tau * span_width[span];
}

// integral of the keyed v(t) over span i (normalized time), 8-point Gauss-Legendre on pieces
// split at `breaks` (tau): v is a polynomial of degree <= 1 between them, so this is exact to
// rounding.
double span_area(const KeyedTiming& timing, int i, std::vector<double> breaks) {
    static constexpr double x[] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
    static constexpr double w[] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
    breaks.insert(breaks.begin(), 0.0);
    breaks.push_back(1.0);
    double total = 0.0;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        const double a = at_tau(i, breaks[k]), b = at_tau(i, breaks[k + 1]);
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        for (int j = 0; j < 4; ++j)
            total += half * w[j] *
                     (timing.evaluate(mid - half * x[j]).v + timing.evaluate(mid + half * x[j]).v);
    }
    return total;
}

const PlacedHandle* find(const std::vector<PlacedHandle>& hs, HandleKind kind, int index) {
    for (const PlacedHandle& h : hs)
        if (h.handle.kind == kind && h.handle.index == index) return &h;
    return nullptr;
}

TEST(GraphHandles, SitWhereTheProfilesPutThem) {
    Fixture f;
    const auto v = graph_handles(f.scene(), GraphKind::velocity);
    // Trapezoid (span 1, t1 = 0.2, t2 = 0.8, v = 1.25): corners on the plateau v delta / w.
    const PlacedHandle* t1 = find(v, HandleKind::trapezoid_t1, 1);
    ASSERT_NE(t1, nullptr);
    EXPECT_NEAR(t1->at.x, at_tau(1, 0.2), 1e-15);
    EXPECT_NEAR(t1->at.y, 1.25 * 0.3 / 0.25, 1e-12);
    // The plateau grip sits between the corners.
    const PlacedHandle* pv = find(v, HandleKind::trapezoid_v, 1);
    ASSERT_NE(pv, nullptr);
    EXPECT_NEAR(pv->at.x, at_tau(1, 0.5), 1e-15);
    // Sine-constant (span 0, k1 = 0.2): at the speed of the constant section, eq. 8 / eq. 11.
    const PlacedHandle* k1 = find(v, HandleKind::sine_k1, 0);
    ASSERT_NE(k1, nullptr);
    const double d = 2.0 / M_PI * 0.2 + 0.6 + 2.0 / M_PI * 0.2;
    EXPECT_NEAR(k1->at.x, at_tau(0, 0.2), 1e-15);
    EXPECT_NEAR(k1->at.y, 0.3 / 0.25 / d, 1e-12);
    // Cubic-bezier (span 2, (0.3, 0.2, 0.7, 0.9)): the start handle at influence x1 and the key's
    // speed y1 / x1 delta / w; the end handle at x2 and (1 - y2) / (1 - x2) delta / w.
    const PlacedHandle* out = find(v, HandleKind::bezier_out, 2);
    const PlacedHandle* in = find(v, HandleKind::bezier_in, 2);
    ASSERT_NE(out, nullptr);
    ASSERT_NE(in, nullptr);
    EXPECT_NEAR(out->at.x, at_tau(2, 0.3), 1e-15);
    EXPECT_NEAR(out->at.y, 0.2 / 0.3 * 0.4 / 0.5, 1e-12);
    EXPECT_NEAR(out->anchor.x, 0.5, 1e-15);
    EXPECT_NEAR(in->at.x, at_tau(2, 0.7), 1e-15);
    EXPECT_NEAR(in->at.y, 0.1 / 0.3 * 0.4 / 0.5, 1e-12);
    // Every key has a time grip on the velocity graph.
    for (int k = 0; k < 4; ++k)
        EXPECT_NE(find(v, HandleKind::key_time, k), nullptr) << k;

    // Distance graph: keys at (t, place), the value-graph handles at (x, p0 + y delta).
    const auto s = graph_handles(f.scene(), GraphKind::distance);
    const PlacedHandle* key2 = find(s, HandleKind::key, 2);
    ASSERT_NE(key2, nullptr);
    EXPECT_EQ(key2->at, glm::dvec2(0.5, 0.6));
    const PlacedHandle* h2 = find(s, HandleKind::bezier_in, 2);
    ASSERT_NE(h2, nullptr);
    EXPECT_NEAR(h2->at.y, 0.6 + 0.9 * 0.4, 1e-15);
    EXPECT_EQ(find(s, HandleKind::trapezoid_t1, 1), nullptr);
    EXPECT_TRUE(graph_handles(f.scene(), GraphKind::acceleration).empty());
}

TEST(GraphHitTest, FindsTheNearestHandleAndPrefersParametersToKeys) {
    Fixture f;
    const glm::dvec2 tol(0.01, 0.05);
    const glm::dvec2 corner(at_tau(1, 0.2), 1.25 * 0.3 / 0.25);
    auto hit = hit_test(f.scene(), GraphKind::velocity, corner + glm::dvec2(0.004, -0.02), tol);
    ASSERT_TRUE(hit);
    EXPECT_EQ(*hit, (GraphHandle{GraphKind::velocity, HandleKind::trapezoid_t1, 1}));
    // Anywhere along key 2's line (t = 0.5), away from the handles: the key's time.
    hit = hit_test(f.scene(), GraphKind::velocity, {0.505, 0.2}, tol);
    ASSERT_TRUE(hit);
    EXPECT_EQ(*hit, (GraphHandle{GraphKind::velocity, HandleKind::key_time, 2}));
    // The first key never moves in time; nothing else is near.
    EXPECT_FALSE(hit_test(f.scene(), GraphKind::velocity, {0.002, 0.2}, tol));
    EXPECT_FALSE(hit_test(f.scene(), GraphKind::velocity, {0.4, 0.1}, tol));
    // On the distance graph key 0 moves in place, so it is hit.
    hit = hit_test(f.scene(), GraphKind::distance, {0.002, 0.01}, tol);
    ASSERT_TRUE(hit);
    EXPECT_EQ(*hit, (GraphHandle{GraphKind::distance, HandleKind::key, 0}));
    EXPECT_FALSE(hit_test(f.scene(), GraphKind::acceleration, corner, tol));
}

TEST(GraphDragSineConstant, K1AndK2FollowThePointerWithinTheirOrder) {
    Fixture f;
    GraphDrag g = f.drag({GraphKind::velocity, HandleKind::sine_k1, 0}, {at_tau(0, 0.35), 9.0});
    EXPECT_FALSE(g.clamped);
    EXPECT_NEAR(f.span(0).sine_constant.k1, 0.35, 1e-12);
    EXPECT_EQ(f.span(0).sine_constant.k2, 0.8);
    EXPECT_NE(g.readout.find("k1 = 0.35"), std::string::npos) << g.readout;
    // Past k2: k1 stops at k2 and says why.
    g = f.drag({GraphKind::velocity, HandleKind::sine_k1, 0}, {at_tau(0, 0.95), 0.0});
    EXPECT_EQ(f.span(0).sine_constant.k1, 0.8);
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("k1"), std::string::npos) << g.clamped->text;
    g = f.drag({GraphKind::velocity, HandleKind::sine_k2, 0}, {at_tau(0, 0.9), 0.0});
    EXPECT_NEAR(f.span(0).sine_constant.k2, 0.9, 1e-12);
    g = f.drag({GraphKind::velocity, HandleKind::sine_k2, 0}, {at_tau(0, 1.7), 0.0});
    EXPECT_EQ(f.span(0).sine_constant.k2, 1.0);
    EXPECT_TRUE(g.clamped);
    EXPECT_EQ(f.span(1).kind, ProfileKind::trapezoid); // the other spans untouched
    EXPECT_EQ(f.span(1), graph_scene().motion.spans[1]);
}

TEST(GraphDragTrapezoid, CornersAndPlateauKeepTheAreaRule) {
    using P = TrapezoidParameter;
    for (P derived : {P::v, P::t1, P::t2}) {
        Fixture f;
        {
            Document::EditScope scope(f.doc, "derived");
            TimingFunction p = f.span(1);
            p.derived = derived;
            ASSERT_TRUE(scope.apply(SetSpan{1, p}).is_ok());
        }
        f.rebuild();
        const std::string what = "derived " + std::string(to_string(derived));
        struct Step {
            HandleKind kind;
            glm::dvec2 to;
        };
        const double peak = 1.25 * 0.3 / 0.25;
        for (const Step& step : {Step{HandleKind::trapezoid_t1, {at_tau(1, 0.3), 0.0}},
                                 Step{HandleKind::trapezoid_t2, {at_tau(1, 0.75), 0.0}},
                                 Step{HandleKind::trapezoid_v, {0.0, peak * 1.1}},
                                 Step{HandleKind::trapezoid_v, {0.0, peak * 0.95}}}) {
            const TrapezoidProfile before = f.span(1).trapezoid;
            const GraphDrag g = f.drag({GraphKind::velocity, step.kind, 1}, step.to);
            const TrapezoidProfile& after = f.span(1).trapezoid;
            ASSERT_EQ(g.edits.size(), 1u) << what;
            // The dragged parameter is where the pointer says (unless clamped).
            if (!g.clamped) {
                if (step.kind == HandleKind::trapezoid_t1) {
                    EXPECT_NEAR(after.t1, 0.3, 1e-12) << what;
                } else if (step.kind == HandleKind::trapezoid_t2) {
                    EXPECT_NEAR(after.t2, 0.75, 1e-12) << what;
                } else {
                    EXPECT_NEAR(after.v * 0.3 / 0.25, step.to.y, 1e-12) << what;
                }
            }
            // Exactly one other parameter followed: the span's derived one, or its stand-in.
            const P dragged = step.kind == HandleKind::trapezoid_t1   ? P::t1
                              : step.kind == HandleKind::trapezoid_t2 ? P::t2
                                                                      : P::v;
            const P follows = trapezoid_follower(dragged, derived);
            for (P q : {P::t1, P::t2, P::v}) {
                if (q == dragged || q == follows) continue;
                const double b = q == P::t1 ? before.t1 : q == P::t2 ? before.t2 : before.v;
                const double a = q == P::t1 ? after.t1 : q == P::t2 ? after.t2 : after.v;
                EXPECT_EQ(a, b) << what << ": " << to_string(q) << " must stay";
            }
            // eq. 14 on the written values, and the area under the keyed v(t) over the span is
            // the span's distance.
            EXPECT_NEAR(after.v * (1.0 + after.t2 - after.t1) / 2.0, 1.0, 1e-12) << what;
            EXPECT_NEAR(span_area(f.timing, 1, {after.t1, after.t2}), 0.3, 1e-12) << what;
        }
    }
}

TEST(GraphDragTrapezoid, APlateauBeyondTheRangeIsClampedWithTheReason) {
    Fixture f; // derived v: the plateau drags t2 along (eq. 16)
    const GraphDrag g = f.drag({GraphKind::velocity, HandleKind::trapezoid_v, 1}, {0.4, 50.0});
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("v stays in"), std::string::npos) << g.clamped->text;
    EXPECT_EQ(f.span(1).trapezoid.v, 2.0);
    EXPECT_NEAR(f.span(1).trapezoid.t2, f.span(1).trapezoid.t1, 1e-15); // a triangle
    // Down to where t2 would pass 1: v >= 2 / (2 - t1) (eq. 16).
    const GraphDrag low = f.drag({GraphKind::velocity, HandleKind::trapezoid_v, 1}, {0.4, 0.1});
    ASSERT_TRUE(low.clamped);
    EXPECT_NE(low.clamped->text.find("eq. 16"), std::string::npos) << low.clamped->text;
    EXPECT_NEAR(f.span(1).trapezoid.v, 2.0 / (2.0 - 0.2), 1e-15);
    EXPECT_NEAR(f.span(1).trapezoid.t2, 1.0, 1e-12);
    EXPECT_TRUE(validate(f.span(1)).is_ok());
}

TEST(GraphDragBezier, SpeedAndInfluenceAsAfterEffectsHasThem) {
    Fixture f;
    // Start handle of span 2 (key 2) to influence 25 % at graph speed 1.2.
    GraphDrag g = f.drag({GraphKind::velocity, HandleKind::bezier_out, 2}, {at_tau(2, 0.25), 1.2});
    EXPECT_FALSE(g.clamped);
    const CubicBezierProfile& b = f.span(2).cubic_bezier;
    EXPECT_NEAR(b.x1, 0.25, 1e-12);
    EXPECT_EQ(b.x2, 0.7);
    EXPECT_EQ(b.y2, 0.9);
    // The speed just after key 2 is the pointer's height: fractions per second times duration.
    EXPECT_NEAR(f.timing.speeds(2).after * 4.0, 1.2, 1e-12);
    // In path units per second: 1.2 L / D = 3.
    EXPECT_NE(g.readout.find("speed 3 units/s"), std::string::npos) << g.readout;
    EXPECT_NE(g.readout.find("influence 25 %"), std::string::npos) << g.readout;
    // The end handle (key 3): influence 1 - x2, the speed before the key.
    g = f.drag({GraphKind::velocity, HandleKind::bezier_in, 2}, {at_tau(2, 0.6), 0.5});
    EXPECT_NEAR(f.span(2).cubic_bezier.x2, 0.6, 1e-12);
    EXPECT_NEAR(f.timing.speeds(3).before * 4.0, 0.5, 1e-12);
    // Past the key: influence stops at 0.1 % and says so.
    g = f.drag({GraphKind::velocity, HandleKind::bezier_out, 2}, {at_tau(2, -0.2), 1.0});
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("influence"), std::string::npos);
    EXPECT_NEAR(f.span(2).cubic_bezier.x1, 0.001, 1e-15);
    // A speed the handle cannot reach within |y| <= 100.
    g = f.drag({GraphKind::velocity, HandleKind::bezier_out, 2}, {at_tau(2, 1.0), 1e6});
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("y1"), std::string::npos);
    EXPECT_EQ(f.span(2).cubic_bezier.y1, max_bezier_y);
    EXPECT_TRUE(validate(f.span(2)).is_ok());
}

TEST(GraphDragBezier, ValueGraphHandlesAreTheControlPoints) {
    Fixture f;
    GraphDrag g =
        f.drag({GraphKind::distance, HandleKind::bezier_out, 2}, {at_tau(2, 0.4), 0.6 + 0.1 * 0.4});
    EXPECT_FALSE(g.clamped);
    EXPECT_NEAR(f.span(2).cubic_bezier.x1, 0.4, 1e-12);
    EXPECT_NEAR(f.span(2).cubic_bezier.y1, 0.1, 1e-12);
    g = f.drag({GraphKind::distance, HandleKind::bezier_in, 2}, {at_tau(2, 1.3), 0.6 + 1.2 * 0.4});
    ASSERT_TRUE(g.clamped); // x2 beyond the span
    EXPECT_EQ(f.span(2).cubic_bezier.x2, 1.0);
    EXPECT_NEAR(f.span(2).cubic_bezier.y2, 1.2, 1e-12); // overshoot is allowed
}

TEST(GraphDragKeys, VelocityGraphRetimesToFramesBetweenTheNeighbours) {
    Fixture f;
    GraphDrag g = f.drag({GraphKind::velocity, HandleKind::key_time, 1}, {1.49 / 4.0, 0.0});
    EXPECT_DOUBLE_EQ(f.spec().keys[1].time, 36.0 / 24.0); // frame 36, the nearest
    EXPECT_NE(g.readout.find("frame 36"), std::string::npos) << g.readout;
    g = f.drag({GraphKind::velocity, HandleKind::key_time, 1}, {0.9, 0.0});
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("before key 2"), std::string::npos) << g.clamped->text;
    EXPECT_DOUBLE_EQ(f.spec().keys[1].time, 47.0 / 24.0);
    EXPECT_EQ(f.spec().keys[1].place, KeyPlace::at_fraction(0.3));
}

TEST(GraphDragKeys, DistanceGraphMovesTimeAndPlace) {
    Fixture f;
    GraphDrag g = f.drag({GraphKind::distance, HandleKind::key, 2}, {60.0 / 96.0, 0.7});
    EXPECT_DOUBLE_EQ(f.spec().keys[2].time, 2.5);
    EXPECT_EQ(f.spec().keys[2].place, KeyPlace::at_fraction(0.7));
    EXPECT_FALSE(g.clamped);
    g = f.drag({GraphKind::distance, HandleKind::key, 2}, {60.0 / 96.0, 1.4});
    ASSERT_TRUE(g.clamped);
    EXPECT_NE(g.clamped->text.find("place"), std::string::npos);
    EXPECT_EQ(f.spec().keys[2].place, KeyPlace::at_fraction(1.0));
    // Time only: the place (a control point here) is kept.
    {
        Document::EditScope s(f.doc, "pin");
        ASSERT_TRUE(s.apply(MoveKeyPlace{1, KeyPlace::at_point(1)}).is_ok());
    }
    f.rebuild();
    g = f.drag({GraphKind::distance, HandleKind::key, 1}, {0.3, 0.2}, {true, false});
    EXPECT_DOUBLE_EQ(f.spec().keys[1].time, 29.0 / 24.0);
    EXPECT_EQ(f.spec().keys[1].place, KeyPlace::at_point(1));
}

TEST(GraphEditor, OneDragIsOneUndoStep) {
    Fixture f;
    const Scene original = f.doc.scene();
    GraphEditor ed;
    const GraphHandle h{GraphKind::velocity, HandleKind::trapezoid_t1, 1};
    ed.begin(f.doc, f.scene(), h, {at_tau(1, 0.2), 1.5}, {0.01, 0.05});
    EXPECT_TRUE(ed.dragging());
    for (double tau : {0.22, 0.26, 0.31, 0.9, 0.35}) {
        const auto msg = ed.drag(f.scene(), {at_tau(1, tau), 1.5});
        EXPECT_EQ(msg.has_value(), tau == 0.9) << tau; // past t2: clamped, with the reason
        f.rebuild();
    }
    EXPECT_NE(ed.readout().find("t1 = 0.35"), std::string::npos) << ed.readout();
    EXPECT_TRUE(ed.end());
    EXPECT_FALSE(ed.dragging());
    EXPECT_NEAR(f.span(1).trapezoid.t1, 0.35, 1e-12);
    EXPECT_EQ(f.doc.undo_label(), "Drag t1 of span 1 on the graph");
    ASSERT_TRUE(f.doc.undo());
    EXPECT_EQ(f.doc.scene(), original);
    EXPECT_FALSE(f.doc.can_undo());
}

TEST(GraphEditor, CancelRestoresTheSceneWithoutAStep) {
    Fixture f;
    const Scene original = f.doc.scene();
    GraphEditor ed;
    ed.begin(f.doc, f.scene(), {GraphKind::velocity, HandleKind::sine_k2, 0}, {0.2, 1.0},
             {0.01, 0.05});
    ed.drag(f.scene(), {at_tau(0, 0.5), 1.0});
    EXPECT_NE(f.doc.scene(), original);
    ed.cancel();
    EXPECT_EQ(f.doc.scene(), original);
    EXPECT_FALSE(f.doc.can_undo());
}

TEST(GraphEditor, DistanceKeyAxesWakeOnlyPastTheTolerance) {
    Fixture f;
    GraphEditor ed;
    const glm::dvec2 tol(0.01, 0.05);
    ed.begin(f.doc, f.scene(), {GraphKind::distance, HandleKind::key, 2}, {0.5, 0.6}, tol);
    ed.drag(f.scene(), {0.502, 0.63}); // inside the dead zone on both axes: nothing moves
    EXPECT_EQ(f.doc.scene(), graph_scene());
    ed.drag(f.scene(), {0.6, 0.62}); // past it in time only
    f.rebuild();
    EXPECT_DOUBLE_EQ(f.spec().keys[2].time, 58.0 / 24.0); // 0.6 * 96 = frame 57.6 -> 58
    EXPECT_EQ(f.spec().keys[2].place, KeyPlace::at_fraction(0.6));
    ed.drag(f.scene(), {0.6, 0.8}); // and now in place
    EXPECT_EQ(f.spec().keys[2].place, KeyPlace::at_fraction(0.8));
    EXPECT_TRUE(ed.end());
}

TEST(GraphEditor, ALastKeyDragUsesTheDurationItBeganWith) {
    Fixture f;
    GraphEditor ed;
    ed.begin(f.doc, f.scene(), {GraphKind::velocity, HandleKind::key_time, 3}, {1.0, 0.0},
             {0.01, 0.05});
    // The same pointer twice: the duration shrinks after the first, the second must not move on.
    for (int i = 0; i < 2; ++i) {
        ed.drag(f.scene(), {0.75, 0.0});
        f.rebuild();
        EXPECT_DOUBLE_EQ(f.spec().keys[3].time, 3.0) << i;
    }
    EXPECT_TRUE(ed.end());
}

TEST(GraphView, ZoomKeepsThePointUnderThePointer) {
    GraphView v;
    EXPECT_TRUE(v.fitted());
    v.zoom(4.0, 0.3);
    EXPECT_NEAR(v.width(), 0.25, 1e-15);
    // 0.3 was 30 % across the window and still is.
    EXPECT_NEAR((0.3 - v.t0()) / v.width(), 0.3, 1e-12);
    EXPECT_NEAR(v.x_of(0.3, 100.0, 300.0), 160.0, 1e-9);
    EXPECT_NEAR(v.t_at(160.0, 100.0, 300.0), 0.3, 1e-12);
    v.wheel(-1.0, 0.3); // one notch out: 1.25 times wider
    EXPECT_NEAR(v.width(), 0.3125, 1e-15);
    v.pan(10.0); // stops at the end
    EXPECT_EQ(v.t1(), 1.0);
    EXPECT_NEAR(v.width(), 0.3125, 1e-15);
    v.pan(-10.0);
    EXPECT_EQ(v.t0(), 0.0);
    v.zoom(1e12, 0.0); // no narrower than min_width
    EXPECT_NEAR(v.width(), GraphView::min_width, 1e-18);
    v.zoom(1e-12, 0.5); // no wider than the motion
    EXPECT_TRUE(v.fitted());
    v.set(0.4, 0.6);
    v.fit();
    EXPECT_TRUE(v.fitted());
}

TEST(TrapezoidFollower, TheDerivedParameterUnlessItIsTheDraggedOne) {
    using P = TrapezoidParameter;
    EXPECT_EQ(trapezoid_follower(P::t1, P::v), P::v);
    EXPECT_EQ(trapezoid_follower(P::t1, P::t2), P::t2);
    EXPECT_EQ(trapezoid_follower(P::t1, P::t1), P::v);
    EXPECT_EQ(trapezoid_follower(P::v, P::v), P::t2);
    EXPECT_EQ(trapezoid_follower(P::v, P::t1), P::t1);
    EXPECT_EQ(trapezoid_follower(P::t2, P::t2), P::v);
}

} // namespace
} // namespace mp
