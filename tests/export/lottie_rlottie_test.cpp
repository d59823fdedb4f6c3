// The Lottie export played by a real player: rlottie (Telegram's and Samsung's) renders every
// frame of every test scene at 800x600 and the ball's pixel centroid must be within 0.5 px of
// the core's position. The path layer is removed first so that only the ball covers pixels;
// the centroid weights each pixel by its alpha (coverage), whose mean over a disc is its centre.
#include "export_test_support.hpp"

#include <export/export_motion.hpp>
#include <export/export_framing.hpp>

#include <core/motion.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#ifdef MOTIONPATH_HAVE_RLOTTIE
#include <rlottie.h>
#endif

#include <cmath>
#include <cstdio>

namespace mp::test {
namespace {

using namespace mp::exporting;

constexpr double max_centroid_error_px = 0.5;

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

        nlohmann::ordered_json doc = nlohmann::ordered_json::parse(r->text);
        auto& layers = doc["layers"];
        for (auto it = layers.begin(); it != layers.end();)
            it = (*it)["nm"] == "path" ? layers.erase(it) : it + 1;
        auto anim = rlottie::Animation::loadFromData(doc.dump(), ns.name, "", false);
        ASSERT_TRUE(anim) << ns.name << ": rlottie refused the file";
        ASSERT_EQ(static_cast<long>(anim->totalFrame()), r->frames) << ns.name;

        const Motion motion(ns.scene);
        const ExportFraming framing = frame_export(ns.scene, motion, 800, 600, o.fps);
        const Positions core = core_frame_positions(motion, framing);
        std::vector<std::uint32_t> pixels(800 * 600);
        double worst = 0.0;
        long worst_frame = 0;
        for (long n = 0; n < r->frames; ++n) {
            std::fill(pixels.begin(), pixels.end(), 0u);
            rlottie::Surface surface(pixels.data(), 800, 600, 800 * 4);
            anim->renderSync(static_cast<std::size_t>(n), surface);
            double sum = 0.0, sx = 0.0, sy = 0.0;
            for (int y = 0; y < 600; ++y)
                for (int x = 0; x < 800; ++x) {
                    const double a = (pixels[static_cast<std::size_t>(y * 800 + x)] >> 24) / 255.0;
                    sum += a;
                    sx += a * (x + 0.5);
                    sy += a * (y + 0.5);
                }
            ASSERT_GT(sum, 100.0) << ns.name << " frame " << n << ": no ball drawn";
            const double e = std::hypot(sx / sum - core[static_cast<std::size_t>(n)].x,
                                        sy / sum - core[static_cast<std::size_t>(n)].y);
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

} // namespace
} // namespace mp::test
