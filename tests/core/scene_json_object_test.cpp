// The optional "/object" and "/reference_image" of a scene file: round trips, written only when
// not the default (a default scene writes byte for byte as before), and bad fields named.
#include "core/scene_json.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mp {
namespace {

Scene line() {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{10.5, -3.25}, {210.0, 47.0}};
    return scene;
}

TEST(SceneJsonObject, DefaultSceneWritesNeitherField) {
    const std::string text = scene_to_json(line());
    EXPECT_EQ(text.find("object"), std::string::npos);
    EXPECT_EQ(text.find("reference_image"), std::string::npos);
    // The layout ends as it did before these fields existed.
    EXPECT_EQ(text.substr(text.size() - 6), "  }\n}\n");
}

TEST(SceneJsonObject, ArrowAndReferenceImageRoundTrip) {
    Scene scene = line();
    scene.object.shape = ObjectShape::arrow;
    scene.object.angle_offset_deg = -12.5;
    scene.object.corner_turn_frames = 9;
    scene.reference_image =
        ReferenceImageSpec{"layout/sketch one.png", 0.35, {-40.25, 12.0}, 333.5};
    const std::string text = scene_to_json(scene);
    const Expected<Scene> back = parse_scene(text, "a.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(*back, scene);
    EXPECT_EQ(scene_to_json(*back), text);
    EXPECT_NE(text.find("\"object\": {\"shape\": \"arrow\""), std::string::npos) << text;
}

TEST(SceneJsonObject, SpriteRoundTripsAndFieldsDefault) {
    Scene scene = line();
    scene.object.shape = ObjectShape::sprite;
    scene.object.sprite = "../assets/sprites/fish.png";
    const Expected<Scene> back = parse_scene(scene_to_json(scene), "b.json");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(*back, scene);
    // Left-out fields take the defaults.
    std::string text = scene_to_json(line());
    text.replace(text.size() - 3, 3,
                 ",\n  \"object\": {\"shape\": \"arrow\"},\n"
                 "  \"reference_image\": {\"path\": \"x.jpg\"}\n}\n");
    const Expected<Scene> partial = parse_scene(text, "c.json");
    ASSERT_TRUE(partial) << partial.error().describe();
    EXPECT_EQ(partial->object.corner_turn_frames, default_corner_turn_frames);
    EXPECT_EQ(partial->object.angle_offset_deg, 0.0);
    ASSERT_TRUE(partial->reference_image);
    EXPECT_EQ(*partial->reference_image, (ReferenceImageSpec{"x.jpg", 0.5, {0.0, 0.0}, 100.0}));
}

std::string with(const std::string& member) {
    std::string text = scene_to_json(line());
    text.replace(text.size() - 3, 3, ",\n  " + member + "\n}\n");
    return text;
}

void expect_refused(const std::string& member, const std::string& field, const std::string& words) {
    const Expected<Scene> s = parse_scene(with(member), "bad.json");
    ASSERT_FALSE(s) << member;
    EXPECT_EQ(s.error().file, "bad.json");
    EXPECT_EQ(s.error().field, field) << s.error().describe();
    EXPECT_NE(s.error().message.find(words), std::string::npos) << s.error().describe();
}

TEST(SceneJsonObject, BadFieldsAreNamed) {
    expect_refused(R"("object": {"shape": "kite"})", "/object/shape", "unknown shape");
    expect_refused(R"("object": {"shape": "sprite"})", "/object/sprite", "needs the path");
    expect_refused(R"("object": {"angle_offset_deg": 400})", "/object/angle_offset_deg", "360");
    expect_refused(R"("object": {"corner_turn_frames": 2.5})", "/object/corner_turn_frames",
                   "whole number");
    expect_refused(R"("object": {"colour": 1})", "/object/colour", "unknown field");
    expect_refused(R"("reference_image": {"opacity": 0.5})", "/reference_image/path", "missing");
    expect_refused(R"("reference_image": {"path": "a.png", "opacity": 1.5})",
                   "/reference_image/opacity", "between 0 and 1");
    expect_refused(R"("reference_image": {"path": "a.png", "width": 0})", "/reference_image/width",
                   "more than 0");
    expect_refused(R"("reference_image": {"path": "a.png", "origin": [1]})",
                   "/reference_image/origin", "[x, y]");
}

} // namespace
} // namespace mp
