// The joint readout names the joints that are only C0 or G1 by the point they sit at.
#include "ui/joint_readout.hpp"

#include "ui/scene_edit.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

TEST(JointReadout, NamesEveryJointThatIsOnlyC0OrG1) {
    CurveSpec hermite;
    hermite.kind = CurveKind::hermite;
    const std::vector<Continuity> joints{Continuity::C2, Continuity::G1, Continuity::C1,
                                         Continuity::C0};
    EXPECT_EQ(speed_jump_readout(hermite, joints), "Corners (C0) at point 4; Only G1 at point 2");
    CurveSpec bezier;
    bezier.kind = CurveKind::bezier;
    EXPECT_EQ(speed_jump_readout(bezier, joints), "Corners (C0) at anchor 12; Only G1 at anchor 6");
    EXPECT_EQ(speed_jump_readout(hermite, joints, 1), "Corners (C0) at point 4 and 1 more");
    const std::vector<Continuity> smooth{Continuity::C1, Continuity::C2};
    EXPECT_EQ(speed_jump_readout(hermite, smooth), "");
}

TEST(JointReadout, FollowsAHandleTypeEdit) {
    // A Hermite curve of three auto points is C1 at point 1; breaking it (vector) makes a corner
    // that the readout names, from the joints of the curve rebuilt from the edited scene.
    Scene scene;
    scene.curve.kind = CurveKind::hermite;
    for (glm::dvec2 p : {glm::dvec2{120, 80}, glm::dvec2{260, 310}, glm::dvec2{470, 150}})
        ASSERT_TRUE(apply_edit(scene, AppendPoint{p}));
    EXPECT_EQ(speed_jump_readout(scene.curve, Curve(scene.curve).joint_continuity()), "");
    ASSERT_TRUE(apply_edit(scene, SetHandleTypes{{1, 1}, HandleType::vector}));
    EXPECT_EQ(speed_jump_readout(scene.curve, Curve(scene.curve).joint_continuity()),
              "Corners (C0) at point 1");
}

} // namespace
} // namespace mp
