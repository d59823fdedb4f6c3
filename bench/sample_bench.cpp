// `motionpath sample` rows per second, through the function the command uses (write_sample_csv:
// stepper, timing, arc-length lookup, position, shortest round-trip formatting), writing to a
// stream that discards its bytes, so the figure is the command's own cost without the terminal or
// disk; and the whole command on 10^7 rows into /dev/null and a pipe, with its peak memory; and
// our shortest formatter against the std::to_chars path it replaced, side by side.
//   build/<dir>/bench/sample_bench --benchmark_min_time=0.5
//   build/<dir>/bench/sample_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include "core/format_number.hpp"
#include "core/motion.hpp"
#include "core/sample_csv.hpp"
#include "io/scene_file.hpp"

#include <benchmark/benchmark.h>

#include <bit>
#include <charconv>
#include <cmath>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <ostream>
#include <random>
#include <streambuf>
#include <string>
#include <vector>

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
    const std::filesystem::path repo = MOTIONPATH_SOURCE_DIR;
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
        mp::write_sample_csv(motion, steps, out);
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

// Six numbers of a typical row (the demo's values).
constexpr double demo_row[6] = {0.33333333333333331, 0.29632817654944754, 1.2768638491054736,
                                266.76949439872135,  454.10706460348399,  1.2220309407033145};

// The formatting alone: the six numbers of demo_row per item, with their commas.
void format_row(benchmark::State& state) {
    char buffer[6 * (mp::format_number_max_chars + 1)];
    for (auto _ : state) {
        char* p = buffer;
        for (double v : demo_row) {
            p = mp::format_number_to(p, v);
            *p++ = ',';
        }
        benchmark::DoNotOptimize(p);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations());
}

// The old format_number_to, std::to_chars in the fixed form with 20 characters of room and else
// the plain form: the same text as ours (tests/core/shortest_decimal_test.cpp checks that).
char* to_chars_number(char* out, double x) {
    const auto fixed = std::to_chars(out, out + 20, x, std::chars_format::fixed);
    if (fixed.ec == std::errc()) return fixed.ptr;
    return std::to_chars(out, out + mp::format_number_max_chars, x).ptr;
}

// Inputs for format_paths: /0 demo_row; /1 4096 values like sample's columns
// (uniform in [0, 1000), 15-17 digits); /2 4096 random bit patterns (all magnitudes, the exponent
// form mostly). Fixed seeds.
std::vector<double> format_inputs(std::int64_t kind) {
    if (kind == 0) return {std::begin(demo_row), std::end(demo_row)};
    std::mt19937_64 random(2024);
    std::vector<double> values;
    std::uniform_real_distribution<double> uniform(0.0, 1000.0);
    while (values.size() < 4096) {
        const double x = kind == 1 ? uniform(random) : std::bit_cast<double>(random());
        if (std::isfinite(x)) values.push_back(x);
    }
    return values;
}

// Old (std::to_chars, /x/0) against new (format_number_to, /x/1) on the same numbers; the
// counter ns_per_number is CPU time per number.
void format_paths(benchmark::State& state) {
    const std::vector<double> values = format_inputs(state.range(0));
    const bool ours = state.range(1) != 0;
    char buffer[mp::format_number_max_chars];
    for (auto _ : state) {
        for (const double v : values) {
            char* const end = ours ? mp::format_number_to(buffer, v) : to_chars_number(buffer, v);
            benchmark::DoNotOptimize(end);
        }
        benchmark::ClobberMemory();
    }
    const auto count = static_cast<double>(values.size());
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(values.size()));
    state.counters["ns_per_number"] = benchmark::Counter(
        count * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    const char* const inputs[] = {"demo row", "like sample's columns", "random bit patterns"};
    state.SetLabel(std::string(inputs[state.range(0)]) + (ours ? ", ours" : ", std::to_chars"));
}

// Threads: the command's default (every core) against one thread, same rows.
void sample_rows_threads(benchmark::State& state) {
    const mp::Motion motion(demo(mp::ArcLengthMethod::exact));
    const int steps = 1000000;
    const auto threads = static_cast<int>(state.range(0));
    NullBuffer sink;
    std::ostream out(&sink);
    for (auto _ : state)
        mp::write_sample_csv(motion, steps, out, threads);
    state.SetItemsProcessed(state.iterations() * (steps + 1));
    state.SetLabel("demo.json, exact, threads " + std::to_string(threads));
}

// The command itself, `motionpath sample demo.json --steps 10000000`, as a child process with its
// output to /dev/null (a file) or through a pipe into `cat > /dev/null`; rows per second of wall
// time and the child's peak resident memory (which must not grow with the row count: compare
// --steps 100000).
void sample_command(benchmark::State& state) {
    const auto steps = state.range(0);
    const bool pipe = state.range(1) != 0;
    const std::string binary = MOTIONPATH_BINARY;
    const std::string scene = std::string(MOTIONPATH_SOURCE_DIR) + "/assets/scenes/demo.json";
    // /usr/bin/time -f %M prints the peak RSS in KiB on stderr; the shell's own is not included.
    const std::string rss_file = "/tmp/motionpath-sample-bench-rss";
    const std::string command = "/usr/bin/time -f %M -o " + rss_file + " " + binary + " sample " +
                                scene + " --steps " + std::to_string(steps) +
                                (pipe ? " | cat > /dev/null" : " > /dev/null");
    long peak_kib = 0;
    for (auto _ : state) {
        FILE* p = ::popen(command.c_str(), "r");
        if (p == nullptr) {
            state.SkipWithError("popen failed");
            return;
        }
        if (::pclose(p) != 0) {
            state.SkipWithError("motionpath sample failed");
            return;
        }
        if (FILE* f = std::fopen(rss_file.c_str(), "r")) {
            char line[64] = {};
            if (std::fgets(line, sizeof line, f) != nullptr) peak_kib = std::atol(line);
            std::fclose(f);
        }
    }
    state.SetItemsProcessed(state.iterations() * (steps + 1));
    state.counters["peak_rss_MiB"] = static_cast<double>(peak_kib) / 1024.0;
    state.SetLabel(pipe ? "demo.json, exact, through a pipe" : "demo.json, exact, to /dev/null");
}

} // namespace

BENCHMARK(sample_rows)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(sample_positions)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(format_row);
BENCHMARK(format_paths)->ArgsProduct({{0, 1, 2}, {0, 1}});
BENCHMARK(sample_rows_threads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef MOTIONPATH_BINARY
BENCHMARK(sample_command)
    ->Args({100000, 0})
    ->Args({10000000, 0})
    ->Args({10000000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
#endif
