// Scene files: exact round trips (hand-picked awkward values and seeded random scenes), the
// derived trapezoid parameter, defaults, limits, and the atomic save (including a writer killed
// with SIGKILL in the middle of saving).
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mp {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path = fs::temp_directory_path() /
                 ("motionpath-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~TempDir() { fs::remove_all(m_path); }
    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

// Bitwise equality of every double (operator== would let -0.0 pass for 0.0).
void expect_bitwise_equal(const Scene& a, const Scene& b) {
    ASSERT_EQ(a, b);
    auto same = [](double x, double y) {
        return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
    };
    for (std::size_t i = 0; i < a.curve.points.size(); ++i) {
        EXPECT_TRUE(same(a.curve.points[i].x, b.curve.points[i].x)) << i;
        EXPECT_TRUE(same(a.curve.points[i].y, b.curve.points[i].y)) << i;
    }
    for (std::size_t i = 0; i < a.curve.tangents.size(); ++i) {
        EXPECT_TRUE(same(a.curve.tangents[i].x, b.curve.tangents[i].x)) << i;
        EXPECT_TRUE(same(a.curve.tangents[i].y, b.curve.tangents[i].y)) << i;
    }
    EXPECT_TRUE(same(a.motion.spans.front().trapezoid.v, b.motion.spans.front().trapezoid.v));
}

Scene awkward_scene() {
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    scene.curve.points = {{0.1 + 0.2, 1.0 / 3.0},
                          {-0.0, 5e-324},
                          {1e12, -1e12},
                          {123456789.123456789, 2.0 / 7.0},
                          {std::nextafter(1.0, 2.0), 1e-300}};
    scene.curve.tangents = {{1.0, -1.0}, {0.5, 0.25}}; // kept although catmull-rom ignores them
    scene.curve.alpha = 0.7071067811865476;
    scene.motion.spans.front().kind = ProfileKind::sine_constant;
    scene.motion.spans.front().sine_constant = {0.1 + 0.2, 2.0 / 3.0};
    scene.motion.spans.front().trapezoid =
        solve_trapezoid(0.3, 1.0 / 3.0 + 0.5, 0.0, TrapezoidParameter::v).value();
    scene.motion.spans.front().derived = TrapezoidParameter::v;
    scene.motion.set_duration(2.718281828459045);
    scene.motion.arc_length = {ArcLengthMethod::table, 0.0125};
    return scene;
}

TEST(SceneJson, AwkwardValuesRoundTripExactly) {
    const Scene scene = awkward_scene();
    ASSERT_TRUE(validate(scene));
    const Expected<Scene> back = parse_scene(scene_to_json(scene), "awkward");
    ASSERT_TRUE(back) << back.error().describe();
    expect_bitwise_equal(scene, *back);
    // And the text is a fixed point: writing what was read gives the same bytes.
    EXPECT_EQ(scene_to_json(*back), scene_to_json(scene));
}

Scene random_scene(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> kind(0, 3), profile(0, 3), which(0, 2), count(0, 40);
    std::uniform_real_distribution<double> unit(0.0, 1.0), exponent(-300.0, 12.0);
    auto coordinate = [&] {
        // Any magnitude from 1e-300 to the limit, either sign, full 53-bit mantissas.
        const double x = std::pow(10.0, exponent(rng)) * unit(rng);
        return (unit(rng) < 0.5 ? -x : x);
    };
    Scene scene;
    scene.curve.kind = static_cast<CurveKind>(kind(rng));
    const int n = 4 + count(rng);
    for (int i = 0; i < n; ++i)
        scene.curve.points.emplace_back(coordinate(), coordinate());
    if (scene.curve.kind == CurveKind::hermite || unit(rng) < 0.3)
        for (int i = 0; i < n; ++i)
            scene.curve.tangents.emplace_back(coordinate(), coordinate());
    scene.curve.alpha = unit(rng);
    TimingFunction& timing = scene.motion.spans.front();
    timing.kind = static_cast<ProfileKind>(profile(rng));
    double k1 = unit(rng), k2 = unit(rng);
    if (k1 > k2) std::swap(k1, k2);
    timing.sine_constant = {k1, k2};
    double t1 = unit(rng), t2 = unit(rng);
    if (t1 > t2) std::swap(t1, t2);
    const TrapezoidProfile from_times = solve_trapezoid(t1, t2, 0.0, TrapezoidParameter::v).value();
    timing.derived = static_cast<TrapezoidParameter>(which(rng));
    // Re-derive the chosen parameter so the triple is what the editor would hold.
    const Expected<TrapezoidProfile> p =
        solve_trapezoid(from_times.t1, from_times.t2, from_times.v, timing.derived);
    timing.trapezoid = p ? *p : from_times;
    scene.motion.set_duration(1e-3 + 100.0 * unit(rng));
    scene.motion.arc_length = {unit(rng) < 0.5 ? ArcLengthMethod::exact : ArcLengthMethod::table,
                               min_resolution + unit(rng) * (max_resolution - min_resolution)};
    return scene;
}

TEST(SceneJson, RandomScenesRoundTripExactly) {
    std::mt19937_64 rng(0x5eed'2026);
    for (int i = 0; i < 300; ++i) {
        const Scene scene = random_scene(rng);
        ASSERT_TRUE(validate(scene)) << i << ": " << validate(scene).error().describe();
        const Expected<Scene> back = parse_scene(scene_to_json(scene), "random");
        ASSERT_TRUE(back) << i << ": " << back.error().describe();
        expect_bitwise_equal(scene, *back);
    }
}

std::string scene_text(const std::string& motion) {
    return R"({"version": 1, "curve": {"kind": "linear", "points": [[100, 200], [300, 400]]},
               "motion": )" +
           motion + "}";
}

TEST(SceneJson, TwoTrapezoidParametersDeriveTheThird) {
    const Expected<Scene> v = parse_scene(scene_text(R"({"profile": "trapezoid", "t1": 0.2,
                                                        "t2": 0.8})"));
    ASSERT_TRUE(v) << v.error().describe();
    EXPECT_DOUBLE_EQ(v->motion.spans.front().trapezoid.v, 1.25); // eq. 17
    EXPECT_EQ(v->motion.spans.front().derived, TrapezoidParameter::v);

    const Expected<Scene> t2 = parse_scene(scene_text(R"({"profile": "trapezoid", "t1": 0.2,
                                                         "v": 1.25})"));
    ASSERT_TRUE(t2) << t2.error().describe();
    EXPECT_NEAR(t2->motion.spans.front().trapezoid.t2, 0.8, 1e-15); // eq. 16
    EXPECT_EQ(t2->motion.spans.front().derived, TrapezoidParameter::t2);

    const Expected<Scene> t1 = parse_scene(scene_text(R"({"profile": "trapezoid", "t2": 0.8,
                                                         "v": 1.25, "derived": "t1"})"));
    ASSERT_TRUE(t1) << t1.error().describe();
    EXPECT_NEAR(t1->motion.spans.front().trapezoid.t1, 0.2, 1e-15); // eq. 15
    EXPECT_EQ(t1->motion.spans.front().derived, TrapezoidParameter::t1);
}

TEST(SceneJson, AllThreeTrapezoidParametersAreKeptWhenConsistent) {
    const Expected<Scene> s = parse_scene(scene_text(R"({"profile": "trapezoid", "t1": 0.2,
        "t2": 0.8, "v": 1.2500000001, "derived": "t2"})"));
    ASSERT_TRUE(s) << s.error().describe();
    EXPECT_EQ(s->motion.spans.front().trapezoid.v,
              1.2500000001); // within 1e-9 of eq. 14: kept as is
    EXPECT_EQ(s->motion.spans.front().derived, TrapezoidParameter::t2);
    // s(1) = 1 regardless (the evaluation normalizes by the eq. 13 area).
    EXPECT_EQ(evaluate(s->motion.spans.front(), 1.0).s, 1.0);
}

TEST(SceneJson, FieldsAProfileDoesNotUseMayBeAbsent) {
    const Expected<Scene> s = parse_scene(scene_text(R"({"profile": "sine"})"));
    ASSERT_TRUE(s) << s.error().describe();
    const Scene defaults;
    EXPECT_EQ(s->motion.spans.front().kind, ProfileKind::sine);
    EXPECT_EQ(s->motion.spans.front().sine_constant, defaults.motion.spans.front().sine_constant);
    EXPECT_EQ(s->motion.spans.front().trapezoid, defaults.motion.spans.front().trapezoid);
    EXPECT_EQ(s->motion.duration(), defaults.motion.duration());
    EXPECT_EQ(s->motion.arc_length, defaults.motion.arc_length);
    EXPECT_EQ(s->curve.alpha, 0.5);
    EXPECT_TRUE(s->curve.tangents.empty());
}

TEST(SceneJson, IntegersAreNumbers) {
    const Expected<Scene> s = parse_scene(scene_text(R"({"profile": "linear", "duration": 4})"));
    ASSERT_TRUE(s) << s.error().describe();
    EXPECT_EQ(s->curve.points[1], glm::dvec2(300.0, 400.0));
    EXPECT_EQ(s->motion.duration(), 4.0);
}

TEST(SceneJson, OverflowIsReportedAtItsPath) {
    const Expected<Scene> s = parse_scene(
        R"({"version": 1, "curve": {"kind": "linear", "points": [[0, 0], [1, 2]]},
            "motion": {"profile": "sine", "arc_length": {"resolution": 1e400}}})",
        "big.json");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().file, "big.json");
    EXPECT_EQ(s.error().field, "/motion/arc_length/resolution");
    // Keys that need escaping in a JSON pointer.
    const Expected<Scene> odd = parse_scene(R"({"version": 1, "a/b~c": [1, 2, -1e500]})");
    ASSERT_FALSE(odd);
    EXPECT_EQ(odd.error().field, "/a~1b~0c/2");
}

TEST(SceneJson, TooManyPointsIsRefusedWithTheLimit) {
    std::string text = R"({"version": 1, "curve": {"kind": "linear", "points": [)";
    for (std::size_t i = 0; i <= max_control_points; ++i)
        text += i ? ",[1,2]" : "[1,2]";
    text += R"(]}, "motion": {"profile": "sine"}})";
    const Expected<Scene> s = parse_scene(text, "many.json");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().describe(),
              "many.json: /curve/points: has 100001 points, more than the limit of 100000");
}

TEST(SceneJson, IncompleteCurvesOnlyWhenAsked) {
    const std::string text = R"({"version": 1, "curve": {"kind": "bezier", "points": [[1, 2]]},
                                 "motion": {"profile": "sine"}})";
    EXPECT_FALSE(parse_scene(text, "draft.json"));
    const Expected<Scene> s = parse_scene(text, "draft.json", SceneReadOptions{false});
    ASSERT_TRUE(s) << s.error().describe();
    EXPECT_EQ(s->curve.points.size(), 1u);
}

TEST(SceneJson, FileRoundTripLeavesNoTemporaryFiles) {
    TempDir dir;
    const fs::path path = dir.path() / "scene.json";
    const Scene scene = awkward_scene();
    const Status saved = write_scene_file(path, scene);
    ASSERT_TRUE(saved) << saved.error().describe();
    const Expected<Scene> back = read_scene_file(path);
    ASSERT_TRUE(back) << back.error().describe();
    expect_bitwise_equal(scene, *back);
    int files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path()))
        ++files;
    EXPECT_EQ(files, 1);
}

TEST(SceneJson, SavingKeepsThePermissionsOfTheFileItReplaces) {
    TempDir dir;
    const fs::path path = dir.path() / "private.json";
    ASSERT_TRUE(write_scene_file(path, awkward_scene()));
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    ASSERT_TRUE(write_scene_file(path, Scene{}));
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(SceneJson, IoErrorsNameTheFileAndTheReason) {
    TempDir dir;
    const fs::path missing = dir.path() / "no" / "such" / "scene.json";
    const Status saved = write_scene_file(missing, Scene{});
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().file, missing.string());
    EXPECT_NE(saved.error().message.find("No such file or directory"), std::string::npos)
        << saved.error().message;

    const Expected<Scene> read = read_scene_file(dir.path() / "absent.json");
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().message, "cannot open: No such file or directory");

    const Expected<Scene> folder = read_scene_file(dir.path());
    ASSERT_FALSE(folder);
    EXPECT_EQ(folder.error().message, "is a directory, not a regular file");
}

// A scene big enough (a few MB) that a save takes long enough to be interrupted.
Scene big_scene(double offset) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    for (int i = 0; i < 60000; ++i)
        scene.curve.points.emplace_back(offset + i * 0.123456789012345, i / 3.0 - offset);
    return scene;
}

TEST(SceneJson, AWriterKilledMidSaveLeavesTheOldFileIntact) {
    TempDir dir;
    const fs::path path = dir.path() / "scene.json";
    const Scene first = big_scene(1.0), second = big_scene(2.0);
    ASSERT_TRUE(write_scene_file(path, first));
    for (int round = 0; round < 3; ++round) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            // Save alternately until killed; never returns to the test runner.
            for (int i = 0;; ++i)
                (void)write_scene_file(path, i % 2 ? first : second);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(15 + 30 * round));
        ASSERT_EQ(::kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status));
        // Whatever moment the kill hit, the file is one of the two complete scenes.
        const Expected<Scene> now = read_scene_file(path);
        ASSERT_TRUE(now) << "round " << round << ": " << now.error().describe();
        EXPECT_TRUE(*now == first || *now == second) << "round " << round;
    }
}

} // namespace
} // namespace mp
