// The Lottie export played by a real player: rlottie (Telegram's and Samsung's) renders every
// frame of every test scene at 800x600 and the ball's pixel centroid must be within 0.5 px of
// the core's position. The path layer is removed first so that only the ball covers pixels;
// the centroid weights each pixel by its alpha (coverage), whose mean over a disc is its centre.
#include "export_test_support.hpp"

#include <export/export_framing.hpp>
#include <export/export_motion.hpp>
#include <export/format_writers.hpp>
#include <export/motion_keys.hpp>

#include <core/motion.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#ifdef MOTIONPATH_HAVE_RLOTTIE
#include <rlottie.h>
#endif

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace mp::test {
namespace {

using namespace mp::exporting;

constexpr double max_centroid_error_px = 0.5;

#ifdef MOTIONPATH_HAVE_RLOTTIE
// The Lottie text with the path layer removed, played by rlottie: the alpha-weighted centroid of
// each frame (pixel centres at +0.5), or nothing when rlottie refuses the file.
std::optional<Positions> rlottie_centroids(const std::string& text, long frames, int w, int h) {
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text);
    auto& layers = doc["layers"];
    for (auto it = layers.begin(); it != layers.end();)
        it = (*it)["nm"] == "path" ? layers.erase(it) : it + 1;
    auto anim = rlottie::Animation::loadFromData(doc.dump(), "export-test", "", false);
    if (!anim || static_cast<long>(anim->totalFrame()) != frames) return {};
    std::vector<std::uint32_t> pixels(static_cast<std::size_t>(w * h));
    Positions out;
    for (long n = 0; n < frames; ++n) {
        std::fill(pixels.begin(), pixels.end(), 0u);
        rlottie::Surface surface(pixels.data(), static_cast<std::size_t>(w),
                                 static_cast<std::size_t>(h), static_cast<std::size_t>(w) * 4);
        anim->renderSync(static_cast<std::size_t>(n), surface);
        double sum = 0.0, sx = 0.0, sy = 0.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double a = (pixels[static_cast<std::size_t>(y * w + x)] >> 24) / 255.0;
                sum += a;
                sx += a * (x + 0.5);
                sy += a * (y + 0.5);
            }
        out.push_back(sum > 0.0 ? glm::dvec2(sx / sum, sy / sum) : glm::dvec2(-1e9));
    }
    return out;
}
#endif

TEST(LottieRlottie, BallCentroidFollowsTheCoreAtEveryFrame) {
#ifndef MOTIONPATH_HAVE_RLOTTIE
    GTEST_SKIP() << "rlottie not installed (librlottie-dev): the Lottie player test is skipped";
#else
    double worst_all = 0.0;
    for (const NamedScene& ns : export_test_scenes()) {
        ExportOptions o;
        o.format = ExportFormat::lottie;
        o.fps = 30.0;
        const auto r = export_motion(ns.scene, o);
        ASSERT_TRUE(r.has_value()) << ns.name << ": " << r.error().describe();
        const auto played = rlottie_centroids(r->text, r->frames, 800, 600);
        ASSERT_TRUE(played.has_value()) << ns.name << ": rlottie refused the file";

        const Motion motion(ns.scene);
        const ExportFraming framing = frame_export(ns.scene, motion, 800, 600, o.fps);
        const Positions core = core_frame_positions(motion, framing);
        double worst = 0.0;
        long worst_frame = 0;
        for (long n = 0; n < r->frames; ++n) {
            const double e = glm::length((*played)[static_cast<std::size_t>(n)] -
                                         core[static_cast<std::size_t>(n)]);
            if (e > worst) {
                worst = e;
                worst_frame = n;
            }
        }
        std::printf("rlottie %-28s %3ld frames %4zu keys: max centroid error %.3f px (frame %ld)\n",
                    ns.name.c_str(), r->frames, r->keys, worst, worst_frame);
        EXPECT_LE(worst, max_centroid_error_px) << ns.name << " frame " << worst_frame;
        worst_all = std::max(worst_all, worst);
    }
    std::printf("rlottie: max centroid error over the set %.3f px\n", worst_all);
#endif
}

// The version 2 keyed scenes (cubic-bezier with overshoot and with a flat x, min-jerk, presets,
// holds, reversals, point and smooth keys) read from tests/data/keyed_export, exported at their
// own fps and played by rlottie: within 0.5 px of the core at every frame, on the key's place at
// every key frame, and still through every hold.
TEST(LottieRlottie, KeyedScenesPlayAtTheirKeysInRlottie) {
#ifndef MOTIONPATH_HAVE_RLOTTIE
    GTEST_SKIP() << "rlottie not installed (librlottie-dev): the Lottie player test is skipped";
#else
    for (const NamedScene& ns : keyed_export_scenes()) {
        ExportOptions o;
        o.format = ExportFormat::lottie;
        o.fps = ns.scene.motion.fps;
        const auto r = export_motion(ns.scene, o);
        ASSERT_TRUE(r.has_value()) << ns.name << ": " << r.error().describe();
        const auto played = rlottie_centroids(r->text, r->frames, 800, 600);
        ASSERT_TRUE(played.has_value()) << ns.name << ": rlottie refused the file";
        const Motion motion(ns.scene);
        const ExportFraming framing = frame_export(ns.scene, motion, 800, 600, o.fps);
        const Positions core = core_frame_positions(motion, framing);
        const double worst = max_distance(*played, core);
        long worst_frame = 0;
        for (long n = 0; n < r->frames; ++n)
            if (glm::length((*played)[static_cast<std::size_t>(n)] -
                            core[static_cast<std::size_t>(n)]) >= worst)
                worst_frame = n;
        const double at_keys =
            check_key_frames("rlottie " + ns.name, ns.scene, *played, max_centroid_error_px);
        std::printf("rlottie keyed %-28s %3ld frames %4zu keys: max centroid error %.3f px, "
                    "%.3f px at the key frames (worst frame %ld)\n",
                    ns.name.c_str(), r->frames, r->keys, worst, at_keys, worst_frame);
        EXPECT_LE(worst, max_centroid_error_px) << ns.name;
    }
#endif
}

// Holds and a reversal, as keyed timing will produce them: forward to s = 0.6 with a cubic ease,
// a hold, then back to s = 0.2 with a sine ease; fitted from the timing directly.
TEST(LottieRlottie, HoldAndReversalPlayBackInRlottie) {
#ifndef MOTIONPATH_HAVE_RLOTTIE
    GTEST_SKIP() << "rlottie not installed (librlottie-dev): the Lottie player test is skipped";
#else
    Scene scene = asset_scene("catmull-rom");
    scene.motion.set_duration(3.0);
    const Motion motion(scene);
    const ExportFraming framing = frame_export(scene, motion, 800, 600, 30.0);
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
    KeyFitOptions fit;
    fit.max_piece_px = ExportOptions{}.lottie_max_piece_px;
    const MotionKeys keys = fit_motion_keys(motion, timing, framing, std::vector{0.4, 0.6}, fit);
    const BezierPath curve = curve_in_pixels(motion.curve(), framing);
    const ExportStyle style = renderer_style();
    const std::string text = write_lottie(ExportInput{keys, curve, framing, style, {}});
    const long frames = framing.last_frame() + 1;
    Positions expected;
    for (long n = 0; n < frames; ++n) {
        const double s = timing(framing.frame_seconds(n) / scene.motion.duration()).s;
        expected.push_back(framing.to_pixels(
            motion.curve().position(motion.arc_length().param_at_distance(s * motion.length()))));
    }
    const auto ours = evaluate_lottie(text, frames);
    ASSERT_TRUE(ours.has_value()) << ours.error().describe();
    EXPECT_LE(max_distance(*ours, expected), 1.01e-5 * framing.length_to_pixels(motion.length()));
    const auto played = rlottie_centroids(text, frames, 800, 600);
    ASSERT_TRUE(played.has_value());
    const double worst = max_distance(*played, expected);
    std::printf("rlottie hold + reversal: %ld frames %zu keys: max centroid error %.3f px\n",
                frames, keys.keys.size(), worst);
    EXPECT_LE(worst, max_centroid_error_px);
    // The hold really holds: frames 36..54 (t in [0.4, 0.6]) stay on one pixel.
    EXPECT_LT(glm::length((*played)[40] - (*played)[52]), 0.05);
#endif
}

} // namespace
} // namespace mp::test
