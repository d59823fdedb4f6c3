// The canvas tools as pure logic: CanvasInput frames against a Document and a ViewTransform.
#include "ui/canvas_tools.hpp"

#include "core/curve.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace mp {
namespace {

// A view away from the origin and not 1:1, so sign or scale slips show.
ViewTransform test_view() {
    ViewTransform v;
    v.center = {37.0, -12.0};
    v.pixels_per_unit = 2.5;
    v.canvas_size = {800.0, 600.0};
    return v;
}

class Tools : public ::testing::Test {
protected:
    Document doc;
    ViewTransform view = test_view();
    CanvasTools tools;

    CanvasInput at(glm::dvec2 px) {
        CanvasInput in;
        in.mouse = px;
        in.hovered = true;
        return in;
    }
    CanvasTools::Result step(CanvasInput in) {
        const Curve curve(doc.scene().curve.kind == CurveKind::hermite &&
                                  doc.scene().curve.tangents.size() !=
                                      doc.scene().curve.points.size()
                              ? CurveSpec{}
                              : doc.scene().curve);
        return tools.update(doc, view, in, &curve);
    }
    void click(glm::dvec2 px, bool ctrl = false) {
        CanvasInput in = at(px);
        in.ctrl = ctrl;
        in.left_pressed = in.left_down = true;
        step(in);
        in.left_pressed = false;
        in.left_down = false;
        in.left_released = true;
        step(in);
    }
    CanvasTools::Result drag(glm::dvec2 from, glm::dvec2 to, bool shift = false, bool alt = false) {
        CanvasInput in = at(from);
        in.shift = shift;
        in.alt = alt;
        in.left_pressed = in.left_down = true;
        step(in);
        in.left_pressed = false;
        for (int i = 1; i <= 10; ++i) {
            in.mouse = from + (to - from) * (i / 10.0);
            step(in);
        }
        in.left_down = false;
        in.left_released = true;
        return step(in);
    }
    glm::dvec2 px(glm::dvec2 scene) const { return view.to_pixels(scene); }
    const std::vector<glm::dvec2>& points() const { return doc.scene().curve.points; }
    void set_points(CurveKind kind, std::vector<glm::dvec2> pts,
                    std::vector<glm::dvec2> tans = {}) {
        Scene s;
        s.curve.kind = kind;
        s.curve.points = std::move(pts);
        s.curve.tangents = std::move(tans);
        doc.reset(s, {});
    }
};

void expect_near(glm::dvec2 a, glm::dvec2 b, double tol, const char* what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
}

TEST_F(Tools, ClickOnEmptyCanvasAppendsThePointUnderThePointer) {
    click({100.0, 450.0});
    click({600.0, 120.0});
    ASSERT_EQ(points().size(), 2u);
    // Positions are rounded to a decimal step below a twentieth of a pixel.
    expect_near(points()[0], view.to_scene({100.0, 450.0}), 0.02 / view.pixels_per_unit, "first");
    expect_near(points()[1], view.to_scene({600.0, 120.0}), 0.02 / view.pixels_per_unit, "second");
    EXPECT_EQ(tools.selected_point(), 1);
    EXPECT_TRUE(doc.dirty());
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(points().size(), 1u) << "each click is its own undo step";
}

TEST_F(Tools, DraggingAPointMovesItAndOneUndoPutsItBack) {
    set_points(CurveKind::catmull_rom, {{10.0, 20.0}, {60.0, -30.0}, {110.0, 5.0}});
    const glm::dvec2 start = points()[1];
    drag(px(start), px(start) + glm::dvec2(50.0, -40.0));
    expect_near(points()[1], start + glm::dvec2(20.0, 16.0), 1e-9, "moved by (50, -40) px / 2.5");
    EXPECT_EQ(points().size(), 3u);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(points()[1], start) << "the whole drag is one undo step";
    EXPECT_FALSE(doc.can_undo());
}

TEST_F(Tools, ClickWithoutMovingSelectsAndRecordsNothing) {
    set_points(CurveKind::linear, {{10.0, 20.0}, {60.0, -30.0}});
    click(px(points()[0]));
    EXPECT_EQ(tools.selected_point(), 0);
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
}

TEST_F(Tools, HermiteDragFromAPointDrawsItsTangent) {
    set_points(CurveKind::hermite, {{10.0, 20.0}, {60.0, -30.0}}, {{1.0, 0.0}, {1.0, 0.0}});
    const glm::dvec2 p0 = points()[0];
    // The arrow's tip follows the pointer: tip = P + T / 3, so T = 3 (tip - P).
    drag(px(p0), px(p0) + glm::dvec2(30.0, -20.0));
    expect_near(doc.scene().curve.tangents[0], 3.0 * glm::dvec2(12.0, 8.0), 1e-9, "tangent");
    EXPECT_EQ(points()[0], p0) << "the point stays";
    EXPECT_EQ(doc.scene().curve.tangents[1], glm::dvec2(1.0, 0.0));
}

TEST_F(Tools, HermiteShiftDragMovesThePointAndKeepsItsTangent) {
    set_points(CurveKind::hermite, {{10.0, 20.0}, {60.0, -30.0}}, {{4.0, 2.0}, {1.0, 0.0}});
    const glm::dvec2 p1 = points()[1];
    drag(px(p1), px(p1) + glm::dvec2(-25.0, 10.0), /*shift=*/true);
    expect_near(points()[1], p1 + glm::dvec2(-10.0, -4.0), 1e-9, "moved");
    EXPECT_EQ(doc.scene().curve.tangents[1], glm::dvec2(1.0, 0.0));
}

TEST_F(Tools, HermiteTangentHandleCanBeDraggedAgain) {
    set_points(CurveKind::hermite, {{10.0, 20.0}, {60.0, -30.0}}, {{30.0, 0.0}, {1.0, 0.0}});
    const glm::dvec2 tip = points()[0] + doc.scene().curve.tangents[0] / 3.0; // (20, 20)
    const CanvasHit hit = tools.hit_test(doc.scene(), view, px(tip), 1.0, nullptr);
    ASSERT_EQ(hit.kind, CanvasHit::Kind::tangent_handle);
    EXPECT_EQ(hit.index, 0);
    drag(px(tip), px(tip) + glm::dvec2(0.0, -25.0)); // 10 units up in the scene
    expect_near(doc.scene().curve.tangents[0], glm::dvec2(30.0, 30.0), 1e-9, "tangent");
    EXPECT_EQ(points()[0], glm::dvec2(10.0, 20.0));
}

TEST_F(Tools, HermiteAppendKeepsOneTangentPerPoint) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::hermite});
    click({200.0, 300.0});
    click({400.0, 250.0});
    click({600.0, 320.0});
    const CurveSpec& c = doc.scene().curve;
    ASSERT_EQ(c.points.size(), 3u);
    ASSERT_EQ(c.tangents.size(), 3u);
    // New end points point away from their neighbour; the lone first point got the same chord.
    EXPECT_EQ(c.tangents[2], c.points[2] - c.points[1]);
    EXPECT_EQ(c.tangents[0], c.points[1] - c.points[0]);
}

TEST_F(Tools, BezierPlainClicksPlaceControlPointsInOrder) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::bezier});
    EXPECT_NE(next_step_advice(doc.scene().curve).find("first anchor"), std::string::npos);
    click({100.0, 400.0});
    click({200.0, 200.0});
    EXPECT_NE(next_step_advice(doc.scene().curve).find("2 more points complete the next segment"),
              std::string::npos)
        << next_step_advice(doc.scene().curve);
    click({400.0, 200.0});
    click({500.0, 400.0});
    EXPECT_EQ(segment_count(doc.scene().curve), 1);
    EXPECT_EQ(pending_point_count(doc.scene().curve), 0);
    EXPECT_NE(next_step_advice(doc.scene().curve).find("3 more points"), std::string::npos);
}

TEST_F(Tools, BezierClickDragPlacesASmoothAnchorWithMirroredHandles) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::bezier});
    drag({100.0, 400.0}, {150.0, 300.0}); // first anchor + its out handle
    ASSERT_EQ(points().size(), 2u);
    drag({500.0, 350.0}, {560.0, 420.0}); // in handle (mirrored), anchor, out handle
    ASSERT_EQ(points().size(), 5u);
    const glm::dvec2 a1 = points()[3], h_in = points()[2], h_out = points()[4];
    expect_near(a1, view.to_scene({500.0, 350.0}), 0.02, "anchor at the press");
    expect_near(h_out, view.to_scene({560.0, 420.0}), 0.02, "out handle at the release");
    EXPECT_EQ(h_in, 2.0 * a1 - h_out) << "mirrored: the joint is C1";
    drag({700.0, 200.0}, {720.0, 150.0});
    ASSERT_EQ(points().size(), 8u);
    EXPECT_EQ(segment_count(doc.scene().curve), 2);
    const Curve curve(doc.scene().curve);
    const auto joints = curve.joint_continuity();
    ASSERT_EQ(joints.size(), 1u);
    EXPECT_TRUE(joints[0] == Continuity::C1 || joints[0] == Continuity::C2);
    // The whole pen gesture is one undo step.
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(points().size(), 5u);
}

TEST_F(Tools, BezierPlainClickAfterAnAnchorThenDragAddsTheMissingOutHandle) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::bezier});
    click({100.0, 400.0});                // corner anchor 0
    drag({500.0, 350.0}, {560.0, 420.0}); // out handle of 0 (a third along), in, anchor, out
    ASSERT_EQ(points().size(), 5u);
    const glm::dvec2 a0 = points()[0], a1 = points()[3];
    expect_near(points()[1], a0 + (a1 - a0) / 3.0, 1e-9, "out handle a third of the way");
    EXPECT_EQ(points()[2], 2.0 * a1 - points()[4]);
}

TEST_F(Tools, DraggingABezierAnchorCarriesItsHandles) {
    set_points(CurveKind::bezier,
               {{0, 0}, {10, 20}, {30, 20}, {40, 0}, {50, -20}, {70, -20}, {80, 0}});
    const auto before = points();
    drag(px(before[3]), px(before[3]) + glm::dvec2(25.0, 0.0)); // +10 units in x
    for (int i : {2, 3, 4})
        expect_near(points()[i], before[i] + glm::dvec2(10, 0), 1e-9, "moved");
    for (int i : {0, 1, 5, 6})
        EXPECT_EQ(points()[i], before[i]);
    ASSERT_TRUE(doc.undo());
    drag(px(before[3]), px(before[3]) + glm::dvec2(25.0, 0.0), false, /*alt=*/true);
    EXPECT_EQ(points()[2], before[2]) << "Alt moves the anchor alone";
}

TEST_F(Tools, DraggingAMirroredHandleKeepsTheJointMirrored) {
    set_points(CurveKind::bezier,
               {{0, 0}, {10, 20}, {30, 20}, {40, 0}, {50, -20}, {70, -20}, {80, 0}});
    const glm::dvec2 a = points()[3];
    drag(px(points()[4]), px(points()[4]) + glm::dvec2(10.0, 20.0));
    EXPECT_EQ(points()[2], 2.0 * a - points()[4]);
}

TEST_F(Tools, ClickOnTheCurveInsertsAPointOnIt) {
    set_points(CurveKind::catmull_rom, {{0.0, 0.0}, {60.0, 40.0}, {120.0, -10.0}, {150.0, 30.0}});
    const Curve before(doc.scene().curve);
    const glm::dvec2 on = before.position(CurveParam{1, 0.4});
    click(px(on));
    ASSERT_EQ(points().size(), 5u);
    // Inserted between points 1 and 2, on the curve as it was (sampling is exact to the pixel).
    EXPECT_LT(glm::length(points()[2] - on), 1.0 / view.pixels_per_unit);
    EXPECT_EQ(points()[1], glm::dvec2(60.0, 40.0));
    EXPECT_EQ(points()[3], glm::dvec2(120.0, -10.0));
    EXPECT_EQ(tools.selected_point(), 2);
}

TEST_F(Tools, CtrlClickOnTheCurveAppendsInstead) {
    set_points(CurveKind::linear, {{0.0, 0.0}, {100.0, 0.0}});
    click(px({50.0, 0.0}), /*ctrl=*/true);
    ASSERT_EQ(points().size(), 3u);
    expect_near(points()[2], {50.0, 0.0}, 0.01, "appended at the end");
}

TEST_F(Tools, ClickOnABezierCurveSplitsItWithoutChangingItsShape) {
    set_points(CurveKind::bezier, {{0, 0}, {10, 40}, {50, 40}, {60, 0}});
    const Curve before(doc.scene().curve);
    click(px(before.position(CurveParam{0, 0.3})));
    ASSERT_EQ(points().size(), 7u);
    const Curve after(doc.scene().curve);
    ASSERT_EQ(after.segment_count(), 2);
    EXPECT_EQ(points()[0], glm::dvec2(0, 0));
    EXPECT_EQ(points()[6], glm::dvec2(60, 0));
    // de Casteljau: every point of the old curve is on the new one (max distance to dense
    // samples of the new curve is tiny).
    for (int k = 0; k <= 20; ++k) {
        const glm::dvec2 p = before.position(CurveParam{0, k / 20.0});
        double best = 1e9;
        for (int j = 0; j <= 4000; ++j)
            best = std::min(best, glm::length(after.position(j * 2.0 / 4000) - p));
        EXPECT_LT(best, 0.05) << "k = " << k;
    }
}

TEST_F(Tools, RightClickDeletesAPoint) {
    set_points(CurveKind::linear, {{0.0, 0.0}, {50.0, 10.0}, {100.0, 0.0}});
    CanvasInput in = at(px(points()[1]));
    in.right_pressed = true;
    EXPECT_TRUE(step(in).edit_committed);
    ASSERT_EQ(points().size(), 2u);
    EXPECT_EQ(points()[1], glm::dvec2(100.0, 0.0));
}

TEST_F(Tools, RightClickOnATangentTipResetsThatTangent) {
    set_points(CurveKind::hermite, {{0.0, 0.0}, {50.0, 10.0}, {100.0, 0.0}},
               {{1, 0}, {60, 45}, {3, 0}});
    const glm::dvec2 tip = points()[1] + doc.scene().curve.tangents[1] / 3.0;
    CanvasInput in = at(px(tip));
    in.right_pressed = true;
    EXPECT_TRUE(step(in).edit_committed);
    ASSERT_EQ(points().size(), 3u) << "the point stays";
    EXPECT_EQ(doc.scene().curve.tangents[1], glm::dvec2(50.0, 0.0)) << "(P2 - P0) / 2";
    EXPECT_EQ(doc.scene().curve.tangents[0], glm::dvec2(1, 0));
}

TEST_F(Tools, DeleteRemovesTheSelectedPoint) {
    set_points(CurveKind::hermite, {{0.0, 0.0}, {50.0, 10.0}, {100.0, 0.0}},
               {{1, 0}, {2, 0}, {3, 0}});
    click(px(points()[1]));
    ASSERT_EQ(tools.selected_point(), 1);
    CanvasInput in = at(px(points()[1]));
    in.delete_pressed = true;
    step(in);
    EXPECT_EQ(points().size(), 2u);
    EXPECT_EQ(doc.scene().curve.tangents, (std::vector<glm::dvec2>{{1, 0}, {3, 0}}));
    EXPECT_EQ(tools.selected_point(), -1);
}

TEST_F(Tools, DeletingABezierAnchorRemovesItsHandlesSoRolesStay) {
    set_points(CurveKind::bezier, {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, -1}, {5, -1}, {6, 0}});
    EXPECT_EQ(delete_point(doc, 3).severity, Severity::info);
    EXPECT_EQ(points(), (std::vector<glm::dvec2>{{0, 0}, {1, 1}, {5, -1}, {6, 0}}));
    EXPECT_EQ(delete_point(doc, 1).severity, Severity::warning) << "a lone handle is refused";
    EXPECT_EQ(points().size(), 4u);
    EXPECT_EQ(delete_point(doc, 3).severity, Severity::info) << "the last point may go";
    EXPECT_EQ(points().size(), 3u);
}

TEST_F(Tools, EscapeCancelsADragWithoutAnUndoStep) {
    set_points(CurveKind::linear, {{0.0, 0.0}, {50.0, 10.0}});
    const glm::dvec2 p = points()[1];
    CanvasInput in = at(px(p));
    in.left_pressed = in.left_down = true;
    step(in);
    in.left_pressed = false;
    in.mouse += glm::dvec2(40.0, 40.0);
    step(in);
    EXPECT_NE(points()[1], p);
    in.escape_pressed = true;
    step(in);
    EXPECT_EQ(points()[1], p);
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(tools.dragging());
}

TEST_F(Tools, MiddleDragPansAndWheelZoomsAtThePointer) {
    const glm::dvec2 under = view.to_scene({300.0, 200.0});
    CanvasInput in = at({300.0, 200.0});
    in.wheel = 2.0;
    step(in);
    EXPECT_NEAR(view.pixels_per_unit, 2.5 * 1.15 * 1.15, 1e-12);
    expect_near(view.to_scene({300.0, 200.0}), under, 1e-9,
                "zoom keeps the point under the pointer");

    const double ppu = view.pixels_per_unit;
    const glm::dvec2 centre = view.center;
    in = at({300.0, 200.0});
    in.middle_pressed = in.middle_down = true;
    step(in);
    in.middle_pressed = false;
    in.mouse = {340.0, 230.0};
    step(in);
    in.middle_down = false;
    step(in);
    // The scene moves with the pointer: +40 px right shows what was 40 px to the left.
    expect_near(view.center, centre + glm::dvec2(-40.0, 30.0) / ppu, 1e-9, "pan");
    EXPECT_FALSE(doc.can_undo()) << "view changes are not document edits";
}

TEST_F(Tools, SpaceDragPansAndIsRemembered) {
    set_points(CurveKind::linear, {{0.0, 0.0}, {50.0, 10.0}});
    const glm::dvec2 centre = view.center;
    CanvasInput in = at({100.0, 100.0});
    in.space_down = true;
    in.left_pressed = in.left_down = true;
    step(in);
    in.left_pressed = false;
    in.mouse = {150.0, 100.0};
    step(in);
    EXPECT_TRUE(tools.space_panned());
    in.left_down = false;
    in.left_released = true;
    step(in);
    EXPECT_NE(view.center, centre);
    EXPECT_EQ(points().size(), 2u) << "no point was added";
}

TEST(DefaultHermiteTangents, AreCatmullRomLikeFiniteDifferences) {
    const std::vector<glm::dvec2> p{{1, 2}, {4, 6}, {9, 4}, {10, 10}};
    const auto t = default_hermite_tangents(p);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0], glm::dvec2(3, 4));
    EXPECT_EQ(t[1], glm::dvec2(4, 1));
    EXPECT_EQ(t[2], glm::dvec2(3, 2));
    EXPECT_EQ(t[3], glm::dvec2(1, 6));
    EXPECT_EQ(default_hermite_tangents({{5, 5}}), (std::vector<glm::dvec2>{{0, 0}}));
    EXPECT_TRUE(default_hermite_tangents({}).empty());
}

TEST(BezierRole, CyclesAnchorOutIn) {
    EXPECT_EQ(bezier_role(0), BezierRole::anchor);
    EXPECT_EQ(bezier_role(1), BezierRole::handle_out);
    EXPECT_EQ(bezier_role(2), BezierRole::handle_in);
    EXPECT_EQ(bezier_role(3), BezierRole::anchor);
}

// Handle types: three Hermite clicks give the auto curve, the V menu's choice is one undo step,
// Alt-drag breaks the pair.

TEST_F(Tools, ThreeHermiteClicksGiveTheAutoMiddleTangent) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::hermite});
    click({200.0, 300.0});
    click({400.0, 250.0});
    click({600.0, 320.0});
    const CurveSpec& c = doc.scene().curve;
    ASSERT_EQ(c.points.size(), 3u);
    EXPECT_EQ(c.tangents[1], 0.5 * (c.points[2] - c.points[0]));
    EXPECT_EQ(handle_type(c, 1), HandleType::automatic);
    // Dragging the last point keeps the middle auto tangent in step.
    drag({600.0, 320.0}, {650.0, 200.0}, /*shift=*/true);
    EXPECT_EQ(doc.scene().curve.tangents[1],
              0.5 * (doc.scene().curve.points[2] - doc.scene().curve.points[0]));
}

TEST_F(Tools, VMenuChoiceSetsTheSelectedPointsTypeInOneUndoStep) {
    set_points(CurveKind::bezier,
               {{10, 10}, {30, 40}, {60, 50}, {80, 20}, {100, -10}, {130, 0}, {150, 30}});
    EXPECT_TRUE(tools.set_selected_handle_type(doc, HandleType::vector).has_value());
    EXPECT_FALSE(doc.can_undo()) << "nothing selected: nothing changes";
    click(px({100.0, -10.0})); // the out handle of anchor 3 selects it
    ASSERT_EQ(tools.selected_point(), 4);
    const std::optional<StatusMessage> m =
        tools.set_selected_handle_type(doc, HandleType::mirrored);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->severity, Severity::info);
    EXPECT_NE(m->text.find("anchor 3"), std::string::npos) << m->text;
    const CurveSpec& c = doc.scene().curve;
    EXPECT_EQ(handle_type(c, 3), HandleType::mirrored);
    EXPECT_EQ(c.points[2], 2.0 * c.points[3] - c.points[4]) << "the in handle mirrored";
    EXPECT_EQ(doc.undo_label(), "Handle type: Mirrored");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene().curve.points[2], glm::dvec2(60.0, 50.0));
    EXPECT_TRUE(doc.scene().curve.handle_types.empty()) << "one step takes it all back";
    // Catmull-Rom points have no handles: a warning, no edit.
    set_points(CurveKind::catmull_rom, {{0, 0}, {50, 0}});
    tools.select(1);
    const auto w = tools.set_selected_handle_type(doc, HandleType::automatic);
    ASSERT_TRUE(w);
    EXPECT_EQ(w->severity, Severity::warning);
    EXPECT_FALSE(doc.can_undo());
}

TEST_F(Tools, AltDragOnABezierHandleBreaksTheMirroredPair) {
    set_points(CurveKind::bezier,
               {{10, 10}, {30, 40}, {60, 50}, {80, 20}, {100, -10}, {130, 0}, {150, 30}});
    (void)doc.apply("mirror", SetHandleTypes{{3, 3}, HandleType::mirrored});
    const glm::dvec2 in_before = points()[2];
    // A plain drag keeps the pair mirrored...
    drag(px(points()[4]), px({110.0, -20.0}));
    EXPECT_EQ(points()[2], 2.0 * points()[3] - points()[4]);
    EXPECT_NE(points()[2], in_before);
    // ...an Alt-drag makes the anchor free and moves the handle alone, as one undo step.
    const glm::dvec2 in_mirrored = points()[2];
    drag(px(points()[4]), px({120.0, 10.0}), false, /*alt=*/true);
    EXPECT_EQ(handle_type(doc.scene().curve, 3), HandleType::free);
    EXPECT_EQ(points()[2], in_mirrored) << "the other handle stays";
    expect_near(points()[4], {120.0, 10.0}, 0.5, "the dragged handle");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(handle_type(doc.scene().curve, 3), HandleType::mirrored);
}

TEST_F(Tools, AltDragFromAHermitePointSetsOnlyItsOutTangent) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::hermite});
    click({200.0, 300.0});
    click({400.0, 250.0});
    click({600.0, 320.0});
    const glm::dvec2 in_before = hermite_in_tangent(doc.scene().curve, 1);
    drag({400.0, 250.0}, {430.0, 180.0}, false, /*alt=*/true);
    const CurveSpec& c = doc.scene().curve;
    EXPECT_EQ(handle_type(c, 1), HandleType::free);
    EXPECT_EQ(hermite_in_tangent(c, 1), in_before) << "the in tangent stays: the pair is broken";
    EXPECT_NE(hermite_out_tangent(c, 1), in_before);
    EXPECT_LT(Curve(c).joint_continuity_at(0), Continuity::C1);
}

TEST_F(Tools, TheInHandleOfAFreeHermitePointSetsOnlyItsInTangent) {
    (void)doc.apply("kind", SetCurveKind{CurveKind::hermite});
    click({200.0, 300.0});
    click({400.0, 250.0});
    click({600.0, 320.0});
    const CurveSpec& c = doc.scene().curve;
    EXPECT_FALSE(hermite_in_handle_shown(c, 1)) << "an auto point shows one arrow";
    (void)doc.apply("free", SetHandleTypes{{1, 1}, HandleType::free});
    ASSERT_TRUE(hermite_in_handle_shown(c, 1));
    const glm::dvec2 p1 = c.points[1];
    const glm::dvec2 out_before = hermite_out_tangent(c, 1);
    const glm::dvec2 handle = p1 - hermite_in_tangent(c, 1) / 3.0; // the in handle's place
    const CanvasHit hit = tools.hit_test(doc.scene(), view, px(handle), 1.0, nullptr);
    ASSERT_EQ(hit.kind, CanvasHit::Kind::tangent_handle);
    EXPECT_EQ(hit.index, 1);
    EXPECT_EQ(hit.side, TangentSide::in);
    const glm::dvec2 to = handle + glm::dvec2(-30.0, 40.0);
    const glm::dvec2 in_before = hermite_in_tangent(c, 1);
    const CanvasTools::Result r = drag(px(handle), px(to));
    EXPECT_EQ(doc.undo_label(), "Set in tangent of point 1");
    ASSERT_TRUE(r.message);
    EXPECT_EQ(r.message->text.rfind("Set the in tangent of point 1: (", 0), 0u) << r.message->text;
    EXPECT_EQ(hermite_out_tangent(c, 1), out_before) << "free: the out tangent stays";
    expect_near(hermite_in_tangent(c, 1), 3.0 * (p1 - to), 1.5, "the in tangent points at P");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(hermite_in_tangent(c, 1), in_before) << "one drag, one undo step";
    ASSERT_TRUE(doc.redo());
    // Aligned: the out tangent turns with the in one and keeps its length ratio to it.
    (void)doc.apply("aligned", SetHandleTypes{{1, 1}, HandleType::aligned});
    const double ratio =
        glm::length(hermite_out_tangent(c, 1)) / glm::length(hermite_in_tangent(c, 1));
    const glm::dvec2 handle2 = p1 - hermite_in_tangent(c, 1) / 3.0;
    drag(px(handle2), px(handle2 + glm::dvec2(20.0, 25.0)));
    const glm::dvec2 in = hermite_in_tangent(c, 1), out = hermite_out_tangent(c, 1);
    EXPECT_NEAR(glm::length(out) / glm::length(in), ratio, 1e-12 * ratio);
    EXPECT_NEAR(in.x * out.y - in.y * out.x, 0.0, 1e-9 * glm::length(in) * glm::length(out));
    EXPECT_GT(glm::dot(in, out), 0.0) << "the same direction: G1 at the point";
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(handle_type(c, 1), HandleType::free);
}

} // namespace
} // namespace mp
