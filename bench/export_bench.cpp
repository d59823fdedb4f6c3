// Export time of a 10 s motion at 60 fps (601 frames, the demo curve, 800x600) per format,
// through the call `motionpath export` makes minus the file write: the key fit, the writer and
// our evaluator of every frame (which is most of the cost of the keyed formats).
//   build/<dir>/bench/export_bench --benchmark_min_time=0.5
#include "core/scene_json.hpp"
#include "export/export_motion.hpp"
#include "io/scene_file.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>
#include <string>

namespace {

// The demo scene, found from this file's path (which ccache's base_dir may make relative to the
// build directory, so relative paths are tried from the working directory too).
std::optional<mp::Scene> ten_second_scene() {
    const std::filesystem::path repo = std::filesystem::path(__FILE__).parent_path().parent_path();
    for (const std::filesystem::path& root :
         {repo, std::filesystem::path("."), std::filesystem::path("build/release") / repo}) {
        auto scene = mp::read_scene_file(root / "assets" / "scenes" / "demo.json");
        if (!scene) continue;
        mp::Scene s = *scene;
        s.motion.set_duration(10.0);
        return s;
    }
    return {};
}

void BM_Export(benchmark::State& state) {
    const auto format = static_cast<mp::exporting::ExportFormat>(state.range(0));
    const auto scene = ten_second_scene();
    if (!scene) {
        state.SkipWithError(
            "assets/scenes/demo.json not found: run from the repository or build dir");
        return;
    }
    mp::exporting::ExportOptions o;
    o.format = format;
    o.fps = 60.0;
    std::size_t keys = 0;
    for (auto _ : state) {
        auto r = mp::exporting::export_motion(*scene, o);
        keys = r ? r->keys : 0;
        benchmark::DoNotOptimize(r);
    }
    state.SetLabel(std::string(mp::exporting::to_string(format)) + ", " + std::to_string(keys) +
                   " keys");
}
BENCHMARK(BM_Export)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

} // namespace
