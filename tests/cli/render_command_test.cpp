// `motionpath render` end to end: the real binary, run with DISPLAY unset (OSMesa needs no
// display), its PNGs decoded and searched for the ball. Bad input must exit 2 with a clear
// message and leave no file behind.
#include <render/canvas_renderer.hpp>
#include <render/plot_renderer.hpp>
#include <view/view_transform.hpp>

#include <core/motion.hpp>
#include <io/scene_file.hpp>

// The one stb_image implementation of the cli_tests executable: PNG decoding for the checks.
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace mp {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int exit_code = -1;
    std::string err;
};

class RenderCommand : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "motionpath-render-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir = pattern;
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir, ec);
    }

    // Runs the built binary with DISPLAY removed from its environment.
    CliRun run(const std::vector<std::string>& args) const {
        const fs::path err_file = dir / "stderr.txt";
        std::string command = "env -u DISPLAY '" MOTIONPATH_BINARY "' render";
        for (const std::string& a : args)
            command += " '" + a + "'";
        command += " 2> '" + err_file.string() + "' > /dev/null";
        const int status = std::system(command.c_str());
        CliRun r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        std::ifstream in(err_file);
        std::stringstream s;
        s << in.rdbuf();
        r.err = s.str();
        fs::remove(err_file);
        return r;
    }

    fs::path write_scene(const Scene& scene, const std::string& name = "scene.json") const {
        const fs::path p = dir / name;
        const Status s = write_scene_file(p, scene);
        EXPECT_TRUE(s) << s.error().describe();
        return p;
    }

    std::vector<std::string> files_in(const fs::path& d) const {
        std::vector<std::string> names;
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(d, ec))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir;
};

Scene sine_scene(double duration) {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{-230, 115}, {-60, 290}, {140, 175}, {305, 330}, {420, 150}};
    s.motion.spans.front().kind = ProfileKind::sine;
    s.motion.set_duration(duration);
    return s;
}

struct Png {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

std::optional<Png> load_png(const fs::path& p) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(p.c_str(), &w, &h, &n, 3);
    if (!data) return std::nullopt;
    Png png{w, h, std::vector<unsigned char>(data, data + static_cast<std::size_t>(w) * h * 3)};
    stbi_image_free(data);
    return png;
}

// Centroid of the pixels within `threshold` (max channel difference) of the ball's colour, in
// the columns [0, max_x). The ball is drawn last and is the only thing of its colour on the
// canvas, so the centroid is its centre up to the anti-aliased rim's symmetry.
std::optional<glm::dvec2> find_ball(const Png& png, int max_x, int threshold = 12) {
    const CanvasStyle style;
    const int r = static_cast<int>(std::lround(style.ball.r * 255));
    const int g = static_cast<int>(std::lround(style.ball.g * 255));
    const int b = static_cast<int>(std::lround(style.ball.b * 255));
    glm::dvec2 sum{0.0};
    int count = 0;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < std::min(max_x, png.width); ++x) {
            const unsigned char* p = &png.rgb[(static_cast<std::size_t>(y) * png.width + x) * 3];
            if (std::abs(p[0] - r) <= threshold && std::abs(p[1] - g) <= threshold &&
                std::abs(p[2] - b) <= threshold) {
                sum += glm::dvec2(x + 0.5, y + 0.5);
                ++count;
            }
        }
    if (count < 20) return std::nullopt; // a 9 px disc has ~200 solid pixels
    return sum / double(count);
}

// The CLI frames the scene with ViewTransform::fit over scene_bounds (docs/rendering.md).
ViewTransform cli_view(const Scene& scene, const Motion& motion, glm::dvec2 canvas) {
    const SceneBounds b = scene_bounds(scene, motion.curve(), CanvasStyle{}.tangent_scale);
    return ViewTransform::fit(b.lo, b.hi, canvas);
}

TEST_F(RenderCommand, FrameSequenceHasTheRightCountAndTheBallMovesForward) {
    const Scene scene = sine_scene(2.0);
    const fs::path scene_file = write_scene(scene);
    const fs::path out = dir / "frames";
    const CliRun r =
        run({scene_file.string(), "--out-dir", out.string(), "--fps", "12", "--size", "480x320"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("render: frame 25/25"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("wrote 25 frames"), std::string::npos) << r.err;

    // Frames n = 0 .. floor(2 s x 12 fps) = 24, named frame_0000 .. frame_0024, nothing else.
    std::vector<std::string> expected;
    for (int i = 0; i <= 24; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        expected.push_back(name);
    }
    ASSERT_EQ(files_in(out), expected);

    const Motion motion(scene);
    const ViewTransform view = cli_view(scene, motion, {480, 320});
    // Distance along the path of the curve point nearest to a pixel position.
    std::vector<std::pair<glm::dvec2, double>> dense;
    for (int i = 0; i <= 4000; ++i) {
        const MotionSample m = motion.at(i / 4000.0);
        dense.push_back({view.to_pixels(m.position), m.s * motion.length()});
    }
    double previous = -1.0;
    for (int i = 0; i <= 24; ++i) {
        const auto png = load_png(out / expected[static_cast<std::size_t>(i)]);
        ASSERT_TRUE(png) << expected[static_cast<std::size_t>(i)];
        ASSERT_EQ(png->width, 480);
        ASSERT_EQ(png->height, 320);
        const auto ball = find_ball(*png, 480);
        ASSERT_TRUE(ball) << "no ball in frame " << i;
        // Frame i is at i / 12 s, t = (i / 12) / 2: the first at 0, the last (24) at 1.
        const glm::dvec2 expected_px = view.to_pixels(motion.at(i / 12.0 / 2.0).position);
        EXPECT_LT(glm::distance(*ball, expected_px), 1.0) << "frame " << i;
        double best = 1e300, along = 0.0;
        for (const auto& [p, s] : dense)
            if (const double d = glm::distance(p, *ball); d < best) {
                best = d;
                along = s;
            }
        EXPECT_GT(along, previous) << "the ball went backwards at frame " << i;
        previous = along;
    }
    EXPECT_NEAR(previous, motion.length(), 2.0 / view.pixels_per_unit) << "last frame at the end";
}

TEST_F(RenderCommand, FramesAreZeroToFloorOfDurationTimesFps) {
    const fs::path scene_file = write_scene(sine_scene(0.1));
    const fs::path out = dir / "one";
    const CliRun r =
        run({scene_file.string(), "--out-dir", out.string(), "--fps", "2", "--size", "64x48"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // floor(0.1 x 2) = 0 -> frame 0 only, at 0 s.
    EXPECT_EQ(files_in(out), std::vector<std::string>{"frame_0000.png"});

    const fs::path scene2 = write_scene(sine_scene(0.7), "short.json");
    const fs::path out2 = dir / "two";
    ASSERT_EQ(run({scene2.string(), "--out-dir", out2.string(), "--fps", "3", "--size", "64x48"})
                  .exit_code,
              0);
    EXPECT_EQ(files_in(out2).size(), 3u) << "frames 0 .. floor(2.1) = 2";
}

TEST_F(RenderCommand, SingleFrameAtTAndDefaultSize) {
    const Scene scene = sine_scene(3.0);
    const fs::path scene_file = write_scene(scene);
    const fs::path out = dir / "still.png";
    const CliRun r = run({scene_file.string(), "--out", out.string(), "--t", "0.3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto png = load_png(out);
    ASSERT_TRUE(png);
    EXPECT_EQ(png->width, 800);
    EXPECT_EQ(png->height, 600);
    const Motion motion(scene);
    const ViewTransform view = cli_view(scene, motion, {800, 600});
    const auto ball = find_ball(*png, 800);
    ASSERT_TRUE(ball);
    EXPECT_LT(glm::distance(*ball, view.to_pixels(motion.at(0.3).position)), 1.0);
    EXPECT_EQ(files_in(dir), (std::vector<std::string>{"scene.json", "still.png"}))
        << "no temp files";
}

TEST_F(RenderCommand, PlotSitsBesideTheCanvas) {
    const Scene scene = sine_scene(3.0);
    const fs::path scene_file = write_scene(scene);
    const fs::path out = dir / "plot.png";
    const CliRun r = run(
        {scene_file.string(), "--out", out.string(), "--t", "0.6", "--plot", "--size", "1000x600"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto png = load_png(out);
    ASSERT_TRUE(png);
    // Canvas: the left 65% (650 px), framed on its own; the ball is there.
    const Motion motion(scene);
    const ViewTransform view = cli_view(scene, motion, {650, 600});
    const auto ball = find_ball(*png, 650);
    ASSERT_TRUE(ball);
    EXPECT_LT(glm::distance(*ball, view.to_pixels(motion.at(0.6).position)), 1.0);
    // Plots: the right 35%, with the cursor (ball colour) at t = 0.6 in both.
    const PlotSeries series = PlotSeries::compute(motion);
    for (const PlotKind kind : {PlotKind::velocity, PlotKind::distance}) {
        const PlotLayout l = plot_layout(kind, {350, 600}, series);
        const int x = 650 + static_cast<int>(std::floor(l.to_pixels(0.6, 0.0).x));
        const int y = static_cast<int>(l.lo.y + 0.2 * (l.hi.y - l.lo.y));
        const PlotStyle style;
        const unsigned char* px = &png->rgb[(static_cast<std::size_t>(y) * png->width + x) * 3];
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(px[c], std::lround(style.cursor[c] * 255), 2)
                << "cursor column, channel " << c;
    }
}

// ---- Bad input: exit 2, a message naming the problem, nothing left behind
// ------------------------

TEST_F(RenderCommand, BadSceneFilesExitTwoAndCreateNothing) {
    const fs::path out = dir / "frames";
    CliRun r = run({(dir / "missing.json").string(), "--out-dir", out.string(), "--fps", "10"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "the output directory must not be created for a bad scene";

    const fs::path bad = dir / "bad.json";
    std::ofstream(bad)
        << R"({"version": 1, "curve": {"kind": "spiral", "points": []}, "motion": {"profile": "sine"}})";
    r = run({bad.string(), "--out", (dir / "x.png").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/curve/kind"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST_F(RenderCommand, BadSizesTimesAndUsageExitTwo) {
    const fs::path scene_file = write_scene(sine_scene(1.0));
    const fs::path out = dir / "frames";
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--out-dir", out.string(), "--fps", "10", "--size", "0x600"},
         "--size: width and height must be between 1 and 8192"},
        {{"--out-dir", out.string(), "--fps", "10", "--size", "100000x600"}, "got 100000x600"},
        {{"--out-dir", out.string(), "--fps", "10", "--size", "800x0"}, "got 800x0"},
        {{"--out-dir", out.string(), "--fps", "10", "--size", "big"}, "expected WIDTHxHEIGHT"},
        {{"--out", (dir / "a.png").string(), "--t", "1.5"},
         "--t: expected a normalized time in [0, 1], got '1.5'"},
        {{"--out", (dir / "a.png").string(), "--t", "nan"}, "--t: expected"},
        {{"--out", (dir / "a.png").string(), "--t", "0.5x"}, "--t: expected"},
        {{"--out-dir", out.string()}, "--out-dir needs --fps"},
        {{"--out-dir", out.string(), "--fps", "0"}, "--fps: expected"},
        {{"--out", (dir / "a.png").string(), "--out-dir", out.string()}, "exactly one of"},
        {{"--out", (dir / "a.png").string(), "--frobnicate"}, "--frobnicate: unknown option"},
        {{"--out", (dir / "a.png").string(), "--plot", "--size", "100x100"}, "--plot needs a size"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{scene_file.string()};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const CliRun r = run(args);
        EXPECT_EQ(r.exit_code, 2) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected '" << c.message << "' in: " << r.err;
        EXPECT_EQ(files_in(dir), std::vector<std::string>{"scene.json"}) << c.message;
    }
}

TEST_F(RenderCommand, UnwritableOutputsExitTwo) {
    const fs::path scene_file = write_scene(sine_scene(1.0));
    // A directory that cannot be written, even by root.
    CliRun r = run({scene_file.string(), "--out-dir", "/proc", "--fps", "5", "--size", "32x32"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--out-dir /proc: not writable"), std::string::npos) << r.err;
    // A directory that cannot be created: its parent is a file.
    std::ofstream(dir / "file.txt") << "not a directory";
    r = run(
        {scene_file.string(), "--out-dir", (dir / "file.txt" / "frames").string(), "--fps", "5"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cannot create directory"), std::string::npos) << r.err;
    r = run({scene_file.string(), "--out", (dir / "nowhere" / "a.png").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "nowhere"));
    if (::geteuid() != 0) { // permissions bind everyone but root
        const fs::path locked = dir / "locked";
        fs::create_directory(locked);
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
        r = run(
            {scene_file.string(), "--out-dir", locked.string(), "--fps", "5", "--size", "32x32"});
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
    }
}

TEST_F(RenderCommand, AFailureMidwayRemovesTheFramesThisRunWrote) {
    const fs::path scene_file = write_scene(sine_scene(2.0));
    const fs::path out = dir / "frames";
    fs::create_directory(out);
    // frame_0009.png is a directory: renaming the finished frame over it fails halfway through.
    fs::create_directory(out / "frame_0009.png");
    const CliRun r =
        run({scene_file.string(), "--out-dir", out.string(), "--fps", "10", "--size", "64x48"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("frame_0009.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("removed the frames written by this run"), std::string::npos) << r.err;
    // Only what was there before: no frames, no temporaries.
    EXPECT_EQ(files_in(out), std::vector<std::string>{"frame_0009.png"});
}

TEST_F(RenderCommand, MissingOutputDirectoriesAreCreatedAndRemovedAgainOnFailure) {
    const fs::path scene_file = write_scene(sine_scene(2.0));
    const fs::path out = dir / "new" / "frames";
    const CliRun ok =
        run({scene_file.string(), "--out-dir", out.string(), "--fps", "2", "--size", "32x32"});
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_EQ(files_in(out).size(), 5u) << "both missing levels were created (frames 0 .. 4)";

    // "late" can be created, the next level cannot (a name longer than NAME_MAX): the run fails
    // and removes "late" again.
    const fs::path too_long = dir / "late" / std::string(300, 'x');
    const CliRun r = run({scene_file.string(), "--out-dir", too_long.string(), "--fps", "2"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cannot create directory"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "late"));
}

} // namespace
} // namespace mp
