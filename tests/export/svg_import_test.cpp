// SVG path data, transforms and import: exact lines and quadratics, arcs within tolerance,
// transforms applied, refusals and error positions.
#include "export_test_support.hpp"

#include <export/svg_import.hpp>
#include <export/svg_path.hpp>
#include <export/xml_reader.hpp>

#include <core/motion.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace mp::test {
namespace {

using namespace mp::exporting;

TEST(SvgPath, LinesAndQuadraticsAreExactCubics) {
    const auto p = parse_path_data("M10,20 L 40 60 h-10 v5 q 10 -20 30 0 T 90 25 Z");
    ASSERT_TRUE(p.has_value()) << p.error().describe();
    ASSERT_EQ(p->size(), 1u);
    const auto& b = (*p)[0].pieces;
    ASSERT_EQ(b.size(), 6u); // L, h, v, q, T and the closing line
    EXPECT_TRUE((*p)[0].closed);
    EXPECT_EQ(b[0].position(0.25), glm::dvec2(17.5, 30.0)); // a line at its quarter
    EXPECT_EQ(b[1].p3, glm::dvec2(30.0, 60.0));
    EXPECT_EQ(b[2].p3, glm::dvec2(30.0, 65.0));
    // q from (30, 65) with control (40, 45) to (60, 65): Q(w) = (1-w)^2 P0 + 2(1-w)w C + w^2 P2.
    for (double w : {0.1, 0.5, 0.8}) {
        const glm::dvec2 q = (1 - w) * (1 - w) * glm::dvec2(30, 65) +
                             2 * (1 - w) * w * glm::dvec2(40, 45) + w * w * glm::dvec2(60, 65);
        EXPECT_LT(glm::length(b[3].position(w) - q), 1e-12);
    }
    // T reflects the control point (40, 45) about (60, 65): (80, 85).
    const glm::dvec2 c{80, 85};
    const glm::dvec2 q = 0.25 * glm::dvec2(60, 65) + 0.5 * c + 0.25 * glm::dvec2(90, 25);
    EXPECT_LT(glm::length(b[4].position(0.5) - q), 1e-12);
    EXPECT_EQ(b[5].p3, glm::dvec2(10.0, 20.0));
}

TEST(SvgPath, ArcsStayOnTheirEllipseWithinTolerance) {
    // A half ellipse rx 200, ry 100 about (300, 100), and a rotated, flag-packed arc.
    const auto p = parse_path_data("M100 100 A200 100 0 0 1 500 100");
    ASSERT_TRUE(p.has_value());
    double worst = 0.0;
    for (const Bezier& b : (*p)[0].pieces)
        for (int i = 0; i <= 50; ++i) {
            const glm::dvec2 q = b.position(i / 50.0) - glm::dvec2(300, 100);
            // Distance to the ellipse, to first order: |F| / |grad F| with F = (x/a)^2 + (y/b)^2
            // - 1.
            const double F = q.x * q.x / 40000.0 + q.y * q.y / 10000.0 - 1.0;
            const double g = glm::length(glm::dvec2(2 * q.x / 40000.0, 2 * q.y / 10000.0));
            worst = std::max(worst, std::abs(F) / g);
        }
    EXPECT_LT(worst, 1e-6 * 400.0); // the path is 400 wide
    EXPECT_EQ((*p)[0].pieces.back().p3, glm::dvec2(500, 100));
    // sweep-flag 1 is the positive-angle direction: from 180 degrees through 270, which in SVG's
    // y-down space is the upper half (clockwise on screen).
    EXPECT_LT((*p)[0].pieces[0].position(1.0).y, 100.0);
    const auto packed = parse_path_data("M0 0a10 10 30 1012 12");
    ASSERT_TRUE(packed.has_value()) << packed.error().describe();
    EXPECT_LT(glm::length((*packed)[0].pieces.back().p3 - glm::dvec2(12, 12)), 1e-12);
}

TEST(SvgPath, MalformedDataNamesTheCharacter) {
    std::size_t at = 0;
    const auto p = parse_path_data("M 10 20 C 1 2 x", &at);
    ASSERT_FALSE(p.has_value());
    EXPECT_EQ(at, 14u);
    EXPECT_NE(p.error().message.find("character 15"), std::string::npos) << p.error().message;
    EXPECT_FALSE(parse_path_data("L 10 20").has_value());
    EXPECT_FALSE(parse_path_data("").has_value());
}

TEST(SvgPath, TransformListsComposeRightToLeft) {
    const auto m = parse_transform("translate(10, 20) rotate(90) scale(2)");
    ASSERT_TRUE(m.has_value()) << m.error().describe();
    // scale first: (1, 0) -> (2, 0); rotate 90: (0, 2); translate: (10, 22).
    const glm::dvec2 p = m->apply({1.0, 0.0});
    EXPECT_NEAR(p.x, 10.0, 1e-12);
    EXPECT_NEAR(p.y, 22.0, 1e-12);
    const auto around = parse_transform("rotate(180 5 5)");
    ASSERT_TRUE(around.has_value());
    EXPECT_NEAR(around->apply({0, 0}).x, 10.0, 1e-12);
    EXPECT_FALSE(parse_transform("spin(3)").has_value());
}

TEST(SvgImport, FirstPathWithTransformsBecomesABezierScene) {
    const std::string svg = R"svg(<?xml version="1.0"?>
<!-- Inkscape-like -->
<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">
  <defs><path id="hidden" d="M0 0 L1 1"/></defs>
  <g transform="translate(100 0)">
    <path id="p1" transform="scale(2)" d="M 10 10 Q 20 0 30 10 L 40 40"/>
  </g>
</svg>)svg";
    const auto scene = import_svg_path(svg, "t.svg");
    ASSERT_TRUE(scene.has_value()) << scene.error().describe();
    EXPECT_EQ(scene->curve.kind, CurveKind::bezier);
    ASSERT_EQ(scene->curve.points.size(), 7u);
    // (10, 10) scaled by 2, moved by 100 in x, y flipped: (120, -20); the end (180, -80).
    EXPECT_EQ(scene->curve.points.front(), glm::dvec2(120, -20));
    EXPECT_EQ(scene->curve.points.back(), glm::dvec2(180, -80));
    const Motion m(*scene);
    EXPECT_GT(m.length(), 0.0);
    const auto hidden = import_svg_path(svg, "t.svg", "hidden");
    ASSERT_TRUE(hidden.has_value());
    EXPECT_EQ(hidden->curve.points.back(), glm::dvec2(1, -1));
    EXPECT_FALSE(import_svg_path(svg, "t.svg", "nope").has_value());
}

TEST(SvgImport, SeveralSubpathsAreRefusedNamingTheElement) {
    const auto r =
        import_svg_path("<svg><path id=\"two\" d=\"M0 0 L1 1 M5 5 L6 6\"/></svg>", "t.svg");
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("id=\"two\""), std::string::npos) << r.error().describe();
    EXPECT_NE(r.error().message.find("2 subpaths"), std::string::npos) << r.error().describe();
    EXPECT_EQ(r.error().field, "line 1, column 34"); // the second M
}

TEST(SvgImport, MalformedXmlGivesLineAndColumn) {
    const auto r = import_svg_path("<svg>\n  <path d=\"M0 0 L1 1\"\n    <g/>\n</svg>", "bad.svg");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().file, "bad.svg");
    EXPECT_EQ(r.error().field, "line 3, column 5") << r.error().describe();
    const auto unclosed = import_svg_path("<svg>\n<g>\n</svg>", "bad.svg");
    ASSERT_FALSE(unclosed.has_value());
    EXPECT_EQ(unclosed.error().field, "line 3, column 1") << unclosed.error().describe();
    const auto bad_d = import_svg_path("<svg>\n <path d=\"M0 0\n L 1 x\"/></svg>", "bad.svg");
    ASSERT_FALSE(bad_d.has_value());
    EXPECT_EQ(bad_d.error().field, "line 3, column 6") << bad_d.error().describe();
}

TEST(SvgImport, CommandWritesTheSceneAndRefusesBadFiles) {
    TempDir dir;
    const auto svg = dir.path() / "in.svg";
    std::ofstream(svg) << "<svg><path d=\"M 0 0 C 10 0 20 10 30 30 A 15 15 0 0 1 60 30\"/></svg>";
    const auto out = dir.path() / "out.json";
    int code = 0;
    const std::string err = run_shell(std::string(MOTIONPATH_BINARY) + " import " + svg.string() +
                                          " --out " + out.string() + " 2>&1",
                                      code);
    EXPECT_EQ(code, 0) << err;
    int info_code = 0;
    const std::string info =
        run_shell(std::string(MOTIONPATH_BINARY) + " info " + out.string(), info_code);
    EXPECT_EQ(info_code, 0) << info;
    std::ofstream(svg) << "<svg><path d=\"M 0 0 L\"/>";
    const std::string bad = run_shell(std::string(MOTIONPATH_BINARY) + " import " + svg.string() +
                                          " --out " + out.string() + " 2>&1",
                                      code);
    EXPECT_EQ(code, 2) << bad;
    EXPECT_NE(bad.find("line 1, column"), std::string::npos) << bad;
}

} // namespace
} // namespace mp::test
