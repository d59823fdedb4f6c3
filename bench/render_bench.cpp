// Headless rendering throughput (issue 4): frames/s of `motionpath render --out-dir` at 800x600
// for a 300-frame motion (10 s at 30 fps), run in-process through the same command function the
// binary calls, plus its two halves on their own: drawing + read-back, and PNG encoding.
//
//   cmake --build build/<dir> -j2 --target render_bench
//   build/<dir>/bench/render_bench --benchmark_counters_tabular=true
//
// Reports, never asserts. Fixed scenes (the random walk is seeded); one warm-up frame before
// timing.
#include <cli/cli.hpp>
#include <cli/png_writer.hpp>
#include <render/canvas_renderer.hpp>
#include <render/offscreen_osmesa.hpp>

#include <core/motion.hpp>
#include <io/scene_file.hpp>

#include "random_walk_scene.hpp"

#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

mp::Scene bench_scene() {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::catmull_rom;
    s.curve.points = {{120, 340}, {260, 420}, {410, 300}, {530, 380},
                      {600, 200}, {700, 260}, {720, 120}, {650, 90}};
    s.motion.spans.front().kind = mp::ProfileKind::sine_constant;
    s.motion.spans.front().sine_constant = {0.2, 0.7};
    s.motion.set_duration(10.0);
    return s;
}

fs::path temp_dir() {
    std::string pattern = (fs::temp_directory_path() / "motionpath-bench-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) return {};
    return pattern;
}

// The whole command: 300 frames, PNG encoding on the frame writer's threads.
void render_out_dir(benchmark::State& state, bool plot) {
    const fs::path dir = temp_dir();
    const fs::path scene = dir / "scene.json";
    if (!mp::write_scene_file(scene, bench_scene())) {
        state.SkipWithError("cannot write the scene");
        return;
    }
    const std::string scene_arg = scene.string(), out_arg = (dir / "frames").string();
    std::vector<std::string_view> args{"render", scene_arg, "--out-dir", out_arg,
                                       "--fps",  "30",      "--size",    "800x600"};
    if (plot) args.push_back("--plot");
    long frames = 0;
    for (auto _ : state) {
        std::ostringstream out, err;
        if (mp::cli::run(args, out, err) != 0) {
            state.SkipWithError(err.str().c_str());
            break;
        }
        frames += 300;
    }
    state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
    std::error_code ec;
    fs::remove_all(dir, ec);
}

void BM_RenderOutDir300Frames(benchmark::State& state) {
    render_out_dir(state, false);
}
void BM_RenderOutDir300FramesWithPlot(benchmark::State& state) {
    render_out_dir(state, true);
}

// One frame drawn and read back, no PNG: the render thread's share of a frame.
void BM_DrawAndReadBack(benchmark::State& state) {
    auto ctx = mp::OffscreenContext::create(800, 600);
    if (!ctx) {
        state.SkipWithError(ctx.error().message.c_str());
        return;
    }
    auto renderer = mp::CanvasRenderer::create();
    const mp::Scene scene = bench_scene();
    const mp::Motion motion(scene);
    const mp::SceneBounds b = mp::scene_bounds(scene, motion.curve());
    const mp::ViewTransform view = mp::ViewTransform::fit(b.lo, b.hi, {800, 600});
    mp::CanvasFrame frame;
    frame.scene = &scene;
    frame.motion = &motion;
    std::vector<std::uint8_t> rgba;
    renderer->draw(frame, view, {});
    ctx.value()->read_rgba(rgba); // warm-up: shader compile on first use
    int i = 0;
    for (auto _ : state) {
        frame.t = (i++ % 300) / 299.0;
        renderer->draw(frame, view, {});
        ctx.value()->read_rgba(rgba);
        benchmark::DoNotOptimize(rgba.data());
    }
    state.counters["frames/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// Canvas draws (1280x800) of `scene` fitted to the view during playback, its middle point
// selected, glFinish included so llvmpipe's work is counted in the wall time; one warm-up draw.
void draw_canvas_frames(benchmark::State& state, const mp::Scene& scene) {
    auto ctx = mp::OffscreenContext::create(1280, 800);
    if (!ctx) {
        state.SkipWithError(ctx.error().message.c_str());
        return;
    }
    auto renderer = mp::CanvasRenderer::create();
    const mp::Motion motion(scene);
    const mp::SceneBounds b = mp::scene_bounds(scene, motion.curve());
    const mp::ViewTransform view = mp::ViewTransform::fit(b.lo, b.hi, {1280, 800});
    mp::CanvasFrame frame;
    frame.scene = &scene;
    frame.motion = &motion;
    frame.selected_point = static_cast<int>(scene.curve.points.size()) / 2;
    renderer->draw(frame, view, {});
    glFinish();
    int i = 0;
    for (auto _ : state) {
        frame.t = (i++ % 100) / 99.0;
        renderer->draw(frame, view, {});
        glFinish();
    }
}

// The editor's case (issue 3): one canvas draw with N control points (a deterministic zigzag of
// Catmull-Rom points filling the view) during playback (the CPU column is the process CPU time
// Google Benchmark measures).
void BM_DrawCanvasPoints(benchmark::State& state) {
    mp::Scene scene;
    scene.curve.kind = mp::CurveKind::catmull_rom;
    const int n = static_cast<int>(state.range(0));
    const int columns = 100;
    for (int i = 0; i < n; ++i) {
        const int row = i / columns, col = i % columns;
        const double x = (row % 2 == 0 ? col : columns - 1 - col) * 10.0;
        scene.curve.points.push_back({x + 3.0 * (i % 3), row * 14.0 + 5.0 * (i % 2)});
    }
    draw_canvas_frames(state, scene);
}

// Issue 10's frame budget, the canvas's share: one editor canvas draw (1280x800) of a 1 000-point
// Catmull-Rom random walk (the path of model_bench's BM_FrameBudget_ModelDrag) with the ball and
// the trace during a drag (a point selected), glFinish included. The CPU column of the plain run
// is the main thread's CPU time: tessellation, culling and the GL calls up to Mesa's front end.
// The ProcessCPU run adds llvmpipe's rasterizer threads (the software GPU), reported apart.
//   build/release/bench/render_bench --benchmark_filter=FrameBudget --benchmark_min_time=0.5
void BM_FrameBudget_Canvas(benchmark::State& state) {
    draw_canvas_frames(state, mp::bench::random_walk_scene(mp::CurveKind::catmull_rom, 1000, 7));
}

// PNG encoding of one 800x600 frame on one thread: the encoders' share of a frame.
void BM_EncodePng(benchmark::State& state) {
    auto ctx = mp::OffscreenContext::create(800, 600);
    if (!ctx) {
        state.SkipWithError(ctx.error().message.c_str());
        return;
    }
    auto renderer = mp::CanvasRenderer::create();
    const mp::Scene scene = bench_scene();
    const mp::Motion motion(scene);
    const mp::SceneBounds b = mp::scene_bounds(scene, motion.curve());
    mp::CanvasFrame frame;
    frame.scene = &scene;
    frame.motion = &motion;
    frame.t = 0.5;
    renderer->draw(frame, mp::ViewTransform::fit(b.lo, b.hi, {800, 600}), {});
    const std::vector<std::uint8_t> rgba = ctx.value()->read_rgba();
    std::size_t bytes = 0;
    for (auto _ : state) {
        const auto png = mp::cli::encode_png({800, 600, rgba});
        bytes = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["png_bytes"] = double(bytes);
}

} // namespace

BENCHMARK(BM_RenderOutDir300Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_RenderOutDir300FramesWithPlot)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_DrawAndReadBack)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrameBudget_Canvas)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameBudget_Canvas)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime()
    ->Name("BM_FrameBudget_Canvas/ProcessCPU");
BENCHMARK(BM_DrawCanvasPoints)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
