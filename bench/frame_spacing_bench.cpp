// The spacing views' core costs: the frame dots of a whole motion (frame_spacing: one
// Motion::at_frame per frame), a span's chart, and one re-fit of the spacing chart's drag.
// Scene: 1 000 Catmull-Rom points, 100 keys, 60 s at 24 fps (1 441 frames); fixed seed.
//   build/release/bench/frame_spacing_bench --benchmark_min_time=0.5
#include "core/frame_spacing.hpp"
#include "core/span_refit.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace mp {
namespace {

Scene bench_scene() {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> jitter(-40.0, 40.0);
    for (int i = 0; i < 1000; ++i)
        s.curve.points.push_back(
            {i * 12.0 + jitter(rng), 300.0 + 150.0 * std::sin(i * 0.37) + jitter(rng)});
    s.motion.keys.clear();
    for (int k = 0; k <= 100; ++k)
        s.motion.keys.push_back({0.6 * k, KeyPlace::at_fraction(k / 100.0), false});
    s.motion.spans.assign(100, TimingFunction{});
    return s;
}

const Motion& bench_motion() {
    static const Motion motion(bench_scene());
    return motion;
}

void BM_FrameSpacingWholeMotion(benchmark::State& state) {
    const Motion& m = bench_motion();
    for (auto _ : state)
        benchmark::DoNotOptimize(frame_spacing(m, 24.0, static_cast<int>(state.range(0))));
    state.SetItemsProcessed(state.iterations() * (1440 / state.range(0) + 1));
}
BENCHMARK(BM_FrameSpacingWholeMotion)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_SpanChart(benchmark::State& state) {
    const Motion& m = bench_motion();
    for (auto _ : state)
        benchmark::DoNotOptimize(span_chart(m, 50, 24.0));
}
BENCHMARK(BM_SpanChart)->Unit(benchmark::kMicrosecond);

void BM_RefitSpan(benchmark::State& state) {
    const Motion& m = bench_motion();
    const double t = frame_time(727, 24.0) / m.duration(); // inside span 50
    double place = 0.503;
    for (auto _ : state) {
        benchmark::DoNotOptimize(refit_span(m.timing(), 50, t, place));
        place = place == 0.503 ? 0.504 : 0.503;
    }
}
BENCHMARK(BM_RefitSpan)->Unit(benchmark::kMicrosecond);

void BM_OnionFrames(benchmark::State& state) {
    const Motion& m = bench_motion();
    for (auto _ : state) {
        for (const OnionFrame& f : onion_frames(700, 10, 1, 1440))
            benchmark::DoNotOptimize(m.at_frame(f.frame, 24.0));
    }
}
BENCHMARK(BM_OnionFrames)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace mp
