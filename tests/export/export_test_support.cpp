#include "export_test_support.hpp"

#include <core/motion.hpp>
#include <core/scene_json.hpp>
#include <export/export_framing.hpp>
#include <io/scene_file.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace mp::test {

std::string source_path_of(const std::string& relative) {
    return std::string(MOTIONPATH_SOURCE_DIR) + "/" + relative;
}

Scene asset_scene(const std::string& name) {
    const auto scene =
        read_scene_file(std::string(MOTIONPATH_SOURCE_DIR) + "/assets/scenes/" + name + ".json");
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().describe());
    return scene ? *scene : Scene{};
}

std::vector<NamedScene> export_test_scenes() {
    std::vector<NamedScene> out;
    const std::array<std::string, 4> curves{"linear", "catmull-rom", "bezier", "hermite"};
    const std::array<ProfileKind, 4> profiles{ProfileKind::linear, ProfileKind::sine,
                                              ProfileKind::sine_constant, ProfileKind::trapezoid};
    for (std::size_t c = 0; c < curves.size(); ++c)
        for (std::size_t p = 0; p < profiles.size(); ++p) {
            Scene s = asset_scene(curves[c]);
            s.motion.spans.front().kind = profiles[p];
            s.motion.spans.front().sine_constant = {0.3, 0.65};
            s.motion.spans.front().trapezoid = {0.25, 0.7, 2.0 / (1.0 + 0.7 - 0.25)};
            s.motion.set_duration(2.0 + 0.5 * static_cast<double>((c + p) % 5));
            out.push_back({curves[c] + "/" + std::string(to_string(profiles[p])), s});
        }
    return out;
}

std::vector<NamedScene> keyed_export_scenes() {
    std::vector<NamedScene> out;
    const std::filesystem::path dir = source_path_of("tests/data/keyed_export");
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
        const auto scene = read_scene_file(file.string());
        EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().describe());
        if (scene) out.push_back({file.stem().string(), *scene});
    }
    EXPECT_GE(out.size(), 4u) << "tests/data/keyed_export holds the keyed scene set";
    return out;
}

namespace {

// A frame that falls on a key time and where the ball must be then, computed from the key's
// place alone (a point key: that control point; a fraction: the arc-length lookup), not from
// the timing.
struct KeyFrame {
    long frame;
    glm::dvec2 pixel;
};

// The key frames of `scene` in the export framing at the scene's fps: the keys whose time is a
// whole frame.
std::vector<KeyFrame> key_frames_of(const Scene& scene, int width, int height) {
    const Motion motion(scene);
    const double fps = scene.motion.fps;
    const exporting::ExportFraming framing =
        exporting::frame_export(scene, motion, width, height, fps);
    std::vector<KeyFrame> out;
    for (const Key& key : scene.motion.keys) {
        const double n = std::round(key.time * fps);
        if (std::abs(n - key.time * fps) > 1e-9) continue;
        const glm::dvec2 place =
            key.place.point ? scene.curve.points[static_cast<std::size_t>(*key.place.point)]
                            : motion.curve().position(motion.arc_length().param_at_distance(
                                  key.place.fraction * motion.length()));
        out.push_back({static_cast<long>(n), framing.to_pixels(place)});
    }
    return out;
}

} // namespace

double check_key_frames(const std::string& what, const Scene& scene,
                        const exporting::Positions& played, double tolerance_px) {
    const std::vector<KeyFrame> frames = key_frames_of(scene, 800, 600);
    EXPECT_GE(frames.size(), scene.motion.keys.size()) << what << ": every key is on a frame";
    double worst = 0.0;
    for (const KeyFrame& k : frames) {
        if (k.frame >= static_cast<long>(played.size())) {
            ADD_FAILURE() << what << ": no frame " << k.frame;
            continue;
        }
        const double e = glm::length(played[static_cast<std::size_t>(k.frame)] - k.pixel);
        EXPECT_LE(e, tolerance_px) << what << ": key frame " << k.frame;
        worst = std::max(worst, e);
    }
    // A hold: the ball stays on one pixel for every frame between its two keys.
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
        if (glm::length(frames[i].pixel - frames[i + 1].pixel) > 1e-9) continue;
        for (long n = frames[i].frame; n <= frames[i + 1].frame; ++n)
            EXPECT_LT(glm::length(played[static_cast<std::size_t>(n)] -
                                  played[static_cast<std::size_t>(frames[i].frame)]),
                      0.05)
                << what << ": hold from frame " << frames[i].frame << ", frame " << n;
    }
    return worst;
}

TempDir::TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "motionpath-export-XXXXXX").string();
    const char* made = ::mkdtemp(pattern.data());
    EXPECT_NE(made, nullptr);
    m_path = pattern;
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
}

std::optional<std::string> find_program(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string full = dir + "/" + name;
        if (!dir.empty() && ::access(full.c_str(), X_OK) == 0) return full;
    }
    return {};
}

std::string run_shell(const std::string& command, int& exit_code) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) {
        exit_code = -1;
        return out;
    }
    std::array<char, 65536> buf;
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
        out.append(buf.data(), n);
    const int status = ::pclose(pipe);
    exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return out;
}

double max_distance(const exporting::Positions& a, const exporting::Positions& b) {
    EXPECT_EQ(a.size(), b.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        worst = std::max(worst, glm::length(a[i] - b[i]));
    return worst;
}

} // namespace mp::test
