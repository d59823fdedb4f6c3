// Handle-type edits through the Document and the derived data: a drag next to auto points
// rebuilds only the segments it touches (the auto neighbours included), bit for bit like a full
// build, and a type choice is one undo step.
#include "ui/document.hpp"
#include "ui/editor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace mp {
namespace {

bool same_bits(glm::dvec2 a, glm::dvec2 b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

Scene auto_scene(CurveKind kind) {
    Scene s;
    s.curve.kind = kind;
    const int n = kind == CurveKind::bezier ? 13 : 9;
    for (int i = 0; i < n; ++i)
        s.curve.points.push_back({110.0 + 47.0 * i, 200.0 + 60.0 * std::sin(0.9 * i)});
    if (kind == CurveKind::hermite) s.curve.tangents.assign(s.curve.points.size(), {});
    (void)set_handle_type(s.curve, {0, n - 1}, HandleType::automatic);
    return s;
}

void expect_same_segments(const DerivedData& a, const DerivedData& b) {
    ASSERT_TRUE(a.motion() && b.motion());
    ASSERT_EQ(a.motion()->curve().segment_count(), b.motion()->curve().segment_count());
    for (int i = 0; i < b.motion()->curve().segment_count(); ++i) {
        const CubicSegment& x = a.motion()->curve().segment(i);
        const CubicSegment& y = b.motion()->curve().segment(i);
        EXPECT_TRUE(same_bits(x.a, y.a) && same_bits(x.b, y.b) && same_bits(x.c, y.c) &&
                    same_bits(x.d, y.d))
            << "segment " << i;
    }
    EXPECT_EQ(a.joints(), b.joints());
    EXPECT_EQ(a.continuity_summary(), b.continuity_summary());
}

TEST(HandleEdits, DragBesideAutoPointsRebuildsLikeAFullBuild) {
    for (CurveKind kind : {CurveKind::hermite, CurveKind::bezier}) {
        SCOPED_TRACE(std::string(to_string(kind)));
        Document doc(auto_scene(kind), {});
        DerivedData derived;
        ASSERT_TRUE(derived.rebuild(doc.scene(), doc.take_change()));
        const int moved = kind == CurveKind::bezier ? 6 : 4;
        const glm::dvec2 before = doc.scene().curve.points[static_cast<std::size_t>(moved)];
        const CurveSpec old_curve = doc.scene().curve;
        {
            Document::EditScope drag(doc, "drag");
            for (int frame = 1; frame <= 3; ++frame) {
                const PointsWrite w =
                    drag_point(doc.scene().curve, drag_base(doc.scene().curve, moved),
                               before + glm::dvec2(9.0 * frame, -13.0 * frame), false);
                ASSERT_TRUE(drag.apply(MovePoints{w.first, w.positions}));
                const SceneChange change = doc.take_change();
                EXPECT_FALSE(change.curve) << "a point run, not the whole curve";
                ASSERT_TRUE(derived.rebuild(doc.scene(), change));
            }
        }
        DerivedData fresh;
        ASSERT_TRUE(fresh.rebuild(doc.scene(), SceneChange::everything()));
        expect_same_segments(derived, fresh);
        // The auto neighbours did follow (their handles changed), and the curve stays C1.
        const CurveSpec& c = doc.scene().curve;
        const int neighbour = kind == CurveKind::bezier ? 4 : 3; // an out handle / a tangent
        if (kind == CurveKind::bezier)
            EXPECT_NE(c.points[static_cast<std::size_t>(neighbour)],
                      old_curve.points[static_cast<std::size_t>(neighbour)]);
        else
            EXPECT_NE(c.tangents[static_cast<std::size_t>(neighbour)],
                      old_curve.tangents[static_cast<std::size_t>(neighbour)]);
        for (Continuity j : fresh.joints())
            EXPECT_GE(j, Continuity::C1);
    }
}

TEST(HandleEdits, ATypeChoiceIsOneUndoStep) {
    Document doc(auto_scene(CurveKind::hermite), {});
    const Scene before = doc.scene();
    ASSERT_TRUE(doc.apply("Handle type: Vector", SetHandleTypes{{2, 4}, HandleType::vector}));
    EXPECT_EQ(handle_type(doc.scene().curve, 3), HandleType::vector);
    EXPECT_EQ(doc.scene().curve.tangents[3],
              doc.scene().curve.points[4] - doc.scene().curve.points[3]);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene(), before);
    // Curves without handles refuse, naming the field.
    Document linear(Scene{}, {});
    Expected<bool> r = linear.apply("t", SetHandleTypes{{0, 0}, HandleType::vector});
    EXPECT_FALSE(r);
}

} // namespace
} // namespace mp
