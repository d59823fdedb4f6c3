// SVG import in the drawing's units: the viewBox mapped onto width/height with
// preserveAspectRatio (SVG 1.1 section 7.8), lengths with units, nested <svg> viewports; and the
// DOCTYPE: accepted, its plain-text internal entities expanded, every other entity declaration
// refused with the line and column.
#include "export_test_support.hpp"

#include <export/svg_import.hpp>
#include <export/svg_viewport.hpp>

#include <gtest/gtest.h>

#include <string>

namespace mp::test {
namespace {

using namespace mp::exporting;

// The first and last control points of the imported curve (scene y up: the SVG y negated).
struct Ends {
    glm::dvec2 first, last;
};
Ends import_ends(const std::string& svg) {
    const auto scene = import_svg_path(svg, "v.svg");
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().describe());
    if (!scene) return {};
    return {scene->curve.points.front(), scene->curve.points.back()};
}

void expect_near(glm::dvec2 got, glm::dvec2 want) {
    EXPECT_NEAR(got.x, want.x, 1e-9 * (1 + std::abs(want.x)));
    EXPECT_NEAR(got.y, want.y, 1e-9 * (1 + std::abs(want.y)));
}

TEST(SvgViewport, LengthsConvertToCssPixels) {
    EXPECT_EQ(*parse_svg_length("12"), 12.0);
    EXPECT_EQ(*parse_svg_length(" 12px "), 12.0);
    EXPECT_DOUBLE_EQ(**parse_svg_length("1in"), 96.0);
    EXPECT_DOUBLE_EQ(**parse_svg_length("25.4mm"), 96.0);
    EXPECT_DOUBLE_EQ(**parse_svg_length("2.54cm"), 96.0);
    EXPECT_DOUBLE_EQ(**parse_svg_length("72pt"), 96.0);
    EXPECT_DOUBLE_EQ(**parse_svg_length("6pc"), 96.0);
    EXPECT_FALSE(parse_svg_length("100%")->has_value());
    const auto bad = parse_svg_length("3furlongs");
    ASSERT_FALSE(bad.has_value());
    EXPECT_NE(bad.error().message.find("furlongs"), std::string::npos);
}

// Inkscape's usual page: 210 x 297 mm with a viewBox in mm; the curve comes out in CSS pixels.
TEST(SvgViewport, ViewBoxInMillimetresScalesToPixels) {
    const Ends e = import_ends(
        R"(<svg width="210mm" height="297mm" viewBox="0 0 210 297"><path d="M 10 20 L 200 280"/></svg>)");
    const double k = 96.0 / 25.4;
    expect_near(e.first, {10 * k, -20 * k});
    expect_near(e.last, {200 * k, -280 * k});
}

// A 100 x 50 viewBox at (10, 20) in a 400 x 100 viewport: meet scales by min(4, 2) = 2 and
// centres (x offset (400 - 200) / 2 = 100); none scales x by 4 and y by 2; xMinYMax slice scales
// by max = 4, the box's left edge at 0 and its bottom at the viewport's bottom.
TEST(SvgViewport, PreserveAspectRatioAlignsAndScales) {
    const std::string path = R"(><path d="M 10 20 L 110 70"/></svg>)";
    const std::string head = R"(<svg width="400" height="100" viewBox="10 20 100 50")";
    Ends e = import_ends(head + path);
    expect_near(e.first, {100, -0});
    expect_near(e.last, {300, -100});
    e = import_ends(head + R"( preserveAspectRatio="none")" + path);
    expect_near(e.first, {0, -0});
    expect_near(e.last, {400, -100});
    e = import_ends(head + R"( preserveAspectRatio="xMinYMax slice")" + path);
    expect_near(e.first, {0, -(100 - 200)});
    expect_near(e.last, {400, -100});
    e = import_ends(head + R"( preserveAspectRatio="xMaxYMin meet")" + path);
    expect_near(e.first, {200, -0});
    expect_near(e.last, {400, -100});
    // Without width and height the viewport is the viewBox's size: only the offset moves.
    e = import_ends(R"(<svg viewBox="10 20 100 50")" + path);
    expect_near(e.first, {0, -0});
    expect_near(e.last, {100, -50});
}

// A nested <svg> maps its own viewBox into its x, y, width, height, inside the outer viewport.
TEST(SvgViewport, NestedSvgViewportsCompose) {
    const Ends e = import_ends(R"svg(<svg width="200" height="200" viewBox="0 0 100 100">
  <g transform="translate(10 0)">
    <svg x="20" y="30" width="50" height="50" viewBox="0 0 10 10">
      <path d="M 0 0 L 10 10"/>
    </svg>
  </g>
</svg>)svg");
    // Inner: (0,0) -> (20,30), (10,10) -> (70,80); the g adds 10 in x; the outer scales by 2.
    expect_near(e.first, {60, -60});
    expect_near(e.last, {160, -160});
}

TEST(SvgViewport, BadViewBoxNamesTheAttributeAndPlace) {
    const auto zero =
        import_svg_path("<svg\n viewBox=\"0 0 0 10\"><path d=\"M0 0 L1 1\"/></svg>", "v.svg");
    ASSERT_FALSE(zero.has_value());
    EXPECT_EQ(zero.error().file, "v.svg");
    EXPECT_EQ(zero.error().field, "line 2, column 11") << zero.error().describe();
    EXPECT_NE(zero.error().message.find("viewBox"), std::string::npos);
    EXPECT_NE(zero.error().message.find("positive"), std::string::npos);
    const auto three =
        import_svg_path(R"(<svg viewBox="0 0 10"><path d="M0 0 L1 1"/></svg>)", "v.svg");
    ASSERT_FALSE(three.has_value());
    EXPECT_NE(three.error().message.find("four numbers"), std::string::npos);
    const auto unit = import_svg_path(
        R"(<svg width="3em2" viewBox="0 0 10 10"><path d="M0 0 L1 1"/></svg>)", "v.svg");
    ASSERT_FALSE(unit.has_value());
    EXPECT_NE(unit.error().message.find("width"), std::string::npos) << unit.error().describe();
    const auto aspect = import_svg_path(
        R"(<svg preserveAspectRatio="xMidYMad" viewBox="0 0 10 10"><path d="M0 0 L1 1"/></svg>)",
        "v.svg");
    ASSERT_FALSE(aspect.has_value());
    EXPECT_NE(aspect.error().message.find("preserveAspectRatio"), std::string::npos);
}

TEST(SvgDoctype, PublicDoctypeWithoutEntitiesIsAccepted) {
    const Ends e = import_ends(R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg xmlns="http://www.w3.org/2000/svg"><path d="M 1 2 L 3 4"/></svg>)");
    expect_near(e.first, {1, -2});
    expect_near(e.last, {3, -4});
}

// Old Illustrator files declare their namespaces as entities and use them in attributes.
TEST(SvgDoctype, PlainTextInternalEntitiesAreExpandedInAttributes) {
    const auto scene = import_svg_path(R"(<?xml version="1.0"?>
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd" [
  <!ENTITY ns_svg "http://www.w3.org/2000/svg">
  <!ENTITY ns_xlink 'http://www.w3.org/1999/xlink'>
  <!-- a comment in the subset -->
  <!ELEMENT svg ANY>
  <!ATTLIST svg version CDATA "1.1">
  <!ENTITY d "M 0 0 L 10 20">
  <!ENTITY d "M 5 5 L 6 6">
]>
<svg xmlns="&ns_svg;" xmlns:xlink="&ns_xlink;"><path id="p" d="&d; L 30 40"/></svg>)",
                                       "ill.svg");
    ASSERT_TRUE(scene.has_value()) << scene.error().describe();
    // The first declaration of d binds (XML 1.0 section 4.2): M 0 0 L 10 20 L 30 40.
    ASSERT_EQ(scene->curve.points.size(), 7u);
    expect_near(scene->curve.points[0], {0, 0});
    expect_near(scene->curve.points[3], {10, -20});
    expect_near(scene->curve.points[6], {30, -40});
}

TEST(SvgDoctype, UnsafeEntityDeclarationsAreRefusedWithThePlace) {
    auto refused = [](const std::string& subset, const std::string& use, const char* words) {
        const std::string svg = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n  " + subset +
                                "\n]>\n<svg a=\"" + use + "\"><path d=\"M0 0 L1 1\"/></svg>";
        const auto r = import_svg_path(svg, "e.svg");
        ASSERT_FALSE(r.has_value()) << subset;
        EXPECT_EQ(r.error().file, "e.svg");
        EXPECT_EQ(r.error().field.substr(0, 7), "line 3,") << r.error().describe();
        EXPECT_NE(r.error().message.find(words), std::string::npos) << r.error().describe();
    };
    refused(R"(<!ENTITY x SYSTEM "file:///etc/passwd">)", "&x;", "external");
    refused(R"(<!ENTITY x PUBLIC "-//X//Y" "http://example.com/x">)", "&x;", "external");
    refused(R"(<!ENTITY % p "x">)", "", "parameter entities");
    // The "billion laughs" shape: an entity made of references to another is never expanded.
    refused(R"(<!ENTITY a "ha"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">)", "&b;", "reference");
    refused(R"(<!ENTITY m "<path/>">)", "&m;", "markup");
    refused(R"(%p;)", "", "parameter entity references");
    // An undeclared entity is still an unknown entity.
    const auto unknown =
        import_svg_path("<!DOCTYPE svg [<!ENTITY a \"1\">]>\n<svg x=\"&b;\"/>", "e.svg");
    ASSERT_FALSE(unknown.has_value());
    EXPECT_NE(unknown.error().message.find("unknown entity '&b;'"), std::string::npos);
}

// Plain-text expansion is bounded: references to a 1 MiB value stop at 16 MiB in total.
TEST(SvgDoctype, EntityExpansionIsCappedPerFile) {
    std::string refs;
    for (int i = 0; i < 17; ++i)
        refs += "&big;";
    const std::string svg = "<!DOCTYPE svg [<!ENTITY big \"" + std::string(1u << 20, 'x') +
                            "\">]>\n<svg a=\"" + refs + "\"><path d=\"M0 0 L1 1\"/></svg>";
    const auto r = import_svg_path(svg, "big.svg");
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("exceeds 16 MiB"), std::string::npos) << r.error().describe();
    // Sixteen references fit.
    const std::string fits = "<!DOCTYPE svg [<!ENTITY big \"" + std::string(1u << 20, 'x') +
                             "\">]>\n<svg a=\"" + refs.substr(5) +
                             "\"><path d=\"M0 0 L1 1\"/></svg>";
    EXPECT_TRUE(import_svg_path(fits, "big.svg").has_value());
}

} // namespace
} // namespace mp::test
