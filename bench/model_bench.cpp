// The editor model's cost per frame while a point is dragged: one MovePoints edit through the
// gesture's EditScope, the rebuild of what it touched (segments, arc length, joints, plot series),
// and the frame's playback sample: what Editor::frame() does for the model on a drag frame, with
// no window. At 100, 10 000 and 100 000 control points; it must not grow with the curve (O(1)
// segments rebuilt; the arc length's block prefix sums add n / 64 additions, the plot series
// 240 lookups of O(log n)).
//   build/release/bench/model_bench --benchmark_min_time=0.5
#include "random_walk_scene.hpp"
#include "ui/editor_model.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

// The long hand-drawn-like path of these benchmarks (render_bench draws the same 1 000 points).
mp::Scene long_scene(int points, mp::CurveKind kind) {
    return mp::bench::random_walk_scene(kind, points, 7);
}

// Frames of a drag of control point `index` of the model's scene: one MovePoints edit per frame
// through the gesture's EditScope (its snapshot at the press is not part of the per-frame cost),
// the rebuild and the playback sample; the point circles 60 units beside where it was.
void drag_point_frames(benchmark::State& state, mp::EditorModel& model, int index) {
    const glm::dvec2 start = model.scene().curve.points[static_cast<std::size_t>(index)];
    mp::Document::EditScope drag(model.document(), "Move point");
    double now = 0.0;
    int frame = 0;
    for (auto _ : state) {
        ++frame;
        now += 1.0 / 60.0;
        const double a = 0.05 * frame;
        const glm::dvec2 at = start + 60.0 * glm::dvec2(std::cos(a) - 1.0, std::sin(a));
        const mp::Status applied = drag.apply(mp::MovePoints{index, {at}});
        model.rebuild();
        model.advance(now);
        benchmark::DoNotOptimize(applied);
        benchmark::DoNotOptimize(model.derived().plot().max_deviation);
        benchmark::DoNotOptimize(model.sample().position);
    }
    drag.cancel();
}

void drag_frame(benchmark::State& state, mp::CurveKind kind) {
    const int points = static_cast<int>(state.range(0));
    mp::EditorModel model;
    model.document().reset(long_scene(points, kind), {});
    model.rebuild();
    model.playback().play(0.0);
    drag_point_frames(state, model, points / 2);
    state.counters["points"] = points;
}

void BM_ModelDragFrame_CatmullRom(benchmark::State& state) {
    drag_frame(state, mp::CurveKind::catmull_rom);
}
void BM_ModelDragFrame_Hermite(benchmark::State& state) {
    drag_frame(state, mp::CurveKind::hermite);
}

// A key marker dragged on the timeline: one RetimeKey per frame on a motion of `keys` keys (one
// cubic-bezier span each) over a 100-point path. The model re-solves the two spans beside the key
// (SceneChange::key, Motion::update_key) and the 240-sample plot series; the O(keys) part left is
// the undo snapshot at the press, not per frame.
void BM_ModelRetimeKeyFrame(benchmark::State& state) {
    const int keys = static_cast<int>(state.range(0));
    mp::Scene scene = long_scene(100, mp::CurveKind::catmull_rom);
    scene.motion.keys.clear();
    for (int i = 0; i < keys; ++i)
        scene.motion.keys.push_back(
            {static_cast<double>(i), mp::KeyPlace::at_fraction(i / (keys - 1.0)), i % 2 == 1});
    mp::TimingFunction bez;
    bez.kind = mp::ProfileKind::cubic_bezier;
    scene.motion.spans.assign(static_cast<std::size_t>(keys - 1), bez);
    mp::EditorModel model;
    model.document().reset(scene, {});
    model.rebuild();
    const int index = keys / 2;
    mp::Document::EditScope drag(model.document(), "Retime key");
    double now = 0.0;
    int frame = 0;
    for (auto _ : state) {
        ++frame;
        now += 1.0 / 60.0;
        const double t = index + 0.4 * std::sin(0.05 * frame);
        const mp::Status applied = drag.apply(mp::RetimeKey{index, t});
        model.rebuild();
        model.advance(now);
        benchmark::DoNotOptimize(applied);
        benchmark::DoNotOptimize(model.sample().position);
    }
    drag.cancel();
    state.counters["keys"] = keys;
}

// Issue 10's frame budget (<= 4 ms CPU while dragging, model plus views): a point of a
// 1 000-point Catmull-Rom path with 100 keys (99 spans of mixed profiles) dragged, one frame =
// the MovePoints edit, the rebuild (segments, arc length, point keys, joints, the 240-sample plot
// series with the exact measured speed) and the playback sample. The canvas's share (tessellation
// and the GL calls, llvmpipe apart) is render_bench's BM_FrameBudget_Canvas.
//   build/release/bench/model_bench --benchmark_filter=FrameBudget --benchmark_min_time=0.5
mp::Scene budget_scene() {
    mp::Scene scene = long_scene(1000, mp::CurveKind::catmull_rom);
    scene.motion.keys.clear();
    scene.motion.spans.clear();
    constexpr int keys = 100;
    const mp::ProfileKind kinds[] = {mp::ProfileKind::sine, mp::ProfileKind::linear,
                                     mp::ProfileKind::cubic_bezier, mp::ProfileKind::trapezoid,
                                     mp::ProfileKind::sine_constant};
    for (int i = 0; i < keys; ++i) {
        // Every other key sits on a control point, so the drag moves their places too.
        const mp::KeyPlace place = i % 2 == 0 ? mp::KeyPlace::at_point(i * 10)
                                              : mp::KeyPlace::at_fraction(i / (keys - 1.0));
        scene.motion.keys.push_back(
            {0.1 * i, i == keys - 1 ? mp::KeyPlace::at_fraction(1.0) : place, false});
    }
    for (int i = 0; i + 1 < keys; ++i) {
        mp::TimingFunction f;
        f.kind = kinds[i % 5];
        scene.motion.spans.push_back(f);
    }
    return scene;
}

void BM_FrameBudget_ModelDrag(benchmark::State& state) {
    mp::EditorModel model;
    model.document().reset(budget_scene(), {});
    model.rebuild();
    if (model.motion() == nullptr) {
        state.SkipWithError("the budget scene does not validate");
        return;
    }
    model.playback().play(0.0);
    drag_point_frames(state, model, 500);
}

} // namespace

BENCHMARK(BM_FrameBudget_ModelDrag)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelRetimeKeyFrame)->Arg(100)->Arg(10'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelDragFrame_CatmullRom)
    ->Arg(100)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelDragFrame_Hermite)
    ->Arg(100)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Unit(benchmark::kMicrosecond);
