// Keyed timing evaluations per second: 10 000 keys, random normalized t (fixed seed), a binary
// search plus one span profile per evaluation. Issue 9 asks for >= 30 M/s.
#include "core/keyed_timing.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

mp::KeyedTiming make_keys(int keys, mp::ProfileKind kind) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<mp::ResolvedKey> k;
    std::vector<mp::TimingFunction> spans;
    for (int i = 0; i < keys; ++i)
        k.push_back({0.5 * i, unit(rng), false});
    mp::TimingFunction f;
    f.kind = kind;
    spans.assign(static_cast<std::size_t>(keys - 1), f);
    return mp::KeyedTiming(k, spans);
}

void run(benchmark::State& state, mp::ProfileKind kind) {
    const mp::KeyedTiming timing = make_keys(static_cast<int>(state.range(0)), kind);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> ts(4096);
    for (double& t : ts)
        t = unit(rng);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(timing.evaluate(ts[i]));
        i = (i + 1) & (ts.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_KeyedSine(benchmark::State& state) {
    run(state, mp::ProfileKind::sine);
}
void BM_KeyedLinear(benchmark::State& state) {
    run(state, mp::ProfileKind::linear);
}
void BM_KeyedCubicBezier(benchmark::State& state) {
    run(state, mp::ProfileKind::cubic_bezier);
}

// Moving one key's place: re-solves the two spans beside it (and the smoothing at their ends),
// whatever the key count (compare the two sizes).
void BM_UpdateKey(benchmark::State& state) {
    mp::KeyedTiming timing =
        make_keys(static_cast<int>(state.range(0)), mp::ProfileKind::cubic_bezier);
    const int middle = timing.key_count() / 2;
    mp::ResolvedKey key = timing.key(middle);
    key.smooth = true;
    double place = 0.25;
    for (auto _ : state) {
        key.place = place;
        place = place == 0.25 ? 0.75 : 0.25;
        timing.update_key(middle, key);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations());
}

} // namespace

BENCHMARK(BM_UpdateKey)->Arg(100)->Arg(10000);
BENCHMARK(BM_KeyedSine)->Arg(2)->Arg(10000);
BENCHMARK(BM_KeyedLinear)->Arg(10000);
BENCHMARK(BM_KeyedCubicBezier)->Arg(2)->Arg(10000);
