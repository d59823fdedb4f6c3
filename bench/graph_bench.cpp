// What the editable graphs cost in core on a frame that resamples them (the timing or the visible
// time window changed; ui GraphPanel::lines keeps them otherwise): the profile lines over the
// window (motion_plot.hpp profile_series), velocity, distance and, when shown,
// acceleration, at 1.5 samples per pixel of a 600 px graph (900 intervals). 100 keys with the
// paper's profiles and cubic-bezier spans in turn (issue 10 asks for a frame of model and views
// <= 4 ms with 100 keys).
//   build/release/bench/graph_bench --benchmark_min_time=1
#include "core/keyed_timing.hpp"
#include "core/motion_plot.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

mp::KeyedTiming hundred_keys() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<mp::ResolvedKey> keys;
    std::vector<mp::TimingFunction> spans;
    const mp::ProfileKind kinds[] = {mp::ProfileKind::sine_constant, mp::ProfileKind::trapezoid,
                                     mp::ProfileKind::cubic_bezier, mp::ProfileKind::sine};
    for (int i = 0; i < 100; ++i) {
        keys.push_back({0.25 * i, unit(rng), false});
        if (i > 0) {
            mp::TimingFunction f;
            f.kind = kinds[i % 4];
            spans.push_back(f);
        }
    }
    return mp::KeyedTiming(keys, spans);
}

// The three series of one frame over the window [0, 1 / zoom].
void BM_GraphFrameSeries(benchmark::State& state) {
    const mp::KeyedTiming timing = hundred_keys();
    const double t1 = 1.0 / static_cast<double>(state.range(0));
    for (auto _ : state) {
        for (mp::PlotQuantity q : {mp::PlotQuantity::velocity, mp::PlotQuantity::distance,
                                   mp::PlotQuantity::acceleration}) {
            auto s = mp::profile_series(timing, q, 0.0, t1, 900);
            benchmark::DoNotOptimize(s.data());
        }
    }
}
BENCHMARK(BM_GraphFrameSeries)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

} // namespace
