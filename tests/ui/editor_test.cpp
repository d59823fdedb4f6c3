// The whole editor, driven headlessly: ImGui frames with synthetic mouse and keys, asserting the
// document and what the status bar says.
#include "ui/editor.hpp"

#include "ui_test_support.hpp"

#include "core/sample_csv.hpp"
#include "core/scene_json.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

namespace mp {
namespace {

using test::ImGuiHarness;

class EditorTest : public ::testing::Test {
protected:
    test::TempDir dir;
    ImGuiHarness ui;

    // Window pixel of a canvas point given in fractions of the canvas (whole pixels: ImGui
    // floors the mouse position).
    static glm::dvec2 canvas_at(const Editor& e, double fx, double fy) {
        return glm::floor(e.canvas_origin() + e.canvas_size() * glm::dvec2(fx, fy));
    }
    static glm::dvec2 scene_at(const Editor& e, glm::dvec2 window_px) {
        return e.view().to_scene(window_px - e.canvas_origin());
    }
};

void expect_near(glm::dvec2 a, glm::dvec2 b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
}

TEST_F(EditorTest, LaysOutPanelsAroundTheCanvas) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    EXPECT_GT(e.canvas_origin().x, 100.0) << "the button panel is on the left";
    EXPECT_GT(e.canvas_origin().y, 10.0) << "below the menu bar";
    EXPECT_GT(e.canvas_size().x, 400.0);
    EXPECT_LT(e.canvas_origin().x + e.canvas_size().x, e.plot_origin().x + 1.0)
        << "the plots are right of the canvas";
    EXPECT_LT(e.canvas_origin().y + e.canvas_size().y, 900.0) << "above the status bar";
    EXPECT_EQ(e.view().canvas_size, e.canvas_size()) << "framebuffer scale 1";
}

TEST_F(EditorTest, ClicksOnTheCanvasAddPointsWhereTheyLand) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    const glm::dvec2 a = canvas_at(e, 0.2, 0.7), b = canvas_at(e, 0.5, 0.3),
                     c = canvas_at(e, 0.8, 0.6);
    ui.click(e, a);
    ui.click(e, b);
    ui.click(e, c);
    const auto& pts = e.document().scene().curve.points;
    ASSERT_EQ(pts.size(), 3u);
    expect_near(pts[0], scene_at(e, a), 0.05);
    expect_near(pts[2], scene_at(e, c), 0.05);
    EXPECT_NE(e.status().message().text.find("Added point 2"), std::string::npos)
        << e.status().message().text;
    ASSERT_NE(e.motion(), nullptr);
    EXPECT_EQ(e.motion()->curve().segment_count(), 2);
}

TEST_F(EditorTest, DragMovesAPointAndCtrlZRestoresIt) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.5));
    ui.click(e, canvas_at(e, 0.7, 0.5));
    const glm::dvec2 before = e.document().scene().curve.points[1];
    const glm::dvec2 from = e.scene_to_window(before);
    ui.drag(e, from, from + glm::dvec2(-60.0, 80.0));
    const glm::dvec2 after = e.document().scene().curve.points[1];
    expect_near(after, before + glm::dvec2(-60.0, -80.0) / e.view().pixels_per_unit, 0.05);
    ui.tap(e, 'Z', /*ctrl=*/true);
    EXPECT_EQ(e.document().scene().curve.points[1], before);
    EXPECT_NE(e.status().message().text.find("Undid: Move point 1"), std::string::npos)
        << e.status().message().text;
    ui.tap(e, 'Z', true, /*shift=*/true);
    EXPECT_EQ(e.document().scene().curve.points[1], after) << "Ctrl+Shift+Z redoes";
}

TEST_F(EditorTest, HermiteTangentIsDrawnByDraggingOutOfAPoint) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.tap(e, '4'); // Hermite
    ASSERT_EQ(e.document().scene().curve.kind, CurveKind::hermite);
    ui.click(e, canvas_at(e, 0.2, 0.6));
    ui.click(e, canvas_at(e, 0.75, 0.4));
    const glm::dvec2 p0 = e.document().scene().curve.points[0];
    const glm::dvec2 from = e.scene_to_window(p0);
    ui.drag(e, from, from + glm::dvec2(90.0, -60.0));
    const CurveSpec& c = e.document().scene().curve;
    ASSERT_EQ(c.tangents.size(), 2u);
    // The arrow's tip is the pointer; the arrow is a third of the tangent.
    const glm::dvec2 expected = 3.0 * glm::dvec2(90.0, 60.0) / e.view().pixels_per_unit;
    expect_near(c.tangents[0], expected, 0.2);
    EXPECT_EQ(c.points[0], p0);
    EXPECT_NE(e.status().message().text.find("Set the tangent of point 0"), std::string::npos);
}

TEST_F(EditorTest, BezierClickDragMirrorsTheHandles) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.tap(e, '3');
    ASSERT_EQ(e.document().scene().curve.kind, CurveKind::bezier);
    ui.click(e, canvas_at(e, 0.15, 0.7));
    ui.drag(e, canvas_at(e, 0.5, 0.4), canvas_at(e, 0.6, 0.3));
    const auto& p = e.document().scene().curve.points;
    ASSERT_EQ(p.size(), 5u);
    EXPECT_EQ(p[2], 2.0 * p[3] - p[4]);
    EXPECT_EQ(segment_count(e.document().scene().curve), 1);
    EXPECT_NE(e.status().advice().find("2 more points complete the next segment"),
              std::string::npos)
        << e.status().advice();
}

TEST_F(EditorTest, SwitchingKindKeepsThePointsAndMakesHermiteTangents) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    for (double f : {0.2, 0.4, 0.6, 0.8})
        ui.click(e, canvas_at(e, f, 0.3 + 0.4 * f));
    const auto points = e.document().scene().curve.points;
    ui.tap(e, '4');
    EXPECT_EQ(e.document().scene().curve.points, points);
    EXPECT_EQ(e.document().scene().curve.tangents, default_hermite_tangents(points));
    ui.tap(e, '1');
    ui.tap(e, '3');
    EXPECT_EQ(e.document().scene().curve.points, points);
    ui.tap(e, 'Z', true);
    ui.tap(e, 'Z', true);
    EXPECT_EQ(e.document().scene().curve.kind, CurveKind::hermite);
}

TEST_F(EditorTest, SpacePlaysAndTheBallMoves) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.5));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    ui.tap(e, test::key_space);
    ASSERT_TRUE(e.playback().playing());
    ui.advance(1.0);
    ui.frames(e, 5);
    EXPECT_GT(e.ball_t(), 0.1);
    EXPECT_FALSE(e.live_velocity().empty()) << "speed measured from the displayed positions";
    const auto& pts = e.document().scene().curve.points;
    EXPECT_GT(e.ball_position().x, pts[0].x);
    EXPECT_LT(e.ball_position().x, pts[1].x);
    ui.tap(e, test::key_home);
    EXPECT_LT(e.ball_t(), 0.05) << "Home rewinds";
}

TEST_F(EditorTest, EditingDuringPlaybackKeepsPlayingFromTheCurrentTime) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.5));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    ui.tap(e, test::key_space);
    ui.advance(1.5);
    ui.frames(e, 2);
    ASSERT_GT(e.ball_t(), 0.3);
    const double before = e.ball_t();
    ui.click(e, canvas_at(e, 0.8, 0.8)); // a third point
    // The clock goes on: the ball is at (about) the same t on the new path, not back at 0.
    EXPECT_GE(e.ball_t(), before);
    EXPECT_LT(e.ball_t(), before + 0.1);
    EXPECT_TRUE(e.playback().playing());
    EXPECT_EQ(e.document().scene().curve.points.size(), 3u);
}

TEST_F(EditorTest, MissingSceneOnTheCommandLineBecomesTheSaveTarget) {
    const auto path = dir / "new.json";
    Editor e(test::test_options(dir / "state", path));
    ui.frames(e, 2);
    EXPECT_TRUE(e.document().scene().curve.points.empty());
    EXPECT_EQ(e.document().path(), path);
    EXPECT_NE(e.status().message().text.find("does not exist yet"), std::string::npos);
    ui.click(e, canvas_at(e, 0.3, 0.5));
    ui.click(e, canvas_at(e, 0.6, 0.5));
    ui.tap(e, 'S', true);
    const Expected<Scene> saved = read_scene_file(path);
    ASSERT_TRUE(saved) << saved.error().describe();
    EXPECT_EQ(saved->curve.points.size(), 2u);
    EXPECT_FALSE(e.document().dirty());
}

TEST_F(EditorTest, ABadSceneAtStartOpensEmptyAndSaysWhy) {
    const auto path = dir / "bad.json";
    test::write_text(path, "{\"version\": 1, \"curve\": ");
    Editor e(test::test_options(dir / "state", path));
    ui.frames(e, 2);
    EXPECT_TRUE(e.document().scene().curve.points.empty());
    EXPECT_TRUE(e.document().path().empty()) << "a bad file is never overwritten by Save";
    EXPECT_EQ(e.status().message().severity, Severity::error);
    EXPECT_NE(e.status().message().text.find("bad.json"), std::string::npos)
        << e.status().message().text;
}

TEST_F(EditorTest, OpeningABadFileKeepsTheCurrentScene) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.3, 0.5));
    const Scene before = e.document().scene();
    const auto path = dir / "nan.json";
    test::write_text(path, "{\"version\": 1, \"curve\": {\"kind\": \"linear\", \"points\": "
                           "[[0, 0], [1e999, 2]]}}");
    e.open_file(path);
    ui.frames(e, 1);
    EXPECT_EQ(e.document().scene(), before);
    EXPECT_EQ(e.status().message().severity, Severity::error);
    EXPECT_NE(e.status().message().text.find("nan.json"), std::string::npos);
}

TEST_F(EditorTest, ExportsTheMotionAsSamplesFromFirstToLastPoint) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.6));
    ui.click(e, canvas_at(e, 0.5, 0.3));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    e.export_samples_csv(dir / "samples.csv");
    std::ifstream in(dir / "samples.csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "t,s,u,x,y,v");
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');)
            row.push_back(std::stod(cell));
        ASSERT_EQ(row.size(), 6u) << line;
        rows.push_back(row);
    }
    ASSERT_EQ(rows.size(), 201u);
    const auto& pts = e.document().scene().curve.points;
    EXPECT_EQ(rows.front()[0], 0.0);
    EXPECT_EQ(rows.front()[3], pts.front().x);
    EXPECT_EQ(rows.back()[0], 1.0);
    EXPECT_EQ(rows.back()[3], pts.back().x) << "the ball ends on the last point, exactly";
    EXPECT_EQ(rows.back()[4], pts.back().y);
    for (std::size_t i = 1; i < rows.size(); ++i)
        EXPECT_GE(rows[i][1], rows[i - 1][1]) << i;

    // One CSV writer: the file is, byte for byte, what `motionpath sample --steps 200` writes.
    std::ostringstream cli;
    ASSERT_NE(e.motion(), nullptr);
    write_sample_csv(*e.motion(), 200, cli);
    std::ifstream whole(dir / "samples.csv");
    const std::string written((std::istreambuf_iterator<char>(whole)), {});
    EXPECT_EQ(written, cli.str());
}

TEST_F(EditorTest, ExportsTheMotionForOtherToolsWithItsErrorLine) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.6));
    ui.click(e, canvas_at(e, 0.5, 0.3));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    ui.frames(e, 1);
    e.export_motion(dir / "ball.lottie.json", exporting::ExportFormat::lottie);
    ASSERT_EQ(e.status().message().severity, Severity::info) << e.status().message().text;
    EXPECT_NE(e.status().message().text.find("lottie:"), std::string::npos)
        << e.status().message().text;
    std::ifstream in(dir / "ball.lottie.json");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("\"ball\""), std::string::npos) << "the ball layer is in the file";

    // A target that cannot be written is an error in the status bar, not a lost scene.
    const Scene before = e.document().scene();
    e.export_motion(dir / "no-such-dir" / "x.svg", exporting::ExportFormat::svg);
    EXPECT_EQ(e.status().message().severity, Severity::error);
    EXPECT_EQ(e.document().scene(), before);
}

TEST_F(EditorTest, ImportsAnSvgPathAsOneUndoableStep) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.6));
    ui.click(e, canvas_at(e, 0.5, 0.3));
    ui.frames(e, 1);
    const Scene before = e.document().scene();
    {
        std::ofstream svg(dir / "path.svg");
        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 C 10 0 20 10 30 10\"/>"
               "</svg>\n";
    }
    e.import_svg(dir / "path.svg");
    ui.frames(e, 1);
    ASSERT_EQ(e.status().message().severity, Severity::info) << e.status().message().text;
    const CurveSpec& c = e.document().scene().curve;
    EXPECT_EQ(c.kind, CurveKind::bezier);
    ASSERT_EQ(c.points.size(), 4u);
    EXPECT_EQ(std::fabs(c.points[3].x - c.points[0].x), 30.0);
    EXPECT_EQ(e.document().scene().motion, before.motion) << "the motion settings stay";
    ASSERT_TRUE(e.document().undo());
    EXPECT_EQ(e.document().scene(), before);

    // Malformed SVG: the message names the file and the place, the scene stays as it was.
    {
        std::ofstream svg(dir / "bad.svg");
        svg << "<svg><path d=\"M 0 0 L\"/></svg>\n";
    }
    e.import_svg(dir / "bad.svg");
    EXPECT_EQ(e.status().message().severity, Severity::error);
    EXPECT_NE(e.status().message().text.find("bad.svg"), std::string::npos)
        << e.status().message().text;
    EXPECT_EQ(e.document().scene(), before);
}

TEST_F(EditorTest, QuitWithUnsavedChangesAsksFirst) {
    Editor clean(test::test_options(dir.path()));
    ui.frames(clean, 2);
    clean.request_quit();
    EXPECT_TRUE(clean.should_quit());

    Editor dirty(test::test_options(dir.path()));
    ui.frames(dirty, 2);
    ui.click(dirty, canvas_at(dirty, 0.3, 0.5));
    dirty.request_quit();
    ui.frames(dirty, 2);
    EXPECT_FALSE(dirty.should_quit());
    EXPECT_TRUE(dirty.modal_open());
    EXPECT_TRUE(dirty.asking_to_save());
}

TEST_F(EditorTest, ARecoveryCopyIsOfferedOnStart) {
    Scene s;
    s.curve.points = {{1.0, 2.0}, {30.0, 4.0}, {50.0, -6.0}};
    ASSERT_TRUE(write_scene_file(dir / "recovery.json", s));
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    EXPECT_TRUE(e.recovery_offered());
    EXPECT_TRUE(e.modal_open());
    EXPECT_TRUE(e.document().scene().curve.points.empty()) << "nothing restored unasked";
}

TEST_F(EditorTest, AutosaveWritesARecoveryCopyWhileDirty) {
    EditorOptions o = test::test_options(dir.path());
    o.autosave_interval = 30.0;
    std::optional<Editor> e(std::in_place, o);
    ui.frames(*e, 2);
    ui.click(*e, canvas_at(*e, 0.3, 0.5));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "recovery"));
    ui.advance(31.0);
    ui.frames(*e, 1);
    // The editor's own copy, offered to another editor only once this one is gone.
    Autosave other(dir.path());
    EXPECT_FALSE(other.find_recovery()) << "a live editor's copy";
    const Scene scene = e->document().scene();
    e.reset(); // ends like a killed editor: no clean quit, the copy stays
    const auto copy = other.find_recovery();
    ASSERT_TRUE(copy && *copy);
    EXPECT_EQ((*copy)->scene, scene);
}

TEST_F(EditorTest, ResizingRelayoutsAndKeepsTheCurveFramedUntilTheUserMovesTheView) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    for (double f : {0.1, 0.5, 0.9})
        ui.click(e, canvas_at(e, f, 0.5 + 0.3 * (f - 0.5)));
    ui.tap(e, 'F'); // fit
    const glm::dvec2 old_size = e.canvas_size();
    ImGui::GetIO().DisplaySize = ImVec2(1000.0f, 700.0f);
    ui.frames(e, 2);
    EXPECT_LT(e.canvas_size().x, old_size.x);
    EXPECT_LT(e.canvas_size().y, old_size.y);
    EXPECT_LE(e.plot_origin().x + e.plot_size().x, 1000.0 + 1e-9);
    for (const glm::dvec2& p : e.document().scene().curve.points) {
        const glm::dvec2 w = e.scene_to_window(p) - e.canvas_origin();
        EXPECT_GE(w.x, 0.0);
        EXPECT_LE(w.x, e.canvas_size().x);
        EXPECT_GE(w.y, 0.0);
        EXPECT_LE(w.y, e.canvas_size().y);
    }
    // After a pan the user's view stays put when the window changes.
    const glm::dvec2 c = canvas_at(e, 0.5, 0.2);
    ui.move(c);
    ui.frame(e);
    ui.button(2, true);
    ui.frame(e);
    ui.move(c + glm::dvec2(40.0, 0.0));
    ui.frame(e);
    ui.button(2, false);
    ui.frame(e);
    const ViewTransform panned = e.view();
    ImGui::GetIO().DisplaySize = ImVec2(1200.0f, 760.0f);
    ui.frames(e, 2);
    EXPECT_EQ(e.view().center, panned.center);
    EXPECT_EQ(e.view().pixels_per_unit, panned.pixels_per_unit);
}

TEST_F(EditorTest, HiDpiFramebufferMapsClicksThroughTheScale) {
    ImGui::GetIO().DisplayFramebufferScale = ImVec2(2.0f, 2.0f);
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    EXPECT_EQ(e.view().canvas_size, e.canvas_size() * 2.0) << "the view is in framebuffer pixels";
    const glm::dvec2 at = canvas_at(e, 0.4, 0.6);
    ui.click(e, at);
    ASSERT_EQ(e.document().scene().curve.points.size(), 1u);
    const glm::dvec2 expected = e.view().to_scene((at - e.canvas_origin()) * 2.0);
    expect_near(e.document().scene().curve.points[0], expected, 0.05);
    expect_near(e.scene_to_window(e.document().scene().curve.points[0]), at, 0.05);
    ImGui::GetIO().DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
}

TEST_F(EditorTest, PlotSeriesFollowTheSceneTheyCameFrom) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.6));
    ui.click(e, canvas_at(e, 0.8, 0.4));
    const Motion fresh(e.document().scene());
    const PlotSeries expected = PlotSeries::compute(fresh);
    EXPECT_EQ(e.plot_data().profile_velocity, expected.profile_velocity);
    EXPECT_EQ(e.plot_data().measured_velocity, expected.measured_velocity);
    // A point moved: the measured series follow it (the profile cannot change).
    const glm::dvec2 p = e.scene_to_window(e.document().scene().curve.points[1]);
    ui.drag(e, p, p + glm::dvec2(0.0, 120.0));
    const PlotSeries moved = PlotSeries::compute(Motion(e.document().scene()));
    EXPECT_EQ(e.plot_data().profile_velocity, moved.profile_velocity);
    EXPECT_EQ(e.plot_data().measured_velocity, moved.measured_velocity);
    EXPECT_DOUBLE_EQ(e.plot_data().length, moved.length);
    // The profile changed: its series follow.
    MotionSpec linear = e.document().scene().motion;
    linear.spans.front().kind = ProfileKind::linear;
    (void)e.document().apply("profile", SetMotion{linear});
    ui.frames(e, 1);
    for (const glm::dvec2& q : e.plot_data().profile_velocity)
        EXPECT_DOUBLE_EQ(q.y, 1.0);
}

// Degenerate scenes: every number the plots show stays finite. The coincident points are made
// on purpose (clicking an existing point only selects it, so clicks alone never make them) and
// the test checks they are there before it plays them.
TEST_F(EditorTest, DegenerateCurvesKeepThePlotsFinite) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    const glm::dvec2 at(12.5, -3.0);
    for (CurveKind kind :
         {CurveKind::linear, CurveKind::catmull_rom, CurveKind::hermite, CurveKind::bezier}) {
        SCOPED_TRACE(std::string(to_string(kind)));
        CurveSpec coincident;
        coincident.kind = kind;
        coincident.points.assign(kind == CurveKind::bezier ? 4 : 3, at);
        coincident.tangents.assign(coincident.points.size(), glm::dvec2(0.0));
        ASSERT_TRUE(e.document().apply("coincident", SetCurve{coincident}));
        ui.frames(e, 1);
        const auto& pts = e.document().scene().curve.points;
        ASSERT_GE(pts.size(), 3u);
        for (const glm::dvec2& q : pts)
            ASSERT_EQ(q, at) << "the points are not coincident";
        ASSERT_NE(e.motion(), nullptr) << "coincident points are a valid (zero-length) motion";
        EXPECT_GE(e.motion()->curve().segment_count(), 1);
        if (!e.playback().playing()) ui.tap(e, test::key_space);
        ui.advance(0.7);
        ui.frames(e, 3);
        auto finite = [](const std::vector<glm::dvec2>& series) {
            for (const glm::dvec2& q : series)
                if (!std::isfinite(q.x) || !std::isfinite(q.y)) return false;
            return true;
        };
        EXPECT_FALSE(e.plot_data().measured_velocity.empty());
        EXPECT_TRUE(finite(e.plot_data().profile_velocity));
        EXPECT_TRUE(finite(e.plot_data().measured_velocity));
        EXPECT_TRUE(finite(e.live_velocity()));
        // The ball sits on the single point: a zero-length path does not move it.
        EXPECT_EQ(e.ball_position(), at);
    }
}

} // namespace
} // namespace mp

namespace mp {
namespace {

TEST_F(EditorTest, ADeletedWorkingDirectoryNeitherEndsTheEditorNorStopsAutosave) {
    // A working directory deleted under the editor makes std::filesystem::absolute() throw. The
    // scene's path is resolved once at open (io/file_io.hpp absolute_path), so autosave of a
    // scene named by a relative path keeps working, and nothing leaves the frame as an exception.
    const std::filesystem::path home = std::filesystem::current_path();
    const std::filesystem::path gone = dir / "gone";
    std::filesystem::create_directories(gone);
    std::filesystem::current_path(gone);
    EditorOptions o = test::test_options(dir / "state", "relative.json");
    o.autosave_interval = 0.5;
    Editor e(o);
    ui.frames(e, 2); // opens the scene (resolving its path) in the first frame
    std::filesystem::remove(gone);
    ui.click(e, canvas_at(e, 0.3, 0.5)); // dirty
    ui.advance(1.0);                     // past the autosave interval: it runs this frame
    ui.frames(e, 2);
    std::filesystem::current_path(home);
    EXPECT_NE(e.status().message().severity, Severity::error) << e.status().message().text;
    EXPECT_EQ(e.document().path(), gone / "relative.json") << "resolved while it existed";
    EXPECT_EQ(e.document().scene().curve.points.size(), 1u) << "the scene is kept";
    bool copy_written = false;
    std::error_code ec;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "state", ec))
        copy_written = copy_written || entry.path().extension() == ".json";
    EXPECT_TRUE(copy_written) << "autosave wrote its recovery copy";
    ui.frames(e, 1); // and the editor goes on
}

TEST_F(EditorTest, EscapeCancelsAnInsertAndLeavesNoStaleSelection) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.5));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    ui.click(e, canvas_at(e, 0.2, 0.5)); // select point 0
    ASSERT_EQ(e.tools().selected_point(), 0);
    // Press on the curve (an insert selects the new point 1), then Escape before releasing.
    const glm::dvec2 mid = canvas_at(e, 0.5, 0.5);
    ui.move(mid);
    ui.frames(e, 1);
    ui.button(0, true);
    ui.frames(e, 1);
    ASSERT_EQ(e.document().scene().curve.points.size(), 3u) << "inserted while pressed";
    ASSERT_EQ(e.tools().selected_point(), 1);
    ui.key(test::key_escape, true);
    ui.frames(e, 1);
    ui.key(test::key_escape, false);
    ui.button(0, false);
    ui.frames(e, 2);
    EXPECT_EQ(e.document().scene().curve.points.size(), 2u) << "the insert is undone";
    EXPECT_EQ(e.tools().selected_point(), 0)
        << "the selection before the press, not the gone point";
    EXPECT_FALSE(e.tools().dragging());
    EXPECT_FALSE(e.document().can_redo());
}

} // namespace
} // namespace mp

namespace mp {
namespace {

bool any_popup_open() {
    return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
}

TEST_F(EditorTest, AMenuOpensWithOneClickAfterEscapeClosedAnother) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    const float fs = ImGui::GetFontSize();
    const glm::dvec2 file_menu(fs * 1.0, fs * 0.6), edit_menu(fs * 3.6, fs * 0.6);
    ui.click(e, file_menu);
    ui.frames(e, 1);
    ASSERT_TRUE(any_popup_open()) << "File opens";
    ui.tap(e, test::key_escape);
    ui.frames(e, 1);
    ASSERT_FALSE(any_popup_open()) << "Escape closes it";
    ui.click(e, edit_menu);
    ui.frames(e, 1);
    EXPECT_TRUE(any_popup_open()) << "one click on Edit opens it";
}

} // namespace
} // namespace mp

#include <imgui_internal.h>

namespace mp {
namespace {

// Where the widget `id` of the left panel is, found by hovering: ImGui keeps no item rectangles,
// so the pointer walks down the panel until ImGui reports the item under it.
std::optional<glm::dvec2> find_panel_widget(Editor& e, test::ImGuiHarness& ui, const char* id) {
    ImGuiWindow* panel = ImGui::FindWindowByName("##controls");
    if (panel == nullptr) return std::nullopt;
    const ImGuiID wanted = panel->GetID(id);
    const double x = panel->Pos.x + panel->Size.x * 0.7;
    for (double y = panel->Pos.y + 4.0; y < panel->Pos.y + panel->Size.y; y += 5.0) {
        ui.move({x, y});
        ui.frames(e, 1);
        if (ImGui::GetCurrentContext()->HoveredIdPreviousFrame == wanted) return glm::dvec2(x, y);
    }
    return std::nullopt;
}

TEST_F(EditorTest, ASliderDragIsOneUndoStepThroughThePanelsEdits) {
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    ui.click(e, canvas_at(e, 0.2, 0.5));
    ui.click(e, canvas_at(e, 0.8, 0.5));
    const double before = e.document().scene().motion.duration();
    const std::optional<glm::dvec2> at = find_panel_widget(e, ui, "##duration");
    ASSERT_TRUE(at) << "the Duration field is in the left panel";
    ui.drag(e, *at, *at + glm::dvec2(60.0, 0.0), 12);
    ui.frames(e, 2);
    const double after = e.document().scene().motion.duration();
    EXPECT_GT(after, before + 0.2) << "dragging right lengthens the motion";
    EXPECT_EQ(e.document().undo_label(), "Duration") << "one step for the whole drag";
    EXPECT_FALSE(e.document().editing());
    ASSERT_TRUE(e.motion() != nullptr);
    EXPECT_EQ(e.motion()->duration(), after) << "the motion follows (timing-only rebuild)";
    ui.tap(e, 'Z', true);
    EXPECT_EQ(e.document().scene().motion.duration(), before);
    EXPECT_EQ(e.document().undo_label(), "Add point") << "undo took the whole drag back at once";
}

} // namespace
} // namespace mp
