// FrameWriter and the PNG writer on their own: encoded frames decode to the pixels given
// (alpha dropped), writes are atomic, a failure is reported once and later frames are dropped.
#include <cli/frame_writer.hpp>
#include <cli/png_writer.hpp>

#include <stb/stb_image.h> // implementation in render_command_test.cpp

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mp::cli {
namespace {

namespace fs = std::filesystem;

// A deterministic, non-flat RGBA image (so a wrong row order or channel order shows).
std::vector<std::uint8_t> test_image(int w, int h, int seed) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 4];
            p[0] = static_cast<std::uint8_t>(x * 7 + seed);
            p[1] = static_cast<std::uint8_t>(y * 13 + 2 * seed);
            p[2] = static_cast<std::uint8_t>((x ^ y) + seed);
            p[3] = 255;
        }
    return px;
}

// "f<i>.png", appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "f" + std::string.
std::string frame_file(int i) {
    std::string name(1, 'f');
    name += std::to_string(i);
    name += ".png";
    return name;
}

class FrameWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "motionpath-frames-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir = pattern;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    fs::path dir;
};

void expect_decodes_to(const fs::path& file, int w, int h, const std::vector<std::uint8_t>& rgba) {
    int dw = 0, dh = 0, n = 0;
    unsigned char* data = stbi_load(file.c_str(), &dw, &dh, &n, 0);
    ASSERT_NE(data, nullptr) << file;
    EXPECT_EQ(dw, w);
    EXPECT_EQ(dh, h);
    EXPECT_EQ(n, 3) << "frames are written as RGB";
    bool same = true;
    for (int i = 0; i < w * h && same; ++i)
        for (int c = 0; c < 3; ++c)
            same = same && data[i * 3 + c] == rgba[static_cast<std::size_t>(i) * 4 + c];
    EXPECT_TRUE(same) << file << ": decoded pixels differ (PNG is lossless)";
    stbi_image_free(data);
}

TEST_F(FrameWriterTest, PngRoundTripsLosslessly) {
    const auto px = test_image(37, 23, 5);
    const fs::path file = dir / "one.png";
    ASSERT_TRUE(write_png_atomically(file, {37, 23, px}));
    expect_decodes_to(file, 37, 23, px);
    // Only the file itself: the temporary was renamed away.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// The filter drops alpha with overlapping 4-byte copies: alpha that differs from every colour
// byte must never reach the RGB of the pixel after it or of the row's last pixel, at widths 1
// and 2 (no interior pixel, only a last one) and single rows as well.
TEST_F(FrameWriterTest, AlphaNeverLeaksIntoTheColourOfNarrowAndFlatImages) {
    for (const auto& [w, h] :
         {std::pair{1, 1}, std::pair{1, 7}, std::pair{2, 5}, std::pair{9, 1}, std::pair{5, 4}}) {
        auto px = test_image(w, h, 3 * w + h);
        for (std::size_t i = 3; i < px.size(); i += 4)
            px[i] = static_cast<std::uint8_t>(200 - i); // differs from the colours around it
        const fs::path file =
            dir / ("alpha" + std::to_string(w) + "x" + std::to_string(h) + ".png");
        ASSERT_TRUE(write_png_atomically(file, {w, h, px}));
        expect_decodes_to(file, w, h, px);
    }
}

// The zlib stream in IDAT carries our own Adler-32 (zlib itself writes a raw stream): it must be
// the checksum of the inflated scanlines, computed here the slow way, byte by byte, for a frame
// that is mostly zero after filtering (the zero-chunk shortcut, many 5552-byte reductions) and a
// small busy one (no shortcut, a tail shorter than 16 bytes).
TEST_F(FrameWriterTest, ZlibStreamCarriesTheAdler32OfTheScanlines) {
    const auto idat_of = [](const std::vector<std::uint8_t>& png) {
        std::vector<std::uint8_t> data;
        for (std::size_t at = 8; at + 12 <= png.size();) {
            const std::size_t length = (std::size_t{png[at]} << 24) |
                                       (std::size_t{png[at + 1]} << 16) |
                                       (std::size_t{png[at + 2]} << 8) | png[at + 3];
            if (std::equal(png.begin() + at + 4, png.begin() + at + 8, "IDAT"))
                data.insert(data.end(), png.begin() + at + 8, png.begin() + at + 8 + length);
            at += 12 + length;
        }
        return data;
    };
    std::vector<std::uint8_t> flat(static_cast<std::size_t>(800) * 600 * 4, 40);
    for (std::size_t i = 0; i < flat.size(); i += 4 * 997)
        flat[i] = 200; // a few dots, so not every chunk is zero
    const std::vector<std::pair<int, int>> sizes{{800, 600}, {37, 23}};
    for (const auto& [w, h] : sizes) {
        const std::vector<std::uint8_t> px = w == 800 ? flat : test_image(w, h, 9);
        const std::vector<std::uint8_t> idat = idat_of(encode_png({w, h, px}));
        ASSERT_GT(idat.size(), 6u);
        EXPECT_EQ(idat[0], 0x78);
        EXPECT_EQ((idat[0] * 256 + idat[1]) % 31, 0) << "zlib header check bits";
        int length = 0;
        char* scanlines = stbi_zlib_decode_malloc(reinterpret_cast<const char*>(idat.data()),
                                                  static_cast<int>(idat.size()), &length);
        ASSERT_NE(scanlines, nullptr);
        EXPECT_EQ(length, h * (1 + 3 * w));
        std::uint32_t a = 1, b = 0;
        for (int i = 0; i < length; ++i) {
            a = (a + static_cast<unsigned char>(scanlines[i])) % 65521;
            b = (b + a) % 65521;
        }
        stbi_image_free(scanlines);
        const std::size_t n = idat.size();
        const std::uint32_t stored = (std::uint32_t{idat[n - 4]} << 24) |
                                     (std::uint32_t{idat[n - 3]} << 16) |
                                     (std::uint32_t{idat[n - 2]} << 8) | idat[n - 1];
        EXPECT_EQ(stored, (b << 16) | a) << w << "x" << h;
    }
}

// A canvas-like frame: flat background, a bright stroke, and rows where a channel drops from 255
// to 0 (filter "up" subtracts modulo 256). It decodes exactly and compresses well.
TEST_F(FrameWriterTest, FlatFrameWithStrokesRoundTripsAndCompresses) {
    const int w = 800, h = 600;
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 4];
            const bool stroke = std::abs(x - 4 * y / 3) < 3;
            p[0] = stroke ? 250 : 30;
            p[1] = (y / 50) % 2 == 0 ? 255 : 0;
            p[2] = static_cast<std::uint8_t>(stroke ? 40 + x % 7 : 33);
            p[3] = 255;
        }
    const fs::path file = dir / "canvas.png";
    ASSERT_TRUE(write_png_atomically(file, {w, h, px}));
    expect_decodes_to(file, w, h, px);
    EXPECT_LT(fs::file_size(file), static_cast<std::uintmax_t>(w) * h * 3 / 20);
}

TEST_F(FrameWriterTest, WritesEveryFrameOnWorkerThreads) {
    std::vector<std::vector<std::uint8_t>> images;
    {
        FrameWriter writer(3, 2);
        for (int i = 0; i < 12; ++i) {
            images.push_back(test_image(16, 9, i));
            std::vector<std::uint8_t> buffer = writer.take_buffer(); // recycled or empty
            buffer = images.back();
            writer.submit(dir / frame_file(i), 16, 9, std::move(buffer));
        }
        ASSERT_TRUE(writer.finish());
        EXPECT_FALSE(writer.failed());
        EXPECT_EQ(writer.written().size(), 12u);
    }
    for (int i = 0; i < 12; ++i)
        expect_decodes_to(dir / frame_file(i), 16, 9, images[static_cast<std::size_t>(i)]);
}

TEST_F(FrameWriterTest, AFailureIsReportedAndLaterFramesAreDropped) {
    FrameWriter writer(1, 1);
    writer.submit(dir / "ok.png", 8, 8, test_image(8, 8, 1));
    ASSERT_TRUE(writer.finish());
    writer.submit(dir / "missing" / "bad.png", 8, 8, test_image(8, 8, 2));
    const Status failed = writer.finish();
    ASSERT_FALSE(failed);
    EXPECT_NE(failed.error().file.find("bad.png"), std::string::npos);
    EXPECT_NE(failed.error().message.find("cannot create file"), std::string::npos)
        << failed.error().message;
    EXPECT_TRUE(writer.failed());
    writer.submit(dir / "after.png", 8, 8, test_image(8, 8, 3));
    EXPECT_FALSE(writer.finish());
    EXPECT_FALSE(fs::exists(dir / "after.png")) << "frames after a failure are dropped";
    EXPECT_EQ(writer.written(), std::vector<fs::path>{dir / "ok.png"});
}

} // namespace
} // namespace mp::cli
