// The video preview decoded by ffmpeg/ffprobe: frame count, duration, and the ball's position
// (the centroid of ball-coloured pixels) in a few decoded frames against the core's pixel.
#include "export_test_support.hpp"

#include <export/export_framing.hpp>

#include <core/motion.hpp>
#include <core/scene_json.hpp>
#include <io/scene_file.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace mp::test {
namespace {

using namespace mp::exporting;

std::string binary() {
    return MOTIONPATH_BINARY;
}

TEST(VideoFfmpeg, Mp4HasEveryFrameAndTheBallWhereTheCoreIs) {
    const auto ffmpeg = find_program("ffmpeg");
    const auto ffprobe = find_program("ffprobe");
    if (!ffmpeg || !ffprobe)
        GTEST_SKIP() << "ffmpeg/ffprobe not installed: the video test is skipped";
    TempDir dir;
    Scene scene = asset_scene("catmull-rom");
    scene.motion.set_duration(2.5);
    const auto scene_file = dir.path() / "scene.json";
    ASSERT_TRUE(write_scene_file(scene_file, scene).is_ok());
    const auto video = dir.path() / "preview.mp4";
    int code = 0;
    run_shell(binary() + " render " + scene_file.string() + " --out " + video.string() +
                  " --fps 24 --size 640x480 2>&1",
              code);
    ASSERT_EQ(code, 0);

    // 2.5 s at 24 fps: frames 0 .. 60, each 1/24 s long.
    const std::string probe =
        run_shell(*ffprobe +
                      " -v error -count_frames -select_streams v:0 -show_entries "
                      "stream=nb_read_frames,codec_name,pix_fmt,width,height -of default=nw=1 " +
                      video.string(),
                  code);
    ASSERT_EQ(code, 0);
    EXPECT_NE(probe.find("nb_read_frames=61"), std::string::npos) << probe;
    EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
    EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
    const std::string duration = run_shell(
        *ffprobe + " -v error -show_entries format=duration -of csv=p=0 " + video.string(), code);
    EXPECT_NEAR(std::atof(duration.c_str()), 61.0 / 24.0, 0.01) << duration;

    const std::string raw = run_shell(
        *ffmpeg + " -v error -i " + video.string() + " -f rawvideo -pix_fmt rgb24 - ", code);
    ASSERT_EQ(code, 0);
    const std::size_t frame_bytes = 640 * 480 * 3;
    ASSERT_EQ(raw.size(), 61 * frame_bytes);
    const Motion motion(scene);
    const ExportFraming framing = frame_export(scene, motion, 640, 480, 24.0);
    const Positions core = core_frame_positions(motion, framing);
    for (long n : {0L, 17L, 30L, 60L}) {
        const auto* px = reinterpret_cast<const unsigned char*>(raw.data()) + n * frame_bytes;
        double count = 0, sx = 0, sy = 0;
        for (int y = 0; y < 480; ++y)
            for (int x = 0; x < 640; ++x) {
                const unsigned char* p = px + (y * 640 + x) * 3;
                // Near the ball's pink-red (250, 64, 115): far from the curve's blue, the trace's
                // orange (242, 140, 51) and the grey grid, even after yuv420p's chroma blur.
                if (std::abs(p[0] - 250) < 40 && std::abs(p[1] - 64) < 40 &&
                    std::abs(p[2] - 115) < 40) {
                    ++count;
                    sx += x + 0.5;
                    sy += y + 0.5;
                }
            }
        ASSERT_GT(count, 100) << "frame " << n << ": no ball found";
        const glm::dvec2 c = core[static_cast<std::size_t>(n)];
        // Compression and the 1.5 px outline blur the edge; 1.5 px is far below one frame step.
        std::printf("ffmpeg mp4 frame %2ld: ball centroid %.3f px from the core\n", n,
                    std::hypot(sx / count - c.x, sy / count - c.y));
        EXPECT_NEAR(sx / count, c.x, 1.5) << "frame " << n;
        EXPECT_NEAR(sy / count, c.y, 1.5) << "frame " << n;
    }
}

TEST(VideoFfmpeg, GifHasEveryFrameWithAPalette) {
    const auto ffprobe = find_program("ffprobe");
    if (!ffprobe || !find_program("ffmpeg"))
        GTEST_SKIP() << "ffmpeg/ffprobe not installed: skipped";
    TempDir dir;
    const auto gif = dir.path() / "preview.gif";
    int code = 0;
    // demo.json: 4 s at 10 fps, frames 0 .. 40; an odd size is fine for GIF.
    const std::string err =
        run_shell(binary() + " render " + source_path_of("assets/scenes/demo.json") + " --out " +
                      gif.string() + " --fps 10 --size 321x241 2>&1",
                  code);
    ASSERT_EQ(code, 0) << err;
    const std::string probe =
        run_shell(*ffprobe +
                      " -v error -count_frames -select_streams v:0 -show_entries "
                      "stream=nb_read_frames,codec_name,width,height -of default=nw=1 " +
                      gif.string(),
                  code);
    EXPECT_NE(probe.find("codec_name=gif"), std::string::npos) << probe;
    EXPECT_NE(probe.find("nb_read_frames=41"), std::string::npos) << probe;
    EXPECT_NE(probe.find("width=321"), std::string::npos) << probe;
    // No temporary file is left beside it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);
}

TEST(VideoFfmpeg, MissingFfmpegIsAClearErrorAndNoFile) {
    TempDir dir;
    const auto video = dir.path() / "preview.gif";
    int code = 0;
    const std::string err = run_shell("PATH=" + dir.path().string() + " " + binary() + " render " +
                                          source_path_of("assets/scenes/demo.json") + " --out " +
                                          video.string() + " 2>&1",
                                      code);
    EXPECT_EQ(code, 2) << err;
    EXPECT_NE(err.find("ffmpeg not found"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(video));
}

} // namespace
} // namespace mp::test
