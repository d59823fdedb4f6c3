// The heading along the path (core/heading.hpp): building the track for a 1 000-point path
// (linear: 999 corners, each placed in time by a bisection on s(t); Catmull-Rom: none), and one
// heading_at evaluation (a motion sample, an atan2 and the corner windows) at random t.
//   build/release/bench/heading_bench --benchmark_min_time=1
#include "core/heading.hpp"
#include "random_walk_scene.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

mp::Scene walk(mp::CurveKind kind, int points) {
    mp::Scene scene = mp::bench::random_walk_scene(kind, points, 11);
    scene.motion.set_duration(40.0);
    return scene;
}

void build_track(benchmark::State& state, mp::CurveKind kind) {
    const mp::Scene scene = walk(kind, static_cast<int>(state.range(0)));
    const mp::Motion motion(scene);
    for (auto _ : state) {
        mp::HeadingTrack track = mp::make_heading_track(motion, {});
        benchmark::DoNotOptimize(track.samples.data());
    }
}

void evaluate(benchmark::State& state, mp::CurveKind kind) {
    const mp::Scene scene = walk(kind, static_cast<int>(state.range(0)));
    const mp::Motion motion(scene);
    const mp::HeadingTrack track = mp::make_heading_track(motion, {});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> ts(1024);
    for (double& t : ts)
        t = unit(rng);
    std::size_t i = 0;
    for (auto _ : state) {
        const mp::HeadingSample h = mp::heading_at(track, motion, ts[i++ & 1023]);
        benchmark::DoNotOptimize(h.angle);
    }
}

BENCHMARK_CAPTURE(build_track, linear, mp::CurveKind::linear)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build_track, catmull_rom, mp::CurveKind::catmull_rom)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate, linear, mp::CurveKind::linear)->Arg(1000);
BENCHMARK_CAPTURE(evaluate, catmull_rom, mp::CurveKind::catmull_rom)->Arg(1000);

} // namespace
