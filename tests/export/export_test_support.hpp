// Shared by the export tests: the test scene set, temporary directories, and running the real
// consumers (chromium, ffmpeg) as child processes.
#pragma once

#include <core/scene.hpp>
#include <export/format_evaluators.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mp::test {

struct NamedScene {
    std::string name;
    Scene scene;
};

// A path in the source tree (MOTIONPATH_SOURCE_DIR).
std::string source_path_of(const std::string& relative);
// assets/scenes/NAME.json from the source tree (asserts it reads).
Scene asset_scene(const std::string& name);
// Every curve kind (the four asset scenes) with every profile: 16 scenes, durations 2-4 s.
std::vector<NamedScene> export_test_scenes();
// The version 2 keyed scenes of tests/data/keyed_export (one per curve kind: cubic-bezier with
// overshoot and the flat-x (1, 0, 0, 1), min-jerk, presets, holds, reversals, point and smooth
// keys), read through the scene reader; each is exported at its own fps.
std::vector<NamedScene> keyed_export_scenes();

// Checks the positions a consumer played against the key frames (the frames that fall on a key
// time, in the export framing: 800x600 at the scene's fps; the ball's place there comes from the
// key's place alone, not from the timing) within tolerance_px, and that every hold (a span
// between two keys at the same place) stays within 0.05 px. Returns the worst key-frame error.
double check_key_frames(const std::string& what, const Scene& scene,
                        const exporting::Positions& played, double tolerance_px);

// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

// The program's full path when it is on PATH.
std::optional<std::string> find_program(const std::string& name);
// Runs `command` with /bin/sh, returns its stdout; exit_code receives the exit status.
std::string run_shell(const std::string& command, int& exit_code);

double max_distance(const exporting::Positions& a, const exporting::Positions& b);

} // namespace mp::test
