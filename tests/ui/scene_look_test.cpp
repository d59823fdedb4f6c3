// The images a scene names (ui/scene_look.hpp, io/image_file.hpp): a missing or unreadable
// reference image or sprite is one status-bar message naming the field and the file, and the
// scene is kept as it is, path included, in the editor too.
#include "ui_test_support.hpp"

#include "core/scene_json.hpp"
#include "ui/document.hpp"
#include "ui/editor.hpp"
#include "ui/scene_look.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace mp {
namespace {

Scene line_with_reference(const std::string& path) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{10, 20}, {300, 140}};
    scene.reference_image = ReferenceImageSpec{path, 0.4, {5.0, 6.0}, 120.0};
    return scene;
}

TEST(SceneLook, MissingReferenceImageIsOneWarningAndNoLayer) {
    test::TempDir dir;
    const Scene scene = line_with_reference("layout/missing.png");
    const Motion motion(scene);
    StatusBar status;
    SceneLook look;
    look.sync(scene, dir / "scene.json", &motion, 1, status, 1.0);
    EXPECT_EQ(look.reference(), nullptr);
    EXPECT_EQ(status.message().severity, Severity::warning);
    EXPECT_NE(status.message().text.find("/reference_image/path"), std::string::npos)
        << status.message().text;
    EXPECT_NE(status.message().text.find((dir / "layout/missing.png").string()), std::string::npos)
        << status.message().text;
    // Said once: the next frames do not repeat it over newer messages, not even after an edit
    // elsewhere (a new revision) that left the image's path as it was.
    status.set(info_message("Added point 3"), 2.0);
    look.sync(scene, dir / "scene.json", &motion, 2, status, 2.1);
    EXPECT_EQ(status.message().text, "Added point 3");
}

TEST(SceneLook, UnreadableImageNamesTheFileAndTheProblem) {
    test::TempDir dir;
    std::ofstream(dir / "bad.png") << "this is not a PNG";
    const Expected<RgbaImage> read = read_image_file(dir / "bad.png");
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().file, (dir / "bad.png").string());
    EXPECT_NE(read.error().message.find("not a PNG or JPEG"), std::string::npos)
        << read.error().describe();
    const Scene scene = line_with_reference("bad.png");
    StatusBar status;
    SceneLook look;
    look.sync(scene, dir / "scene.json", nullptr, 1, status, 1.0);
    EXPECT_EQ(look.reference(), nullptr);
    EXPECT_NE(status.message().text.find("not a PNG or JPEG"), std::string::npos);
}

TEST(SceneLook, ReadsTheSpriteAndThePlacementRelativeToTheSceneFile) {
    Scene scene = line_with_reference("sprites/plane.png");
    scene.object.shape = ObjectShape::sprite;
    scene.object.sprite = "sprites/plane.png";
    const Motion motion(scene);
    StatusBar status;
    SceneLook look;
    const std::filesystem::path scene_file =
        std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "assets" / "demo.json";
    look.sync(scene, scene_file, &motion, 1, status, 1.0);
    EXPECT_TRUE(look.sprite_error().empty()) << look.sprite_error();
    ASSERT_NE(look.reference(), nullptr) << look.reference_error();
    // 48 x 32 pixels, 120 units wide from (5, 6): 80 units high.
    EXPECT_EQ(look.reference()->pixels.width, 48);
    EXPECT_EQ(look.reference()->hi, glm::dvec2(125.0, 86.0));
    const ObjectDrawing d = look.object(scene, motion, motion.at(0.5));
    EXPECT_EQ(d.sprite.width, 48);
    EXPECT_EQ(d.sprite.height, 32);
    EXPECT_NEAR(d.heading, std::atan2(120.0, 290.0), 1e-12);
}

TEST(SceneLook, EditorKeepsASceneWhoseReferenceImageIsMissing) {
    test::TempDir dir;
    const std::filesystem::path file = dir / "scene.json";
    std::ofstream(file) << scene_to_json(line_with_reference("nowhere/ref.jpg"));
    test::ImGuiHarness ui;
    Editor editor(test::test_options(dir / "state", file));
    ui.frames(editor, 3);
    EXPECT_NE(editor.status().message().text.find("nowhere/ref.jpg"), std::string::npos)
        << editor.status().message().text;
    const Scene& scene = editor.document().scene();
    EXPECT_EQ(scene.curve.points.size(), 2u);
    ASSERT_TRUE(scene.reference_image);
    EXPECT_EQ(scene.reference_image->path, "nowhere/ref.jpg");
    EXPECT_NE(editor.motion(), nullptr);
}

TEST(SceneLook, ImagesChosenInTheDialogAreStoredRelativeToTheSceneAndShown) {
    // Browse... picks a file by a path from the working directory (the dialog's); the scene keeps
    // it relative to its own file, so the pair can move together.
    test::TempDir dir;
    const std::filesystem::path sprites =
        std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "assets" / "sprites";
    std::filesystem::create_directories(dir / "shot" / "layout");
    std::filesystem::copy_file(sprites / "plane.png", dir / "shot" / "layout" / "plane.png");
    std::filesystem::copy_file(sprites / "plane.png", dir / "shot" / "a.png");
    const std::filesystem::path file = dir / "shot" / "scene.json";
    std::ofstream(file) << scene_to_json(line_with_reference("a.png"));
    test::ImGuiHarness ui;
    Editor editor(test::test_options(dir / "state", file));
    ui.frames(editor, 2);
    const std::uint64_t before = editor.document().revision();

    editor.choose_reference_image(dir / "shot" / "layout" / "plane.png");
    ui.frames(editor, 2);
    const Scene& scene = editor.document().scene();
    ASSERT_TRUE(scene.reference_image);
    EXPECT_EQ(scene.reference_image->path, "layout/plane.png");
    EXPECT_EQ(scene.reference_image->opacity, 0.4) << "the rest of the placement is kept";
    EXPECT_NE(editor.document().revision(), before);
    EXPECT_TRUE(editor.document().dirty());
    ASSERT_NE(editor.look().reference(), nullptr) << editor.look().reference_error();
    EXPECT_EQ(editor.look().reference()->pixels.width, 48);

    editor.choose_sprite(dir / "shot" / "layout" / "plane.png");
    ui.frames(editor, 2);
    EXPECT_EQ(editor.document().scene().object.shape, ObjectShape::sprite);
    EXPECT_EQ(editor.document().scene().object.sprite, "layout/plane.png");
    EXPECT_TRUE(editor.look().sprite_error().empty()) << editor.look().sprite_error();
    EXPECT_EQ(editor.status().message().text, "Sprite: layout/plane.png");

    // One undo step each: the sprite, then the reference image go back.
    ui.tap(editor, 'Z', true);
    ui.frames(editor, 1);
    EXPECT_EQ(editor.document().scene().object.shape, ObjectShape::ball);
    ui.tap(editor, 'Z', true);
    ui.frames(editor, 1);
    ASSERT_TRUE(editor.document().scene().reference_image);
    EXPECT_EQ(editor.document().scene().reference_image->path, "a.png");
}

TEST(SceneLook, AFirstReferenceImageCoversTheViewedPartOfTheScene) {
    test::TempDir dir;
    const std::filesystem::path image =
        std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "assets" / "sprites" / "plane.png";
    Scene scene = line_with_reference("");
    scene.reference_image.reset();
    const std::filesystem::path file = dir / "scene.json";
    std::ofstream(file) << scene_to_json(scene);
    test::ImGuiHarness ui;
    Editor editor(test::test_options(dir / "state", file));
    ui.frames(editor, 3);
    editor.choose_reference_image(image);
    ui.frames(editor, 2);
    const auto& chosen = editor.document().scene().reference_image;
    ASSERT_TRUE(chosen);
    // The canvas's lower-left corner and its width, in scene units.
    const ViewTransform& view = editor.view();
    const glm::dvec2 lower_left = view.to_scene({0.0, view.canvas_size.y});
    EXPECT_NEAR(chosen->origin.x, lower_left.x, 1e-9);
    EXPECT_NEAR(chosen->origin.y, lower_left.y, 1e-9);
    EXPECT_NEAR(chosen->width, view.canvas_size.x / view.pixels_per_unit, 1e-9);
    EXPECT_GT(chosen->width, 290.0) << "the fitted view shows at least the line's 290 units";
    ASSERT_NE(editor.look().reference(), nullptr) << editor.look().reference_error();
}

TEST(SceneLook, ObjectAndReferenceEditsAreUndoableAndChecked) {
    Document doc(line_with_reference("a.png"), {});
    MovingObject arrow;
    arrow.shape = ObjectShape::arrow;
    arrow.corner_turn_frames = 12;
    const Expected<bool> set = doc.apply("Object shape", SetObject{arrow});
    ASSERT_TRUE(set) << set.error().describe();
    EXPECT_TRUE(*set);
    EXPECT_EQ(doc.scene().object, arrow);
    ASSERT_TRUE(doc.apply("Remove reference image", SetReferenceImage{}));
    EXPECT_FALSE(doc.scene().reference_image);
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.scene().reference_image);
    EXPECT_EQ(doc.scene().reference_image->path, "a.png");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene().object, MovingObject{});
    // Refused with the field named, nothing changed.
    MovingObject bad = arrow;
    bad.angle_offset_deg = 500.0;
    const Expected<bool> refused = doc.apply("Object angle offset", SetObject{bad});
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().field, "/object/angle_offset_deg");
    EXPECT_EQ(doc.scene().object, MovingObject{});
}

TEST(SceneLook, AngularSpeedsAreThoseOfTheTrackAsItIsNow) {
    // An L: straight legs (no turning) and one corner, turned over corner_turn_frames.
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{0, 0}, {100, 0}, {100, 100}};
    scene.object.shape = ObjectShape::arrow;
    scene.object.corner_turn_frames = 12;
    const Motion motion(scene);
    StatusBar status;
    SceneLook look;
    constexpr int samples = 41;
    auto expect_track_of = [&](const MovingObject& object) -> std::vector<float> {
        const HeadingTrack track = make_heading_track(motion, heading_options(object));
        const std::vector<float> omega = look.angular_speeds(motion, samples);
        EXPECT_EQ(omega.size(), static_cast<std::size_t>(samples));
        for (std::size_t i = 0; i < omega.size(); ++i)
            EXPECT_EQ(
                omega[i],
                static_cast<float>(heading_at(track, motion, static_cast<double>(i) / (samples - 1))
                                       .angular_speed))
                << i;
        return omega;
    };
    look.sync(scene, {}, &motion, 1, status, 1.0);
    const std::vector<float> eased = expect_track_of(scene.object);
    EXPECT_GT(*std::max_element(eased.begin(), eased.end(),
                                [](float a, float b) { return std::fabs(a) < std::fabs(b); }),
              0.0f);
    // The corner snaps now: the plot follows the new track, not the one it was first drawn from.
    scene.object.corner_turn_frames = 0;
    look.sync(scene, {}, &motion, 2, status, 2.0);
    const std::vector<float> snapped = expect_track_of(scene.object);
    EXPECT_NE(snapped, eased);
}

} // namespace
} // namespace mp
