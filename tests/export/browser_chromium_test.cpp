// The CSS and SVG exports played by a real browser: headless Chromium loads each page, pauses
// the animations, seeks to every frame time (CSS: Animation.currentTime; SVG: SMIL
// setCurrentTime), reads the ball's centre from getBoundingClientRect() and writes the numbers
// into the DOM, which --dump-dom prints. Each must be within 0.5 px of the core.
#include "export_test_support.hpp"

#include <export/export_framing.hpp>
#include <export/export_motion.hpp>

#include <core/motion.hpp>

#include <gtest/gtest.h>

#include <cstdio>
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
        std::string page = r->text;
        const std::string close = svg ? "</svg>" : "</body>";
        page.insert(page.rfind(close), probe_script(r->frames, o.fps, svg));
        const auto file = dir.path() / (svg ? "probe.svg" : "probe.html");
        std::ofstream(file) << page;

        int exit_code = 0;
        const std::string dom =
            run_shell(*chromium +
                          " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000"
                          " --user-data-dir=" +
                          (dir.path() / ("profile" + std::to_string(i))).string() +
                          " --dump-dom file://" + file.string() + " 2>/dev/null",
                      exit_code);
        ASSERT_EQ(exit_code, 0) << ns.name << ": chromium failed";
        const Positions browser = parse_positions(dom);
        ASSERT_EQ(static_cast<long>(browser.size()), r->frames)
            << ns.name << ": " << dom.substr(0, 400);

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

} // namespace
} // namespace mp::test
