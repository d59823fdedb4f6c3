// Our evaluators against hand-computed answers (so that a writer and its evaluator cannot share a
// mistake unnoticed), and every format of every test scene read back within its stated error.
#include "export_test_support.hpp"

#include <export/export_motion.hpp>
#include <export/format_evaluators.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace mp::test {
namespace {

using namespace mp::exporting;

TEST(FormatEvaluators, LottieLinearKeyAlongAStraightCubic) {
    // One key from (100, 50) to (400, 50) over frames 0..30, handles at the thirds, linear ease,
    // then a hold at (400, 50) to frame 40 and a key to (400, 150) at 50 with ease-in
    // cubic-bezier(0.42, 0, 1, 1). The ellipse sits at (0, 0) in the layer.
    const std::string json = R"({"fr":30,"ip":0,"op":51,"w":800,"h":600,"layers":[
      {"ty":4,"nm":"ball","ks":{"a":{"a":0,"k":[0,0,0]},"p":{"a":1,"k":[
        {"t":0,"s":[100,50],"o":{"x":[0],"y":[0]},"i":{"x":[1],"y":[1]},"to":[100,0],"ti":[-100,0]},
        {"t":30,"s":[400,50],"h":1},
        {"t":40,"s":[400,50],"o":{"x":0.42,"y":0},"i":{"x":1,"y":1},"to":[0,0],"ti":[0,0]},
        {"t":50,"s":[400,150]}]}},
       "shapes":[{"ty":"gr","it":[{"ty":"el","p":{"a":0,"k":[0,0]},"s":{"a":0,"k":[18,18]}},
                                  {"ty":"tr","p":{"a":0,"k":[0,0]},"a":{"a":0,"k":[0,0]}}]}]}]})";
    const auto p = evaluate_lottie(json, 51);
    ASSERT_TRUE(p.has_value()) << p.error().describe();
    EXPECT_LT(glm::length((*p)[15] - glm::dvec2(250, 50)), 1e-9);
    EXPECT_LT(glm::length((*p)[35] - glm::dvec2(400, 50)), 1e-12);
    // Ease-in at x = 0.5: solve 3(1-w)^2 w 0.42 + 3(1-w) w^2 + w^3 = 0.5, y = 3(1-w) w^2 + w^3.
    double lo = 0, hi = 1;
    for (int i = 0; i < 100; ++i) {
        const double w = (lo + hi) / 2;
        const double x = 3 * (1 - w) * (1 - w) * w * 0.42 + 3 * (1 - w) * w * w + w * w * w;
        (x < 0.5 ? lo : hi) = w;
    }
    const double y = 3 * (1 - lo) * lo * lo + lo * lo * lo;
    EXPECT_NEAR((*p)[45].y, 50 + 100 * y, 1e-9);
    EXPECT_EQ((*p)[50], glm::dvec2(400, 150));
}

TEST(FormatEvaluators, CssAndSvgOnAStraightPath) {
    const std::string css =
        "#ball { offset-path: path(\"M 0 0 L 300 400\"); animation: motionpath 2s linear 0s 1 "
        "normal both; }\n"
        "@keyframes motionpath {\n 0% { offset-distance: 0%; animation-timing-function: linear; }\n"
        " 50% { offset-distance: 20%; animation-timing-function: cubic-bezier(0.25, 0.5, 0.75, "
        "0.5); }\n"
        " 100% { offset-distance: 100%; }\n}\n";
    const std::vector<double> t{0.5, 1.0, 1.5, 2.0, 3.0};
    const auto c = evaluate_css_page(css, t);
    ASSERT_TRUE(c.has_value()) << c.error().describe();
    // 0.5 s: 10% of 500 px along (0.6, 0.8); 1.5 s: halfway through the second interval, whose
    // symmetric cubic-bezier gives y = 0.5 at x = 0.5, so 60%.
    EXPECT_LT(glm::length((*c)[0] - glm::dvec2(30, 40)), 1e-9);
    EXPECT_LT(glm::length((*c)[1] - glm::dvec2(60, 80)), 1e-9);
    EXPECT_LT(glm::length((*c)[2] - glm::dvec2(180, 240)), 1e-9);
    EXPECT_EQ((*c)[4], glm::dvec2(300, 400));

    const std::string svg =
        "<svg xmlns=\"http://www.w3.org/2000/svg\"><circle id=\"ball\" cx=\"10\" cy=\"0\" r=\"9\">"
        "<animateMotion dur=\"2s\" calcMode=\"spline\" keyTimes=\"0;0.5;1\" keyPoints=\"0;0.2;1\""
        " keySplines=\"0 0 1 1;0.25 0.5 0.75 0.5\" path=\"M 0 0 L 300 400\"/></circle></svg>";
    const auto s = evaluate_svg_animation(svg, t);
    ASSERT_TRUE(s.has_value()) << s.error().describe();
    EXPECT_LT(glm::length((*s)[0] - glm::dvec2(40, 40)), 1e-9);
    EXPECT_LT(glm::length((*s)[2] - glm::dvec2(190, 240)), 1e-9);
}

TEST(FormatEvaluators, MalformedFilesAreErrorsNamingTheField) {
    EXPECT_FALSE(evaluate_lottie("{", 1).has_value());
    const auto no_ball = evaluate_lottie(R"({"layers":[{"nm":"x"}]})", 1);
    ASSERT_FALSE(no_ball.has_value());
    EXPECT_EQ(no_ball.error().field, "/layers");
    EXPECT_FALSE(evaluate_ae_keys("nope").has_value());
    EXPECT_FALSE(evaluate_frame_csv("frame,seconds,x,y\n0,0,1\n").has_value());
}

TEST(FormatEvaluators, EveryFormatOfTheSceneSetReadsBackWithinItsError) {
    for (const NamedScene& ns : export_test_scenes())
        for (ExportFormat f : {ExportFormat::lottie, ExportFormat::css, ExportFormat::svg,
                               ExportFormat::ae_keys, ExportFormat::csv}) {
            ExportOptions o;
            o.format = f;
            o.fps = 50.0;
            const auto r = export_motion(ns.scene, o);
            ASSERT_TRUE(r.has_value())
                << ns.name << " " << to_string(f) << ": " << r.error().describe();
            EXPECT_EQ(r->frames,
                      static_cast<long>(std::floor(ns.scene.motion.duration() * 50.0 + 1e-9)) + 1);
            const bool per_frame = f == ExportFormat::ae_keys || f == ExportFormat::csv;
            // Keyed formats: the fit tolerance of the path length (the hermite asset's chord-table
            // motion included: keys follow where its ball really is).
            const double bound = per_frame ? 1e-9 : 1.01e-5;
            EXPECT_LE(r->max_error_fraction, bound) << ns.name << " " << to_string(f);
        }
}

TEST(ExportCommand, PrintsTheErrorLineAndRefusesBadInput) {
    TempDir dir;
    const std::string bin = MOTIONPATH_BINARY;
    const std::string scene = source_path_of("assets/scenes/demo.json");
    int code = 0;
    const auto out = dir.path() / "ball.json";
    std::string err = run_shell(bin + " export " + scene + " --format lottie --out " +
                                    out.string() + " --fps 30 --size 640x480 2>&1",
                                code);
    EXPECT_EQ(code, 0) << err;
    EXPECT_NE(err.find("export: lottie: 121 frames"), std::string::npos) << err;
    EXPECT_NE(err.find("max position error"), std::string::npos) << err;
    EXPECT_NE(err.find("of the path length"), std::string::npos) << err;
    EXPECT_TRUE(std::filesystem::exists(out));

    err = run_shell(bin + " export " + scene + " --format gif --out x 2>&1", code);
    EXPECT_EQ(code, 2);
    EXPECT_NE(err.find("--format"), std::string::npos) << err;
    err = run_shell(bin + " export " + scene + " --format css --out x --size 0x10 2>&1", code);
    EXPECT_EQ(code, 2);
    EXPECT_NE(err.find("--size"), std::string::npos) << err;

    // An unwritable target: exit 2, a message naming it, and nothing left in the directory.
    const auto locked = dir.path() / "locked";
    std::filesystem::create_directory(locked);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_read |
                                             std::filesystem::perms::owner_exec);
    const bool root = ::geteuid() == 0; // root writes anyway; then use a missing directory
    const auto target = root ? dir.path() / "missing" / "x.svg" : locked / "x.svg";
    err = run_shell(bin + " export " + scene + " --format svg --out " + target.string() + " 2>&1",
                    code);
    EXPECT_EQ(code, 2) << err;
    EXPECT_NE(err.find(target.string()), std::string::npos) << err;
    EXPECT_TRUE(std::filesystem::is_empty(locked));
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
}

} // namespace
} // namespace mp::test
