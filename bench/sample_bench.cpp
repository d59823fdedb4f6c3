// `motionpath sample` rows per second, through the function the command uses (write_sample_csv:
// stepper, timing, arc-length lookup, position, %.17g formatting), writing to a stream that
// discards its bytes, so the figure is the command's own cost without the terminal or disk.
//   build/<dir>/bench/sample_bench --benchmark_min_time=0.5
#include "cli/cli.hpp"
#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <string>

namespace {

// Counts and drops everything written to it.
class NullBuffer : public std::streambuf {
public:
    std::size_t bytes = 0;

protected:
    std::streamsize xsputn(const char*, std::streamsize n) override {
        bytes += static_cast<std::size_t>(n);
        return n;
    }
    int_type overflow(int_type c) override {
        ++bytes;
        return traits_type::not_eof(c);
    }
};

mp::Scene demo(mp::ArcLengthMethod method) {
    // The build passes sources by absolute path, so the repository is found from this file.
    const std::filesystem::path repo = std::filesystem::path(__FILE__).parent_path().parent_path();
    mp::Scene scene = mp::read_scene_file(repo / "assets" / "scenes" / "demo.json").value();
    scene.motion.arc_length.method = method;
    return scene;
}

std::string label(mp::ArcLengthMethod method) {
    std::string text = "demo.json, ";
    text += mp::to_string(method);
    return text;
}

void sample_rows(benchmark::State& state) {
    const auto method = static_cast<mp::ArcLengthMethod>(state.range(0));
    const mp::Motion motion(demo(method));
    const int steps = 100000;
    NullBuffer sink;
    std::ostream out(&sink);
    for (auto _ : state)
        mp::cli::write_sample_csv(motion, steps, out);
    state.SetItemsProcessed(state.iterations() * (steps + 1));
    state.SetBytesProcessed(static_cast<std::int64_t>(sink.bytes));
    state.SetLabel(label(method));
}

// The same rows without the text: what the formatting costs is the difference.
void sample_positions(benchmark::State& state) {
    const auto method = static_cast<mp::ArcLengthMethod>(state.range(0));
    const mp::Motion motion(demo(method));
    const int steps = 100000;
    for (auto _ : state) {
        mp::MotionStepper stepper(motion, steps);
        while (!stepper.done())
            benchmark::DoNotOptimize(stepper.next());
    }
    state.SetItemsProcessed(state.iterations() * (steps + 1));
    state.SetLabel(label(method));
}

} // namespace

BENCHMARK(sample_rows)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(sample_positions)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
