// `motionpath render` with an arrow object and a reference image named relative to the scene
// file: the arrow is found around the ball, pointing forward along the path; the image is under
// the path at its place and opacity; a missing image is a warning and the frame is still drawn.
#include <cli/png_writer.hpp>

#include <render/canvas_renderer.hpp>

#include <core/heading.hpp>
#include <core/motion.hpp>
#include <io/scene_file.hpp>

#include <stb/stb_image.h> // the implementation is in render_command_test.cpp

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace mp {
namespace {

namespace fs = std::filesystem;

class RenderObject : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "motionpath-object-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir = pattern;
        fs::create_directories(dir / "layout");
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    // Exit code; stderr into `err`.
    int render(const fs::path& scene, const fs::path& out, std::string& err) const {
        const fs::path err_file = dir / "stderr.txt";
        const std::string command = "env -u DISPLAY '" MOTIONPATH_BINARY "' render '" +
                                    scene.string() + "' --out '" + out.string() + "' --t 0.3 2> '" +
                                    err_file.string() + "' > /dev/null";
        const int status = std::system(command.c_str());
        std::ifstream in(err_file);
        std::stringstream s;
        s << in.rdbuf();
        err = s.str();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    fs::path dir;
};

Scene arrow_scene(const std::string& image) {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{-230, 115}, {-60, 290}, {140, 175}, {305, 330}};
    s.object.shape = ObjectShape::arrow;
    s.reference_image = ReferenceImageSpec{image, 0.5, {-100.0, 20.0}, 120.0}; // under the path
    return s;
}

std::vector<unsigned char> load_rgb(const fs::path& p, int& w, int& h) {
    int n = 0;
    unsigned char* data = stbi_load(p.c_str(), &w, &h, &n, 3);
    if (!data) return {};
    std::vector<unsigned char> out(data, data + static_cast<std::size_t>(w) * h * 3);
    stbi_image_free(data);
    return out;
}

TEST_F(RenderObject, ArrowAndReferenceImageAreDrawnAtTheirPlaces) {
    // A 30 x 20 solid image (#2060e0): 120 x 80 units from (-100, 20), below the path.
    std::vector<std::uint8_t> rgba;
    for (int i = 0; i < 30 * 20; ++i)
        for (const int v : {0x20, 0x60, 0xe0, 0xff})
            rgba.push_back(static_cast<std::uint8_t>(v));
    ASSERT_TRUE(cli::write_png_atomically(dir / "layout" / "ref.png", {30, 20, rgba}));
    const Scene scene = arrow_scene("layout/ref.png");
    const fs::path file = dir / "scene.json";
    ASSERT_TRUE(write_scene_file(file, scene));
    std::string err;
    ASSERT_EQ(render(file, dir / "frame.png", err), 0) << err;
    EXPECT_EQ(err.find("warning"), std::string::npos) << err;
    int w = 0, h = 0;
    const std::vector<unsigned char> rgb = load_rgb(dir / "frame.png", w, h);
    ASSERT_EQ(w, 800);

    const Motion motion(scene);
    const SceneBounds b = scene_bounds(scene, motion.curve(), CanvasStyle{}.tangent_scale);
    const ViewTransform view = ViewTransform::fit(b.lo, b.hi, {800, 600});
    auto pixel = [&](glm::dvec2 p) {
        const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
        const unsigned char* q = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
        return std::array<int, 3>{q[0], q[1], q[2]};
    };
    // The image at 50% over the background (0.13, 0.14, 0.16) around scene (-50, 50), off the
    // path: the best pixel of a 7 x 7 window (the grid shows through the image along its lines).
    const glm::dvec2 at = view.to_pixels({-50.0, 50.0});
    const int expected[3] = {(33 + 0x20 + 1) / 2, (36 + 0x60 + 1) / 2, (41 + 0xe0 + 1) / 2};
    int best = 1000;
    for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
            const std::array<int, 3> p = pixel(at + glm::dvec2(dx, dy));
            int d = 0;
            for (int i = 0; i < 3; ++i)
                d = std::max(d, std::abs(p[i] - expected[i]));
            best = std::min(best, d);
        }
    EXPECT_LE(best, 3) << "no reference image colour around pixel (" << at.x << ", " << at.y << ")";
    // Beside the image (scene (60, 50)): none of it.
    const std::array<int, 3> beside = pixel(view.to_pixels({60.0, 50.0}));
    EXPECT_GT(std::abs(beside[2] - expected[2]), 30);

    // The arrow: the pixels of the ball's colour within 30 px of the ball; their centroid lies
    // ahead of the ball along the heading (the barbs are at the tip) and not beside it.
    const MotionSample m = motion.at(0.3);
    const HeadingTrack track = make_heading_track(motion, {});
    const glm::dvec2 dir(heading_direction_px(heading_at(track, motion, m).angle));
    const glm::dvec2 c = view.to_pixels(m.position);
    const CanvasStyle style;
    glm::dvec2 sum{0.0};
    int count = 0;
    for (int y = static_cast<int>(c.y) - 30; y <= static_cast<int>(c.y) + 30; ++y)
        for (int x = static_cast<int>(c.x) - 30; x <= static_cast<int>(c.x) + 30; ++x) {
            const std::array<int, 3> p = pixel({x + 0.5, y + 0.5});
            if (std::abs(p[0] - std::lround(style.ball.r * 255)) <= 12 &&
                std::abs(p[1] - std::lround(style.ball.g * 255)) <= 12 &&
                std::abs(p[2] - std::lround(style.ball.b * 255)) <= 12) {
                sum += glm::dvec2(x + 0.5, y + 0.5);
                ++count;
            }
        }
    ASSERT_GE(count, 60) << "no arrow near the ball";
    const glm::dvec2 centroid = sum / double(count) - c;
    EXPECT_GT(glm::dot(centroid, dir), 2.0) << "the arrow does not point forward";
    EXPECT_LT(std::abs(centroid.x * dir.y - centroid.y * dir.x), 1.0) << "the arrow is askew";
}

TEST_F(RenderObject, MissingReferenceImageIsAWarningAndTheFrameIsDrawn) {
    const fs::path file = dir / "scene.json";
    ASSERT_TRUE(write_scene_file(file, arrow_scene("layout/none.png")));
    std::string err;
    ASSERT_EQ(render(file, dir / "frame.png", err), 0) << err;
    EXPECT_NE(err.find("warning: /reference_image/path"), std::string::npos) << err;
    EXPECT_NE(err.find((dir / "layout" / "none.png").string()), std::string::npos) << err;
    EXPECT_TRUE(fs::exists(dir / "frame.png"));
}

} // namespace
} // namespace mp
