// Timing-function evaluations per second, per profile (goal: >= 50 million per second on one
// core). Two access patterns: a sweep of t over [0, 1] (what playback and the plots do) and
// random t from a fixed seed (no help from the branch predictor). Reports, does not assert.
//   build/<dir>/bench/timing_bench --benchmark_min_time=0.5
#include "core/timing.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

mp::TimingFunction profile(mp::ProfileKind kind) {
    mp::TimingFunction f;
    f.kind = kind;
    f.sine_constant = {0.2, 0.8};
    f.trapezoid = {0.2, 0.8, 1.25};
    return f;
}

const std::vector<double>& random_times() {
    static const std::vector<double> times = [] {
        std::mt19937_64 rng(20240613);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> out(1 << 16);
        for (double& t : out)
            t = u(rng);
        return out;
    }();
    return times;
}

void sweep(benchmark::State& state) {
    const mp::TimingFunction f = profile(static_cast<mp::ProfileKind>(state.range(0)));
    constexpr int n = 1 << 16;
    for (auto _ : state) {
        for (int i = 0; i < n; ++i) {
            const mp::TimingSample x = mp::evaluate(f, i * (1.0 / n));
            benchmark::DoNotOptimize(x);
        }
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.SetLabel(std::string(mp::to_string(f.kind)));
}

void random_access(benchmark::State& state) {
    const mp::TimingFunction f = profile(static_cast<mp::ProfileKind>(state.range(0)));
    const std::vector<double>& times = random_times();
    for (auto _ : state) {
        for (double t : times) {
            const mp::TimingSample x = mp::evaluate(f, t);
            benchmark::DoNotOptimize(x);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(times.size()));
    state.SetLabel(std::string(mp::to_string(f.kind)));
}

} // namespace

BENCHMARK(sweep)->DenseRange(0, 3);
BENCHMARK(random_access)->DenseRange(0, 3);
