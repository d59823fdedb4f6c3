// Curve editing maths (core/curve_edit.hpp): shape-keeping inserts for every kind, deletes that
// keep Bezier roles, the drag handle rules, the pen, and the in/out tangents in the scene file.
#include "core/curve_edit.hpp"
#include "core/format_number.hpp"
#include "core/scene_json.hpp"

#include "curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace mp {
namespace {

double scale_of(const CurveSpec& spec) {
    double s = 1.0;
    for (const glm::dvec2& p : spec.points)
        s = std::max({s, std::abs(p.x), std::abs(p.y)});
    return s;
}

// Every point of old segment `seg` at parameter v lies on the new curve at the parameter the
// split maps it to: left half v / u on segment `left`, right half (v - u) / (1 - u) on the next.
void expect_same_shape(const CurveSpec& before, const CurveSpec& after, int seg, int left,
                       double u) {
    const Curve old_curve(before), new_curve(after);
    ASSERT_EQ(new_curve.segment_count(), old_curve.segment_count() + 1);
    const double tol = 1e-12 * scale_of(before);
    for (int k = 0; k <= 20; ++k) {
        const double v = k / 20.0;
        const glm::dvec2 expected = old_curve.position(CurveParam{seg, v});
        const glm::dvec2 got = v <= u ? new_curve.position(CurveParam{left, v / u})
                                      : new_curve.position(CurveParam{left + 1, (v - u) / (1 - u)});
        EXPECT_NEAR(got.x, expected.x, tol) << "v = " << v << ", u = " << u;
        EXPECT_NEAR(got.y, expected.y, tol) << "v = " << v << ", u = " << u;
    }
    // The other segments are untouched.
    for (int i = 0; i < old_curve.segment_count(); ++i) {
        if (i == seg) continue;
        const int j = i < seg ? i : i + 1;
        EXPECT_EQ(new_curve.segment(j).position(0.37), old_curve.segment(i).position(0.37))
            << "segment " << i;
    }
}

TEST(CurveEdit, HermiteInsertKeepsTheShapeExactly) {
    for (double u : {0.2, 0.5, 0.83}) {
        const CurveSpec before = test::random_walk(CurveKind::hermite, 5, 11);
        CurveSpec after = before;
        const int index = insert_at(after, {2, u});
        EXPECT_EQ(index, 3);
        ASSERT_EQ(after.points.size(), before.points.size() + 1);
        ASSERT_EQ(after.tangents.size(), after.points.size());
        ASSERT_EQ(after.tangents_in.size(), after.points.size());
        expect_same_shape(before, after, 2, 2, u);
        // The split's tangents: same direction either side of the new point, lengths u : 1 - u.
        const glm::dvec2 in = after.tangents_in[3], out = after.tangents[3];
        EXPECT_NEAR(glm::length(in) * (1 - u), glm::length(out) * u, 1e-9 * glm::length(in));
        const Curve c(after);
        EXPECT_GE(c.joint_continuity_at(2), Continuity::G1);
        if (u != 0.5) {
            EXPECT_EQ(c.joint_continuity_at(2), Continuity::G1) << "lengths differ: not C1";
        }
        EXPECT_TRUE(validate(Scene{after, {}}).is_ok());
    }
}

TEST(CurveEdit, TwoHermiteInsertsInARowStillKeepTheShape) {
    const CurveSpec original = test::random_walk(CurveKind::hermite, 3, 5);
    CurveSpec once = original;
    insert_at(once, {1, 0.3});
    CurveSpec twice = once;
    insert_at(twice, {2, 0.6}); // the right half of the first split
    expect_same_shape(once, twice, 2, 2, 0.6);
}

TEST(CurveEdit, BezierSplitKeepsTheShape) {
    const CurveSpec before = test::random_walk(CurveKind::bezier, 3, 7);
    CurveSpec after = before;
    const int anchor = insert_at(after, {1, 0.35});
    EXPECT_EQ(anchor, 6);
    EXPECT_EQ(bezier_role(anchor), BezierRole::anchor);
    ASSERT_EQ(after.points.size(), before.points.size() + 3);
    expect_same_shape(before, after, 1, 1, 0.35);
    EXPECT_EQ(after.tangents.size(), after.points.size()) << "kept tangents stay in step";
}

TEST(CurveEdit, LinearInsertKeepsTheShape) {
    const CurveSpec before = test::random_walk(CurveKind::linear, 4, 3);
    CurveSpec after = before;
    EXPECT_EQ(insert_at(after, {0, 0.25}), 1);
    expect_same_shape(before, after, 0, 0, 0.25);
}

TEST(CurveEdit, CatmullRomInsertLandsOnTheCurve) {
    const CurveSpec before = test::random_walk(CurveKind::catmull_rom, 4, 3);
    CurveSpec after = before;
    const int i = insert_at(after, {2, 0.4});
    EXPECT_EQ(after.points[static_cast<std::size_t>(i)],
              Curve(before).position(CurveParam{2, 0.4}));
}

TEST(CurveEdit, OldFilesWithoutInTangentsMeanWhatTheyMeant) {
    CurveSpec shared = test::random_walk(CurveKind::hermite, 4, 2);
    CurveSpec explicit_in = shared;
    explicit_in.tangents_in = shared.tangents;
    const Curve a(shared), b(explicit_in);
    for (int i = 0; i < a.segment_count(); ++i)
        EXPECT_EQ(a.segment(i).position(0.3), b.segment(i).position(0.3));
    for (Continuity c : a.joint_continuity())
        EXPECT_GE(c, Continuity::C1) << "shared tangents: every joint C1";
}

TEST(CurveEdit, SceneFileStoresInTangentsOnlyWhenThereAreSome) {
    Scene scene;
    scene.curve = test::random_walk(CurveKind::hermite, 3, 9);
    const std::string plain = scene_to_json(scene);
    EXPECT_EQ(plain.find("tangents_in"), std::string::npos);
    insert_at(scene.curve, {1, 0.25});
    const std::string text = scene_to_json(scene);
    EXPECT_NE(text.find("\"tangents_in\""), std::string::npos);
    Expected<Scene> back = parse_scene(text, "split.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(back->curve, scene.curve) << "round trip, bitwise";

    // A wrong count names the field.
    Scene bad = scene;
    bad.curve.tangents_in.pop_back();
    Expected<Scene> refused = parse_scene(scene_to_json(bad), "bad.json");
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().field, "/curve/tangents_in");
}

TEST(CurveEdit, BezierDeleteTakesAnAnchorWithItsHandles) {
    CurveSpec spec = test::random_walk(CurveKind::bezier, 3, 1); // 10 points, anchors 0 3 6 9
    EXPECT_EQ(deletion_range(spec, 0), (PointRange{0, 2}));
    EXPECT_EQ(deletion_range(spec, 3), (PointRange{2, 4}));
    EXPECT_EQ(deletion_range(spec, 9), (PointRange{9, 9})) << "the last point goes alone";
    EXPECT_EQ(deletion_range(spec, 4), std::nullopt) << "a handle alone is refused";
    const std::vector<glm::dvec2> old = spec.points;
    erase_points(spec, *deletion_range(spec, 3));
    ASSERT_EQ(spec.points.size(), 7u);
    EXPECT_EQ(spec.tangents.size(), 7u);
    // Anchors 0, 6, 9 become 0, 3, 6 with their own handles.
    EXPECT_EQ(spec.points[1], old[1]);
    EXPECT_EQ(spec.points[2], old[5]);
    EXPECT_EQ(spec.points[3], old[6]);
    EXPECT_EQ(spec.points[6], old[9]);
    CurveSpec last = test::random_walk(CurveKind::bezier, 3, 1);
    last.points.pop_back(); // 9 points: the last anchor is 6, 7 and 8 are pending handles
    last.tangents.pop_back();
    EXPECT_EQ(deletion_range(last, 6), (PointRange{4, 6}))
        << "the last anchor takes the out handle before it";
}

TEST(CurveEdit, DeleteKeepsInTangentsInStep) {
    CurveSpec spec = test::random_walk(CurveKind::hermite, 4, 4);
    insert_at(spec, {1, 0.4});
    erase_points(spec, {0, 0});
    EXPECT_EQ(spec.points.size(), spec.tangents.size());
    EXPECT_EQ(spec.points.size(), spec.tangents_in.size());
    EXPECT_TRUE(validate(Scene{spec, {}}).is_ok());
}

TEST(CurveEdit, AnchorDragCarriesItsHandles) {
    const CurveSpec spec = test::random_walk(CurveKind::bezier, 2, 3);
    const DragBase base = drag_base(spec, 3);
    const glm::dvec2 delta{12.5, -4.0};
    const PointsWrite w = drag_point(spec, base, spec.points[3] + delta, false);
    ASSERT_EQ(w.first, 2);
    ASSERT_EQ(w.positions.size(), 3u);
    EXPECT_EQ(w.positions[0], spec.points[2] + delta);
    EXPECT_EQ(w.positions[1], spec.points[3] + delta);
    EXPECT_EQ(w.positions[2], spec.points[4] + delta);
    const PointsWrite alone = drag_point(spec, base, spec.points[3] + delta, true);
    EXPECT_EQ(alone.first, 3);
    EXPECT_EQ(alone.positions.size(), 1u);
}

TEST(CurveEdit, MirroredHandleKeepsItsPartnerMirrored) {
    CurveSpec spec = test::random_walk(CurveKind::bezier, 2, 3);
    spec.points[4] = 2.0 * spec.points[3] - spec.points[2]; // mirror joint 3
    const DragBase base = drag_base(spec, 2);
    EXPECT_TRUE(base.mirrored);
    const glm::dvec2 target{400.25, 120.5};
    const PointsWrite w = drag_point(spec, base, target, false);
    ASSERT_EQ(w.first, 2);
    ASSERT_EQ(w.positions.size(), 3u);
    EXPECT_EQ(w.positions[0], target);
    EXPECT_EQ(w.positions[1], spec.points[3]);
    EXPECT_EQ(w.positions[2], 2.0 * spec.points[3] - target);
    // Not mirrored: the handle moves alone.
    CurveSpec broken = test::random_walk(CurveKind::bezier, 2, 3);
    EXPECT_FALSE(drag_base(broken, 2).mirrored);
    EXPECT_EQ(drag_point(broken, drag_base(broken, 2), target, false).positions.size(), 1u);
}

TEST(CurveEdit, TangentDragKeepsTheInToOutRatio) {
    CurveSpec spec = test::random_walk(CurveKind::hermite, 3, 8);
    insert_at(spec, {1, 0.25});
    const double ratio = glm::length(spec.tangents_in[2]) / glm::length(spec.tangents[2]);
    set_hermite_tangent(spec, 2, {30.0, 40.0});
    EXPECT_EQ(spec.tangents[2], glm::dvec2(30.0, 40.0));
    EXPECT_NEAR(glm::length(spec.tangents_in[2]), 50.0 * ratio, 1e-12 * 50.0);
    EXPECT_GE(Curve(spec).joint_continuity_at(1), Continuity::G1);
    CurveSpec shared = test::random_walk(CurveKind::hermite, 3, 8);
    set_hermite_tangent(shared, 1, {1.0, 2.0});
    EXPECT_TRUE(shared.tangents_in.empty()) << "shared tangents stay shared";
}

TEST(CurveEdit, PenPlacesSmoothAnchors) {
    const glm::dvec2 a{300.0, 210.0}, h{340.0, 250.0};
    EXPECT_EQ(bezier_pen_tail(0, {}, a, h), (std::vector<glm::dvec2>{a, h}));
    // After an anchor and its out handle (2 points): in handle mirrored, the anchor, its handle.
    const std::vector<glm::dvec2> base{{100.0, 100.0}, {150.0, 160.0}};
    const auto tail = bezier_pen_tail(2, base.back(), a, h);
    ASSERT_EQ(tail.size(), 4u);
    EXPECT_EQ(tail[0], base[1]);
    EXPECT_EQ(tail[1], 2.0 * a - h);
    // After a lone anchor: an out handle a third of the way.
    const auto from_anchor = bezier_pen_tail(1, {90.0, 30.0}, a, h);
    ASSERT_EQ(from_anchor.size(), 5u);
    EXPECT_EQ(from_anchor[1], glm::dvec2(90.0, 30.0) + (a - glm::dvec2(90.0, 30.0)) / 3.0);
    // The joint a pen anchor makes is C1.
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = base;
    spec.points.pop_back();
    spec.points.insert(spec.points.end(), tail.begin(), tail.end());
    spec.points.push_back({420.0, 200.0});
    spec.points.push_back({450.0, 120.0});
    ASSERT_EQ(segment_count(spec), 2);
    EXPECT_GE(Curve(spec).joint_continuity_at(0), Continuity::C1);
}

TEST(CurveEdit, HermiteAppendPointsAwayFromItsNeighbour) {
    CurveSpec spec;
    spec.kind = CurveKind::hermite;
    append_point(spec, {10.0, 20.0});
    EXPECT_EQ(spec.tangents, (std::vector<glm::dvec2>{{0.0, 0.0}}));
    append_point(spec, {40.0, 60.0});
    EXPECT_EQ(spec.tangents, (std::vector<glm::dvec2>{{30.0, 40.0}, {30.0, 40.0}}));
    CurveSpec linear;
    linear.kind = CurveKind::linear;
    append_point(linear, {1.0, 2.0});
    EXPECT_TRUE(linear.tangents.empty()) << "a curve that never had tangents gets none";
}

TEST(CurveEdit, DefaultTangentsAreFiniteDifferences) {
    const std::vector<glm::dvec2> p{{0, 0}, {10, 0}, {10, 10}};
    const auto t = default_hermite_tangents(p);
    EXPECT_EQ(t[0], glm::dvec2(10, 0));
    EXPECT_EQ(t[1], glm::dvec2(5, 5));
    EXPECT_EQ(t[2], glm::dvec2(0, 10));
}

TEST(FormatReadable, FixedSignificantDigits) {
    EXPECT_EQ(format_readable(23.5213), "23.52");
    EXPECT_EQ(format_readable(4.0), "4");
    EXPECT_EQ(format_readable(-0.000123456), "-0.0001235");
    EXPECT_EQ(format_readable(1234567.0), "1234567");
    EXPECT_EQ(format_readable(0.1 + 0.2), "0.3");
    EXPECT_EQ(format_readable(9.99996), "10");
    EXPECT_EQ(format_readable(2.5e-7), "2.5e-07");
    EXPECT_EQ(format_readable(1.23456e12), "1.235e+12");
    EXPECT_EQ(format_readable(-1e-20, 3), "-1e-20");
    EXPECT_EQ(format_readable(0.0), "0");
    EXPECT_EQ(format_readable(-0.0), "0");
    EXPECT_EQ(format_readable(3.14159265, 2), "3.1");
    EXPECT_EQ(format_readable(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(format_readable(std::nan("")), "nan");
    // Never longer than a read-out should be, whatever the double.
    for (double x : {0.1 + 0.2, 1.0 / 3.0, -269.5999755859375, 123456.789, 1e-5 / 3.0})
        EXPECT_LE(format_readable(x).size(), 12u) << format_readable(x);
}

} // namespace
} // namespace mp
