// Handle types (core/handle_type_rules.hpp): auto gives C1 and the smooth (uniform Catmull-Rom)
// curve and follows its neighbours, vector points at the neighbour, mirrored keeps equal lengths,
// aligned keeps the sides collinear, free leaves the other side alone; old files infer types that
// keep their shape; the scene file stores the types only when they are not the inferred ones.
#include "core/curve_edit.hpp"
#include "core/handle_type_rules.hpp"
#include "core/scene_json.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace mp {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) {
    return a.x * b.y - a.y * b.x;
}

void expect_near(glm::dvec2 got, glm::dvec2 want, double tol, const char* what) {
    EXPECT_NEAR(got.x, want.x, tol) << what;
    EXPECT_NEAR(got.y, want.y, tol) << what;
}

// Three clicks, as the editor's Hermite tool makes them (asymmetric, away from the origin).
CurveSpec clicked_hermite(std::vector<glm::dvec2> at) {
    CurveSpec spec;
    spec.kind = CurveKind::hermite;
    for (glm::dvec2 p : at)
        append_point(spec, p);
    return spec;
}

const std::vector<glm::dvec2> three{{120.0, 80.0}, {260.0, 310.0}, {470.0, 150.0}};

TEST(HandleType, NamesRoundTrip) {
    for (HandleType t : all_handle_types)
        EXPECT_EQ(handle_type_from_string(to_string(t)), t);
    EXPECT_EQ(to_string(HandleType::automatic), "auto");
    EXPECT_FALSE(handle_type_from_string("smooth"));
}

TEST(HandleType, ThreeHermiteClicksGiveTheAutoCurve) {
    const CurveSpec spec = clicked_hermite(three);
    ASSERT_EQ(spec.handle_types.size(), 3u);
    for (HandleType t : spec.handle_types)
        EXPECT_EQ(t, HandleType::automatic);
    // The middle tangent is (P2 - P0) / 2, the ends the chords: not the old straight first
    // segment (P0 and P1 both P1 - P0) and overshoot at the middle.
    EXPECT_EQ(spec.tangents[1], 0.5 * (three[2] - three[0]));
    EXPECT_EQ(spec.tangents[0], three[1] - three[0]);
    EXPECT_EQ(spec.tangents[2], three[2] - three[1]);
    const Curve curve(spec);
    EXPECT_GE(curve.joint_continuity_at(0), Continuity::C1);
    // The first segment is not straight: its midpoint is off the chord.
    const glm::dvec2 mid = curve.position(CurveParam{0, 0.5});
    const glm::dvec2 chord = three[1] - three[0];
    EXPECT_GT(std::abs(cross(mid - three[0], chord)) / glm::length(chord), 5.0);
}

TEST(HandleType, AutoHermiteIsTheUniformCatmullRomSpline) {
    const std::vector<glm::dvec2> pts{{120, 80}, {260, 310}, {470, 150}, {520, 400}, {700, 330}};
    CurveSpec hermite = clicked_hermite(pts);
    CurveSpec cr;
    cr.kind = CurveKind::catmull_rom;
    cr.alpha = 0.0;
    cr.points = pts;
    const Curve a(hermite), b(cr);
    ASSERT_EQ(a.segment_count(), b.segment_count());
    for (int s = 0; s < a.segment_count(); ++s)
        for (int k = 0; k <= 8; ++k) {
            const CurveParam p{s, k / 8.0};
            expect_near(a.position(p), b.position(p), 1e-9, "same curve");
        }
}

TEST(HandleType, AutoFollowsWhenANeighbourMoves) {
    CurveSpec spec = clicked_hermite(three);
    const glm::dvec2 moved{500.0, 40.0};
    const PointRange written = move_points(spec, 2, {moved});
    EXPECT_EQ(spec.tangents[1], 0.5 * (moved - three[0]));
    EXPECT_EQ(spec.tangents[2], moved - three[1]);
    EXPECT_EQ(written, (PointRange{1, 2}));
    // A point of another type keeps its tangent.
    spec.handle_types[1] = HandleType::free;
    const glm::dvec2 before = spec.tangents[1];
    (void)move_points(spec, 0, {{90.0, 60.0}});
    EXPECT_EQ(spec.tangents[1], before);
}

TEST(HandleType, HermiteVectorPointsAtTheNeighbours) {
    CurveSpec spec = clicked_hermite(three);
    (void)set_handle_type(spec, {0, 2}, HandleType::vector);
    ASSERT_EQ(spec.tangents_in.size(), 3u);
    EXPECT_EQ(spec.tangents[1], three[2] - three[1]);
    EXPECT_EQ(spec.tangents_in[1], three[1] - three[0]);
    // Both ends of every segment point along it: the segments are the straight chords.
    const Curve curve(spec);
    expect_near(curve.position(CurveParam{0, 0.5}), 0.5 * (three[0] + three[1]), 1e-12, "chord");
    expect_near(curve.position(CurveParam{1, 0.25}), 0.75 * three[1] + 0.25 * three[2], 1e-12,
                "chord");
    EXPECT_EQ(curve.joint_continuity_at(0), Continuity::C0) << "a corner at the middle point";
    // And it follows a move.
    (void)move_points(spec, 2, {{480.0, 300.0}});
    EXPECT_EQ(spec.tangents[1], glm::dvec2(480.0, 300.0) - three[1]);
}

TEST(HandleType, DraggingAComputedTangentStopsComputingIt) {
    CurveSpec spec = clicked_hermite(three);
    set_hermite_tangent(spec, 1, {200.0, 10.0});
    EXPECT_EQ(spec.handle_types[1], HandleType::aligned) << "auto -> aligned, as in Blender";
    (void)set_handle_type(spec, {1, 1}, HandleType::vector);
    const glm::dvec2 in = spec.tangents_in[1];
    set_hermite_tangent(spec, 1, {50.0, -90.0});
    EXPECT_EQ(spec.handle_types[1], HandleType::free) << "vector -> free";
    EXPECT_EQ(spec.tangents_in[1], in) << "free: the in tangent stays";
    EXPECT_EQ(spec.tangents[1], glm::dvec2(50.0, -90.0));
}

TEST(HandleType, HermiteMirroredAndAligned) {
    CurveSpec spec = clicked_hermite(three);
    (void)set_handle_type(spec, {1, 1}, HandleType::vector); // in and out differ now
    (void)set_handle_type(spec, {1, 1}, HandleType::aligned);
    EXPECT_NEAR(cross(spec.tangents_in[1], spec.tangents[1]), 0.0, 1e-9);
    EXPECT_GT(glm::dot(spec.tangents_in[1], spec.tangents[1]), 0.0);
    EXPECT_NEAR(glm::length(spec.tangents_in[1]), glm::length(three[1] - three[0]), 1e-12)
        << "aligned keeps the in tangent's length";
    EXPECT_EQ(Curve(spec).joint_continuity_at(0), Continuity::G1);
    set_hermite_tangent(spec, 1, {100.0, 0.0});
    EXPECT_NEAR(spec.tangents_in[1].y, 0.0, 1e-12) << "aligned: the in side turns along";
    (void)set_handle_type(spec, {1, 1}, HandleType::mirrored);
    EXPECT_EQ(spec.tangents_in[1], spec.tangents[1]);
    set_hermite_tangent(spec, 1, {30.0, 70.0});
    EXPECT_EQ(spec.tangents_in[1], glm::dvec2(30.0, 70.0)) << "mirrored: equal";
    EXPECT_GE(Curve(spec).joint_continuity_at(0), Continuity::C1);
}

// A Bezier curve of two segments: anchors 0, 3, 6.
CurveSpec two_segment_bezier() {
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{100, 100}, {150, 220}, {230, 260}, {300, 200},
                   {380, 120}, {450, 140}, {520, 260}};
    return spec;
}

TEST(HandleType, BezierAutoIsC1AndTheSmoothCurve) {
    CurveSpec spec = two_segment_bezier();
    (void)set_handle_type(spec, {0, 6}, HandleType::automatic);
    const Curve curve(spec);
    EXPECT_GE(curve.joint_continuity_at(0), Continuity::C1);
    // The same curve as the uniform Catmull-Rom spline through the anchors.
    CurveSpec cr;
    cr.kind = CurveKind::catmull_rom;
    cr.alpha = 0.0;
    cr.points = {spec.points[0], spec.points[3], spec.points[6]};
    const Curve reference(cr);
    for (int s = 0; s < 2; ++s)
        for (int k = 0; k <= 8; ++k)
            expect_near(curve.position(CurveParam{s, k / 8.0}),
                        reference.position(CurveParam{s, k / 8.0}), 1e-9, "catmull-rom");
    // The middle anchor's handles follow when the last anchor moves (and they sit at a third
    // of the auto tangent either side).
    const PointRange w = move_points(spec, 6, {{600.0, 400.0}});
    const glm::dvec2 t = 0.5 * (glm::dvec2(600.0, 400.0) - spec.points[0]);
    expect_near(spec.points[4], spec.points[3] + t / 3.0, 1e-12, "out handle");
    expect_near(spec.points[2], spec.points[3] - t / 3.0, 1e-12, "in handle");
    EXPECT_EQ(w.first, 2);
    EXPECT_EQ(w.last, 6);
}

TEST(HandleType, BezierVectorHandlesPointAtTheNeighbours) {
    CurveSpec spec = two_segment_bezier();
    (void)set_handle_type(spec, {3, 3}, HandleType::vector);
    const glm::dvec2 a = spec.points[3];
    expect_near(spec.points[4], a + (spec.points[6] - a) / 3.0, 1e-12, "out at the next anchor");
    expect_near(spec.points[2], a + (spec.points[0] - a) / 3.0, 1e-12, "in at the previous");
    EXPECT_NEAR(cross(spec.points[4] - a, spec.points[6] - a), 0.0, 1e-9);
}

TEST(HandleType, BezierMirroredAndAlignedDrags) {
    CurveSpec spec = two_segment_bezier();
    (void)set_handle_type(spec, {3, 3}, HandleType::mirrored);
    const glm::dvec2 a = spec.points[3];
    EXPECT_EQ(spec.points[2], 2.0 * a - spec.points[4]) << "mirror image";
    PointsWrite w = drag_point(spec, drag_base(spec, 4), {420.0, 90.0}, false);
    (void)move_points(spec, w.first, w.positions);
    EXPECT_EQ(spec.points[4], glm::dvec2(420.0, 90.0));
    EXPECT_DOUBLE_EQ(glm::length(spec.points[2] - a), glm::length(spec.points[4] - a));
    EXPECT_GE(Curve(spec).joint_continuity_at(0), Continuity::C1);

    (void)set_handle_type(spec, {3, 3}, HandleType::aligned);
    const double in_length = glm::length(spec.points[2] - a);
    w = drag_point(spec, drag_base(spec, 4), {300.0, 320.0}, false);
    (void)move_points(spec, w.first, w.positions);
    EXPECT_NEAR(cross(spec.points[2] - a, spec.points[4] - a), 0.0, 1e-9 * in_length * 120.0);
    EXPECT_LT(glm::dot(spec.points[2] - a, spec.points[4] - a), 0.0) << "opposite sides";
    EXPECT_NEAR(glm::length(spec.points[2] - a), in_length, 1e-9) << "its own length";
    EXPECT_EQ(Curve(spec).joint_continuity_at(0), Continuity::G1);

    (void)set_handle_type(spec, {3, 3}, HandleType::free);
    const glm::dvec2 in = spec.points[2];
    w = drag_point(spec, drag_base(spec, 4), {380.0, 300.0}, false);
    (void)move_points(spec, w.first, w.positions);
    EXPECT_EQ(spec.points[2], in) << "free: the other handle stays";
}

TEST(HandleType, DraggingAnAutoBezierHandleMakesItAligned) {
    CurveSpec spec = two_segment_bezier();
    (void)set_handle_type(spec, {3, 3}, HandleType::automatic);
    const PointsWrite w = drag_point(spec, drag_base(spec, 4), {400.0, 60.0}, false);
    (void)move_points(spec, w.first, w.positions);
    EXPECT_EQ(spec.handle_types[3], HandleType::aligned);
    EXPECT_EQ(spec.points[4], glm::dvec2(400.0, 60.0)) << "the handle stays where it was put";
    // Moving the anchor itself keeps it auto.
    (void)set_handle_type(spec, {3, 3}, HandleType::automatic);
    const PointsWrite m = drag_point(spec, drag_base(spec, 3), {310.0, 230.0}, false);
    (void)move_points(spec, m.first, m.positions);
    EXPECT_EQ(spec.handle_types[3], HandleType::automatic);
}

TEST(HandleType, OldFilesInferTypesThatKeepTheirShape) {
    CurveSpec bezier = two_segment_bezier();
    EXPECT_EQ(handle_type(bezier, 3), HandleType::free);
    bezier.points[2] = 2.0 * bezier.points[3] - bezier.points[4];
    EXPECT_EQ(handle_type(bezier, 3), HandleType::mirrored);
    EXPECT_EQ(handle_type(bezier, 2), HandleType::mirrored) << "a handle reads its anchor's";
    bezier.points[2] = bezier.points[3] - 0.5 * (bezier.points[4] - bezier.points[3]);
    EXPECT_EQ(handle_type(bezier, 3), HandleType::aligned);
    EXPECT_EQ(handle_type(bezier, 0), HandleType::free) << "an end anchor has one handle";

    // An old Hermite file: explicit tangents, no types. Its points are mirrored (in = out); moving
    // one changes no tangent, so every other segment keeps its exact shape.
    CurveSpec hermite;
    hermite.kind = CurveKind::hermite;
    hermite.points = three;
    hermite.tangents = {{300, 0}, {0, 250}, {90, -40}};
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(handle_type(hermite, i), HandleType::mirrored);
    const CurveSpec before = hermite;
    (void)move_points(hermite, 2, {{500.0, 100.0}});
    EXPECT_EQ(hermite.tangents, before.tangents);
    // Appending to it keeps the old points' tangents; only the new point is auto.
    append_point(hermite, {640.0, 220.0});
    EXPECT_EQ(hermite.tangents[2], before.tangents[2]);
    EXPECT_EQ(hermite.handle_types,
              (std::vector<HandleType>{HandleType::mirrored, HandleType::mirrored,
                                       HandleType::mirrored, HandleType::automatic}));
}

TEST(HandleType, InsertKeepsTheShapeOfAutoCurves) {
    CurveSpec spec = clicked_hermite(three);
    const Curve before(spec);
    const glm::dvec2 at = before.position(CurveParam{0, 0.4});
    insert_at(spec, CurveParam{0, 0.4});
    EXPECT_EQ(spec.handle_types,
              (std::vector<HandleType>{HandleType::aligned, HandleType::aligned,
                                       HandleType::aligned, HandleType::automatic}));
    expect_near(spec.points[1], at, 1e-12, "the split point");
    expect_near(Curve(spec).position(CurveParam{2, 0.5}), before.position(CurveParam{1, 0.5}), 1e-9,
                "the untouched segment");
}

TEST(HandleType, SceneFileStoresTypesOnlyWhenChosen) {
    Scene scene;
    scene.curve = clicked_hermite(three);
    const std::string text = scene_to_json(scene);
    EXPECT_NE(text.find("\"handle_types\": [\"auto\", \"auto\", \"auto\"]"), std::string::npos)
        << text;
    Expected<Scene> back = parse_scene(text, "auto.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(back->curve, scene.curve);

    // An old file (no handle_types) reads with the inferred types and writes the same bytes.
    Scene old;
    old.curve.kind = CurveKind::hermite;
    old.curve.points = three;
    old.curve.tangents = {{300, 0}, {0, 250}, {90, -40}};
    const std::string old_text = scene_to_json(old);
    EXPECT_EQ(old_text.find("handle_types"), std::string::npos);
    Expected<Scene> old_back = parse_scene(old_text, "old.json");
    ASSERT_TRUE(old_back);
    EXPECT_TRUE(old_back->curve.handle_types.empty());
    EXPECT_EQ(scene_to_json(*old_back), old_text);
    // Stored types that equal the inferred ones are not written either, and such a list in a
    // file reads as none (so a read scene writes back exactly).
    store_handle_types(old.curve);
    EXPECT_EQ(scene_to_json(old), old_text);
    const std::size_t end_of_tangents = old_text.find("\"alpha\"");
    const std::string listed =
        old_text.substr(0, end_of_tangents) +
        "\"handle_types\": [\"mirrored\", \"mirrored\", \"mirrored\"],\n    " +
        old_text.substr(end_of_tangents);
    Expected<Scene> listed_back = parse_scene(listed, "listed.json");
    ASSERT_TRUE(listed_back) << listed_back.error().describe();
    EXPECT_TRUE(listed_back->curve.handle_types.empty());
    EXPECT_EQ(scene_to_json(*listed_back), old_text);
}

TEST(HandleType, SceneFileRefusesBadTypes) {
    Scene scene;
    scene.curve = clicked_hermite(three);
    std::string text = scene_to_json(scene);
    const std::string bad = text.substr(0, text.find("\"auto\", \"auto\"")) +
                            "\"auto\", \"smooth\"" +
                            text.substr(text.find("\"auto\", \"auto\"") + 14);
    Expected<Scene> r = parse_scene(bad, "bad.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().field, "/curve/handle_types/1");
    EXPECT_NE(r.error().message.find("smooth"), std::string::npos);

    const std::string short_list = text.substr(0, text.find("\"auto\", \"auto\", \"auto\"")) +
                                   "\"auto\", \"auto\"" +
                                   text.substr(text.find("\"auto\", \"auto\", \"auto\"") + 22);
    Expected<Scene> r2 = parse_scene(short_list, "short.json");
    ASSERT_FALSE(r2);
    EXPECT_EQ(r2.error().field, "/curve/handle_types");
    EXPECT_NE(r2.error().message.find("3 points but 2"), std::string::npos) << r2.error().message;
}

} // namespace
} // namespace mp
