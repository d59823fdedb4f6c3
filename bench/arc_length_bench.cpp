// Arc length: lookups s -> point (exact and table), build time per segment, and the rebuild after
// one control point moved. Fixed seeds; the figures are reported, not asserted.
//
//   build/<dir>/bench/arc_length_bench --benchmark_min_time=0.5
//
// The "realistic curve" is a centripetal Catmull-Rom spline through a seeded random walk: steps of
// 30..120 units, heading changing by up to +-1 rad per point, like points clicked along a path.
#include "core/arc_length.hpp"
#include "core/curve.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

mp::CurveSpec random_walk_spec(int segments, mp::CurveKind kind, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    mp::CurveSpec spec;
    spec.kind = kind;
    spec.alpha = 0.5;
    const int points = kind == mp::CurveKind::bezier ? 3 * segments + 1 : segments + 1;
    glm::dvec2 p{200.0, 300.0};
    double heading = 0.3;
    for (int i = 0; i < points; ++i) {
        spec.points.push_back(p);
        spec.tangents.push_back(100.0 * glm::dvec2(std::cos(heading + 0.2), std::sin(heading)));
        heading += 2.0 * (unit(rng) - 0.5);
        const double step = 30.0 + 90.0 * unit(rng);
        p += step * glm::dvec2(std::cos(heading), std::sin(heading));
    }
    return spec;
}

std::vector<double> random_distances(double length, std::size_t count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> s(count);
    for (double& v : s)
        v = unit(rng) * length;
    return s;
}

// ------------------------------------------------------------------------------------------
// Lookups s -> point on 100 segments.

// Random s over the whole curve, the lookup plus the evaluation the ball needs.
void lookup_random_on(benchmark::State& state, const mp::CurveSpec& spec,
                      mp::ArcLengthOptions options) {
    const mp::Curve curve(spec);
    const mp::ArcLengthTable table(curve, options);
    const std::vector<double> s = random_distances(table.total_length(), 1 << 14, 11);
    std::size_t i = 0;
    for (auto _ : state) {
        const glm::dvec2 p = curve.position(table.param_at_distance(s[i]));
        benchmark::DoNotOptimize(p);
        i = (i + 1) & (s.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
}

void lookup_random(benchmark::State& state, mp::ArcLengthMethod method, mp::CurveKind kind) {
    lookup_random_on(state, random_walk_spec(100, kind, 7), {method, 0.05});
}

// Degenerate on purpose: every Bezier handle collapsed onto its joint point, so the speed
// vanishes at both ends of every segment and lookups near them take the safeguarded loop.
void BM_ExactLookupRandomZeroHandles(benchmark::State& state) {
    mp::CurveSpec spec = random_walk_spec(100, mp::CurveKind::bezier, 7);
    for (std::size_t j = 0; j + 3 < spec.points.size(); j += 3) {
        spec.points[j + 1] = spec.points[j];
        spec.points[j + 2] = spec.points[j + 3];
    }
    lookup_random_on(state, spec, {});
}
BENCHMARK(BM_ExactLookupRandomZeroHandles);

void lookup_sequential(benchmark::State& state, mp::ArcLengthMethod method) {
    const mp::Curve curve(random_walk_spec(100, mp::CurveKind::catmull_rom, 7));
    const mp::ArcLengthTable table(curve, {method, 0.05});
    // Playback: 100 000 frames from start to end, then again.
    constexpr int frames = 100000;
    const double ds = table.total_length() / frames;
    int frame = 0;
    for (auto _ : state) {
        const glm::dvec2 p = curve.position(table.param_at_distance(frame * ds));
        benchmark::DoNotOptimize(p);
        frame = frame == frames ? 0 : frame + 1;
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_ExactLookupRandom(benchmark::State& state) {
    lookup_random(state, mp::ArcLengthMethod::exact, mp::CurveKind::catmull_rom);
}
void BM_ExactLookupRandomBezier(benchmark::State& state) {
    lookup_random(state, mp::ArcLengthMethod::exact, mp::CurveKind::bezier);
}
void BM_ExactLookupRandomPolyline(benchmark::State& state) {
    lookup_random(state, mp::ArcLengthMethod::exact, mp::CurveKind::linear);
}
void BM_ExactLookupSequential(benchmark::State& state) {
    lookup_sequential(state, mp::ArcLengthMethod::exact);
}
void BM_TableLookupRandom(benchmark::State& state) {
    lookup_random(state, mp::ArcLengthMethod::table, mp::CurveKind::catmull_rom);
}
void BM_TableLookupSequential(benchmark::State& state) {
    lookup_sequential(state, mp::ArcLengthMethod::table);
}
BENCHMARK(BM_ExactLookupRandom);
BENCHMARK(BM_ExactLookupRandomBezier);
BENCHMARK(BM_ExactLookupRandomPolyline);
BENCHMARK(BM_ExactLookupSequential);
BENCHMARK(BM_TableLookupRandom);
BENCHMARK(BM_TableLookupSequential);

// ------------------------------------------------------------------------------------------
// Build time; items = segments, so items/s inverts to the time per segment.

void build(benchmark::State& state, mp::ArcLengthMethod method) {
    const auto n = static_cast<int>(state.range(0));
    const mp::Curve curve(random_walk_spec(n, mp::CurveKind::catmull_rom, 3));
    for (auto _ : state) {
        mp::ArcLengthTable table(curve, {method, 0.05});
        benchmark::DoNotOptimize(table.total_length());
    }
    state.SetItemsProcessed(state.iterations() * n);
}
void BM_BuildExact(benchmark::State& state) {
    build(state, mp::ArcLengthMethod::exact);
}
void BM_BuildTable(benchmark::State& state) {
    build(state, mp::ArcLengthMethod::table);
}
BENCHMARK(BM_BuildExact)->Arg(10)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildTable)->Arg(10)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// Curve + exact table from the spec, what the editor does without incremental updates.
void BM_FullRebuild(benchmark::State& state) {
    const auto n = static_cast<int>(state.range(0));
    const mp::CurveSpec spec = random_walk_spec(n, mp::CurveKind::catmull_rom, 3);
    for (auto _ : state) {
        const mp::Curve curve(spec);
        const mp::ArcLengthTable table(curve, {});
        benchmark::DoNotOptimize(table.total_length());
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_FullRebuild)->Arg(100)->Arg(100000)->Unit(benchmark::kMicrosecond);

// One point in the middle moved (back and forth, so the curve stays the same on average):
// Curve::update_segments and ArcLengthTable::update_segments on the touched range only. The
// prefix sums after the range are still O(n) additions.
void BM_RebuildOnePointMoved(benchmark::State& state) {
    const auto n = static_cast<int>(state.range(0));
    mp::CurveSpec spec = random_walk_spec(n, mp::CurveKind::catmull_rom, 3);
    mp::Curve curve(spec);
    mp::ArcLengthTable table(curve, {});
    const int point = n / 2;
    const mp::SegmentRange range = mp::segments_touched_by_point(spec, point);
    double offset = 1.5;
    for (auto _ : state) {
        spec.points[static_cast<std::size_t>(point)].x += offset;
        offset = -offset;
        curve.update_segments(spec, range);
        table.update_segments(curve, range);
        benchmark::DoNotOptimize(table.total_length());
    }
    state.counters["segments_rebuilt"] = range.last - range.first + 1;
}
BENCHMARK(BM_RebuildOnePointMoved)->Arg(100)->Arg(100000)->Unit(benchmark::kMicrosecond);

} // namespace
