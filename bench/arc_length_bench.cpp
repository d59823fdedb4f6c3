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
    state.counters["direct_fraction"] = table.direct_fraction();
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
// Issue 13's four cases, side by side in one run: exact, the paper's table (du = 0.05) and a
// three.js-style lookup, each returning the point at distance s (lookups per CPU second).
//
//   S-shaped Bezier (0,0), (0.1,1), (0.9,-1), (1,0): one segment.
//   Uniform Catmull-Rom (alpha 0) through 6 points, phantom ends 2 P0 - P1 and 2 P5 - P4:
//   (0,0), (1,2), (2,-1), (3,1.5), (4,-0.5), (5,0).

mp::CurveSpec s_bezier_spec() {
    mp::CurveSpec spec;
    spec.kind = mp::CurveKind::bezier;
    spec.points = {{0.0, 0.0}, {0.1, 1.0}, {0.9, -1.0}, {1.0, 0.0}};
    return spec;
}

mp::CurveSpec uniform_catmull_rom_spec() {
    mp::CurveSpec spec;
    spec.kind = mp::CurveKind::catmull_rom;
    spec.alpha = 0.0;
    spec.points = {{0.0, 0.0}, {1.0, 2.0}, {2.0, -1.0}, {3.0, 1.5}, {4.0, -0.5}, {5.0, 0.0}};
    return spec;
}

// three.js's Curve.getPointAt(u) = getPoint(getUtoTmapping(u)), written from its algorithm
// (Curve.js, CubicBezierCurve.js, CatmullRomCurve3.js, Interpolations.js): arcLengths holds the
// summed chords at t = p / 200, p = 0..200; the lookup is a branchy binary search for the last
// entry <= s, a linear fraction inside that chord, then getPoint(t) of the whole curve (t in
// [0, 1]). Only the 2D part is kept; the Catmull-Rom is the uniform (centripetal off) one with
// tension 0.5 and the same phantom ends.
class ThreeJsLookup {
public:
    explicit ThreeJsLookup(const mp::CurveSpec& spec, int divisions = 200) : m_spec(spec) {
        m_lengths.reserve(static_cast<std::size_t>(divisions) + 1);
        glm::dvec2 last = point(0.0);
        double sum = 0.0;
        m_lengths.push_back(0.0);
        for (int p = 1; p <= divisions; ++p) {
            const glm::dvec2 current = point(static_cast<double>(p) / divisions);
            const glm::dvec2 d = current - last;
            sum += std::sqrt(d.x * d.x + d.y * d.y);
            m_lengths.push_back(sum);
            last = current;
        }
    }
    double total_length() const { return m_lengths.back(); }

    // getUtoTmapping with the distance given directly (three.js multiplies u by the length).
    double t_at_distance(double target) const {
        const int il = static_cast<int>(m_lengths.size());
        int low = 0;
        int high = il - 1;
        while (low <= high) {
            const int i = low + (high - low) / 2;
            const double comparison = m_lengths[static_cast<std::size_t>(i)] - target;
            if (comparison < 0.0) {
                low = i + 1;
            } else if (comparison > 0.0) {
                high = i - 1;
            } else {
                high = i;
                break;
            }
        }
        const int i = high;
        const double before = m_lengths[static_cast<std::size_t>(i)];
        if (before == target) return static_cast<double>(i) / (il - 1);
        const double after = m_lengths[static_cast<std::size_t>(i) + 1];
        const double fraction = (target - before) / (after - before);
        return (i + fraction) / (il - 1);
    }

    glm::dvec2 point_at_distance(double s) const { return point(t_at_distance(s)); }

    glm::dvec2 point(double t) const {
        const auto& p = m_spec.points;
        if (m_spec.kind == mp::CurveKind::bezier) {
            // CubicBezier(t, p0, p1, p2, p3) per component.
            const double k = 1.0 - t;
            return k * k * k * p[0] + 3.0 * k * k * t * p[1] + 3.0 * k * t * t * p[2] +
                   t * t * t * p[3];
        }
        // CatmullRomCurve3.getPoint, open curve, uniform.
        const int l = static_cast<int>(p.size());
        const double position = (l - 1) * t;
        int index = static_cast<int>(std::floor(position));
        double weight = position - index;
        if (weight == 0.0 && index == l - 1) {
            index = l - 2;
            weight = 1.0;
        }
        const auto at = [&](int j) { return p[static_cast<std::size_t>(j)]; };
        const glm::dvec2 p0 = index > 0 ? at(index - 1) : 2.0 * at(0) - at(1);
        const glm::dvec2 p1 = at(index);
        const glm::dvec2 p2 = at(index + 1);
        const glm::dvec2 p3 = index + 2 < l ? at(index + 2) : 2.0 * at(l - 1) - at(l - 2);
        // CubicPoly.initCatmullRom(x0, x1, x2, x3, 0.5) = initCubicPoly(x1, x2, t0, t1).
        const glm::dvec2 t0 = 0.5 * (p2 - p0);
        const glm::dvec2 t1 = 0.5 * (p3 - p1);
        const glm::dvec2 c0 = p1;
        const glm::dvec2 c1 = t0;
        const glm::dvec2 c2 = -3.0 * p1 + 3.0 * p2 - 2.0 * t0 - t1;
        const glm::dvec2 c3 = 2.0 * p1 - 2.0 * p2 + t0 + t1;
        const double w = weight;
        return c0 + c1 * w + c2 * (w * w) + c3 * (w * w * w);
    }

private:
    mp::CurveSpec m_spec;
    std::vector<double> m_lengths;
};

enum class Requests { random, sequential };
enum class Lookup { exact, exact_polished, table, three_js };

// 4096 requests per pass: uniform random s in [0, L), or playback from 0 to L in 4096 steps.
std::vector<double> requests(double length, Requests kind) {
    constexpr std::size_t count = 4096;
    if (kind == Requests::random) return random_distances(length, count, 13);
    std::vector<double> s(count);
    for (std::size_t i = 0; i < count; ++i)
        s[i] = length * static_cast<double>(i) / static_cast<double>(count - 1);
    return s;
}

void issue13_case(benchmark::State& state, const mp::CurveSpec& spec, Requests kind,
                  Lookup lookup) {
    const mp::Curve curve(spec);
    if (lookup == Lookup::three_js) {
        const ThreeJsLookup three(spec);
        const std::vector<double> s = requests(three.total_length(), kind);
        std::size_t i = 0;
        for (auto _ : state) {
            benchmark::DoNotOptimize(three.point_at_distance(s[i]));
            i = (i + 1) & (s.size() - 1);
        }
    } else {
        const mp::ArcLengthOptions options{lookup == Lookup::table ? mp::ArcLengthMethod::table
                                                                   : mp::ArcLengthMethod::exact,
                                           0.05};
        const mp::ArcLengthTable table(curve, options);
        const std::vector<double> s = requests(table.total_length(), kind);
        // exact_polished: the lookup before the direct interpolant, always the quadrature polish.
        // (Both are out-of-line calls either way: the pointer costs nothing measurable.)
        const auto find = lookup == Lookup::exact_polished
                              ? &mp::ArcLengthTable::param_at_distance_polished
                              : &mp::ArcLengthTable::param_at_distance;
        std::size_t i = 0;
        for (auto _ : state) {
            benchmark::DoNotOptimize(curve.position((table.*find)(s[i])));
            i = (i + 1) & (s.size() - 1);
        }
        if (lookup == Lookup::exact) state.counters["direct_fraction"] = table.direct_fraction();
    }
    state.SetItemsProcessed(state.iterations());
}

#define MP_ISSUE13_CASE(curve, spec, requests_kind)                                                \
    void BM_##curve##_##requests_kind##_Exact(benchmark::State& state) {                           \
        issue13_case(state, spec(), Requests::requests_kind, Lookup::exact);                       \
    }                                                                                              \
    void BM_##curve##_##requests_kind##_ExactPolished(benchmark::State& state) {                   \
        issue13_case(state, spec(), Requests::requests_kind, Lookup::exact_polished);              \
    }                                                                                              \
    void BM_##curve##_##requests_kind##_Table(benchmark::State& state) {                           \
        issue13_case(state, spec(), Requests::requests_kind, Lookup::table);                       \
    }                                                                                              \
    void BM_##curve##_##requests_kind##_ThreeJs(benchmark::State& state) {                         \
        issue13_case(state, spec(), Requests::requests_kind, Lookup::three_js);                    \
    }                                                                                              \
    BENCHMARK(BM_##curve##_##requests_kind##_Exact);                                               \
    BENCHMARK(BM_##curve##_##requests_kind##_ExactPolished);                                       \
    BENCHMARK(BM_##curve##_##requests_kind##_Table);                                               \
    BENCHMARK(BM_##curve##_##requests_kind##_ThreeJs)

MP_ISSUE13_CASE(SBezier, s_bezier_spec, random);
MP_ISSUE13_CASE(SBezier, s_bezier_spec, sequential);
MP_ISSUE13_CASE(UniformCatmullRom6, uniform_catmull_rom_spec, random);
MP_ISSUE13_CASE(UniformCatmullRom6, uniform_catmull_rom_spec, sequential);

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

// What the exact method defers to the first lookups: every interval's direct interpolant (or the
// finding that it has none), built by direct_fraction() on a copy whose cache is empty. Items =
// segments: the deferred cost per segment, paid once, by whichever lookups come first.
void BM_DirectInterpolantsOnFirstUse(benchmark::State& state) {
    const auto n = static_cast<int>(state.range(0));
    const mp::Curve curve(random_walk_spec(n, mp::CurveKind::catmull_rom, 3));
    const mp::ArcLengthTable table(curve, {});
    for (auto _ : state) {
        state.PauseTiming();
        const mp::ArcLengthTable fresh = table; // a copy starts with an empty cache
        state.ResumeTiming();
        benchmark::DoNotOptimize(fresh.direct_fraction());
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_DirectInterpolantsOnFirstUse)->Arg(100)->Unit(benchmark::kMicrosecond);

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
