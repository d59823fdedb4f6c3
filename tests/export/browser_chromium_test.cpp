// The CSS and SVG exports played by a real browser: headless Chromium loads each page, pauses
// the animations, seeks to every frame time (CSS: Animation.currentTime; SVG: SMIL
// setCurrentTime), reads the ball's centre from getBoundingClientRect() and writes the numbers
// into the DOM, which --dump-dom prints. Each must be within 0.5 px of the core.
#include "export_test_support.hpp"

#include <export/export_framing.hpp>
#include <export/export_motion.hpp>
#include <export/format_writers.hpp>
#include <export/motion_keys.hpp>

#include <core/motion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mp::test {
namespace {

using namespace mp::exporting;

constexpr double max_browser_error_px = 0.5;

// The probe: once the animation timeline runs (SMIL's starts some time after load, so it retries
// on a timer until a seek takes effect; --virtual-time-budget lets those timers run without
// waiting in real time), seek each frame time and record the ball's centre in an element with
// id "positions".
std::string probe_script(long frames, double fps, bool svg) {
    const std::string seek =
        svg ? "root.pauseAnimations(); const seek = (s) => root.setCurrentTime(s);"
              " const ready = () => { seek(0.5); return Math.abs(root.getCurrentTime() - 0.5) < "
              "1e-6; };"
            : "const a = document.getAnimations()[0]; a.pause();"
              " const seek = (s) => { a.currentTime = s * 1000; }; const ready = () => true;";
    const std::string js = "const probe = () => { const root = document.documentElement; " + seek +
                           " if (!ready()) { setTimeout(probe, 20); return; }"
                           " const ball = document.getElementById('ball'); let out = '';"
                           " for (let n = 0; n < " +
                           std::to_string(frames) + "; ++n) { seek(n / " + std::to_string(fps) +
                           "); const r = ball.getBoundingClientRect();"
                           " out += (r.left + r.width / 2) + ' ' + (r.top + r.height / 2) + ';'; }"
                           " const e = document.createElementNS(root.namespaceURI, " +
                           std::string(svg ? "'desc'" : "'pre'") +
                           "); e.id = 'positions';"
                           " e.textContent = out; root.appendChild(e); };"
                           " window.addEventListener('load', () => setTimeout(probe, 0));";
    return svg ? "<script><![CDATA[" + js + "]]></script>" : "<script>" + js + "</script>";
}

Positions parse_positions(const std::string& dom) {
    Positions out;
    const std::size_t start = dom.find("id=\"positions\">");
    if (start == std::string::npos) return out;
    std::stringstream in(dom.substr(start + 15, dom.find('<', start + 15) - start - 15));
    std::string item;
    while (std::getline(in, item, ';')) {
        double x = 0, y = 0;
        if (std::sscanf(item.c_str(), "%lf %lf", &x, &y) == 2) out.push_back({x, y});
    }
    return out;
}

// The page or SVG played in headless Chromium: the ball's centre at frames 0 .. frames - 1.
Positions play_in_chromium(const std::string& chromium, const std::string& text, bool svg,
                           long frames, double fps, const std::filesystem::path& dir, int run) {
    std::string page = text;
    page.insert(page.rfind(svg ? "</svg>" : "</body>"), probe_script(frames, fps, svg));
    const auto file = dir / ("probe" + std::to_string(run) + (svg ? ".svg" : ".html"));
    std::ofstream(file) << page;
    int exit_code = 0;
    const std::string dom =
        run_shell(chromium + " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000" +
                      " --user-data-dir=" + (dir / ("profile" + std::to_string(run))).string() +
                      " --dump-dom file://" + file.string() + " 2>/dev/null",
                  exit_code);
    EXPECT_EQ(exit_code, 0) << "chromium failed";
    return parse_positions(dom);
}

void check_in_chromium(ExportFormat format) {
    const auto chromium = find_program("chromium");
    if (!chromium) GTEST_SKIP() << "chromium not installed: the browser test is skipped";
    const bool svg = format == ExportFormat::svg;
    TempDir dir;
    double worst_all = 0.0;
    const auto scenes = export_test_scenes();
    // One scene per curve kind, each with a different profile (every fifth of the 16).
    for (std::size_t i = 0; i < scenes.size(); i += 5) {
        const NamedScene& ns = scenes[i];
        ExportOptions o;
        o.format = format;
        o.fps = 30.0;
        const auto r = export_motion(ns.scene, o);
        ASSERT_TRUE(r.has_value()) << ns.name << ": " << r.error().describe();
        const Positions browser = play_in_chromium(*chromium, r->text, svg, r->frames, o.fps,
                                                   dir.path(), static_cast<int>(i));
        ASSERT_EQ(static_cast<long>(browser.size()), r->frames) << ns.name;

        const Motion motion(ns.scene);
        const ExportFraming framing = frame_export(ns.scene, motion, o.width, o.height, o.fps);
        const double worst = max_distance(browser, core_frame_positions(motion, framing));
        std::printf("chromium %-4s %-28s %3ld frames %3zu keys: max error %.3f px\n",
                    svg ? "svg" : "css", ns.name.c_str(), r->frames, r->keys, worst);
        EXPECT_LE(worst, max_browser_error_px) << ns.name;
        worst_all = std::max(worst_all, worst);
    }
    std::printf("chromium %s: max error over the set %.3f px\n", svg ? "svg" : "css", worst_all);
}

TEST(BrowserChromium, CssOffsetPathFollowsTheCore) {
    check_in_chromium(ExportFormat::css);
}

TEST(BrowserChromium, SvgAnimateMotionFollowsTheCore) {
    check_in_chromium(ExportFormat::svg);
}

// The version 2 keyed scenes of tests/data/keyed_export (cubic-bezier, min-jerk, presets, holds,
// reversals) as CSS and as SVG in Chromium: within 0.5 px of the core at every frame, on the
// key's place at every key frame, and still through every hold.
void check_keyed_in_chromium(ExportFormat format) {
    const auto chromium = find_program("chromium");
    if (!chromium) GTEST_SKIP() << "chromium not installed: the browser test is skipped";
    const bool svg = format == ExportFormat::svg;
    TempDir dir;
    int run = 0;
    for (const NamedScene& ns : keyed_export_scenes()) {
        ExportOptions o;
        o.format = format;
        o.fps = ns.scene.motion.fps;
        const auto r = export_motion(ns.scene, o);
        ASSERT_TRUE(r.has_value()) << ns.name << ": " << r.error().describe();
        const Positions browser =
            play_in_chromium(*chromium, r->text, svg, r->frames, o.fps, dir.path(), run++);
        ASSERT_EQ(static_cast<long>(browser.size()), r->frames) << ns.name;
        const Motion motion(ns.scene);
        const ExportFraming framing = frame_export(ns.scene, motion, o.width, o.height, o.fps);
        const double worst = max_distance(browser, core_frame_positions(motion, framing));
        const double at_keys =
            check_key_frames(std::string("chromium ") + (svg ? "svg " : "css ") + ns.name, ns.scene,
                             browser, max_browser_error_px);
        std::printf("chromium %-4s keyed %-28s %3ld frames %3zu keys: max error %.3f px, %.3f px "
                    "at the key frames\n",
                    svg ? "svg" : "css", ns.name.c_str(), r->frames, r->keys, worst, at_keys);
        EXPECT_LE(worst, max_browser_error_px) << ns.name;
    }
}

TEST(BrowserChromium, CssKeyedScenesPlayAtTheirKeys) {
    check_keyed_in_chromium(ExportFormat::css);
}

TEST(BrowserChromium, SvgKeyedScenesPlayAtTheirKeys) {
    check_keyed_in_chromium(ExportFormat::svg);
}

// A hold and a reversal (forward to s = 0.6, hold, back to s = 0.2), fitted from the timing
// directly as keyed timing will be, played as CSS and as SVG.
TEST(BrowserChromium, HoldAndReversalPlayBack) {
    const auto chromium = find_program("chromium");
    if (!chromium) GTEST_SKIP() << "chromium not installed: the browser test is skipped";
    Scene scene = asset_scene("bezier");
    scene.motion.set_duration(2.0);
    const Motion motion(scene);
    const double fps = 30.0;
    const ExportFraming framing = frame_export(scene, motion, 800, 600, fps);
    const TimingSource timing = [](double t) {
        const double pi = 3.14159265358979323846;
        if (t < 0.4) {
            const double x = t / 0.4;
            return TimingSample{0.6 * (3 * x * x - 2 * x * x * x), 0.6 * (6 * x - 6 * x * x) / 0.4,
                                0};
        }
        if (t < 0.6) return TimingSample{0.6, 0.0, 0.0};
        const double x = (t - 0.6) / 0.4;
        return TimingSample{0.6 - 0.2 * (1 - std::cos(pi * x)), -0.2 * pi * std::sin(pi * x) / 0.4,
                            0};
    };
    const MotionKeys keys = fit_motion_keys(motion, timing, framing, std::vector{0.4, 0.6}, {});
    const BezierPath curve = curve_in_pixels(motion.curve(), framing);
    const ExportStyle style = renderer_style();
    const ExportInput in{keys, curve, framing, style, {}};
    const long frames = framing.last_frame() + 1;
    Positions expected;
    for (long n = 0; n < frames; ++n) {
        const double s = timing(framing.frame_seconds(n) / scene.motion.duration()).s;
        expected.push_back(framing.to_pixels(
            motion.curve().position(motion.arc_length().param_at_distance(s * motion.length()))));
    }
    TempDir dir;
    int run = 0;
    for (const bool svg : {false, true}) {
        const std::string text = svg ? write_svg_animation(in) : write_css_page(in);
        const Positions browser =
            play_in_chromium(*chromium, text, svg, frames, fps, dir.path(), run++);
        ASSERT_EQ(static_cast<long>(browser.size()), frames);
        const double worst = max_distance(browser, expected);
        std::printf("chromium %s hold + reversal: %ld frames %zu keys: max error %.3f px\n",
                    svg ? "svg" : "css", frames, keys.keys.size(), worst);
        EXPECT_LE(worst, max_browser_error_px);
    }
}

} // namespace
} // namespace mp::test
