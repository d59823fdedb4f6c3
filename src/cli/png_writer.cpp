#include "png_writer.hpp"

#include "io/file_io.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstring>
#include <string>

namespace mp::cli {

namespace {

// zlib's fastest level, its largest window, a small hash table (memLevel 6), and PNG filter "up"
// on every row (each byte minus the one above it). Measured on 800 x 600 canvas frames (large flat
// areas, anti-aliased strokes): "up" turns the flat areas into runs of zeros, which makes the files
// a quarter smaller than filter "none" and the deflate faster; smaller windows were slower; Z_RLE
// made the files 1.7 times larger for no gain in speed. A per-row filter trial (what libpng and
// stb do by default) costs more than the deflate itself here. memLevel 6 (a 2^13-entry hash, 16 KB
// cleared per frame, against 2^16 and 128 KB at 9) took 36 % fewer instructions in deflate for
// files 0.4 % smaller on demo frames (callgrind, docs/rendering.md); 5 and 4 gained nothing more
// and made files larger.
constexpr int deflate_level = Z_BEST_SPEED;
constexpr int deflate_window_bits = 15;
constexpr int deflate_mem_level = 6;

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    out.push_back(static_cast<std::uint8_t>(v >> 24));
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v));
}

// A PNG chunk: length, type, data, CRC-32 of type and data (PNG spec, section 5.3). The data is
// already in `out` from `data_start` on, after 8 reserved bytes for the length and type.
void close_chunk(std::vector<std::uint8_t>& out, std::size_t chunk_start) {
    const std::size_t length = out.size() - chunk_start - 8;
    for (int i = 0; i < 4; ++i)
        out[chunk_start + static_cast<std::size_t>(i)] =
            static_cast<std::uint8_t>(length >> (24 - 8 * i));
    const std::uint8_t* type = out.data() + chunk_start + 4;
    const uLong crc = ::crc32(::crc32(0L, Z_NULL, 0), type, static_cast<uInt>(length + 4));
    put_u32(out, static_cast<std::uint32_t>(crc));
}

std::size_t open_chunk(std::vector<std::uint8_t>& out, const char (&type)[5]) {
    const std::size_t start = out.size();
    out.insert(out.end(), 4, 0);
    out.insert(out.end(), type, type + 4);
    return start;
}

// Adler-32 (RFC 1950, section 8.2): a = 1 + the sum of the bytes, b = the sum of the a's, both
// modulo 65521. Filtered canvas frames are mostly zero bytes, and 16 zero bytes leave a as it is
// and add 16 a to b: such chunks cost two loads and a test. Sums are reduced every 5552 bytes,
// zlib's bound for b staying below 2^32 whatever the bytes (347 chunks of 16).
std::uint32_t adler32_of(const std::vector<std::uint8_t>& data) {
    constexpr std::uint32_t modulus = 65521;
    constexpr std::size_t chunk = 16;
    constexpr std::size_t chunks_per_reduction = 347;
    std::uint32_t a = 1, b = 0;
    const std::uint8_t* p = data.data();
    std::size_t left = data.size();
    while (left >= chunk) {
        std::size_t n = std::min(left / chunk, chunks_per_reduction);
        left -= n * chunk;
        for (; n > 0; --n, p += chunk) {
            std::uint64_t lo, hi;
            std::memcpy(&lo, p, 8);
            std::memcpy(&hi, p + 8, 8);
            if ((lo | hi) == 0) {
                b += chunk * a;
                continue;
            }
            for (std::size_t i = 0; i < chunk; ++i) {
                a += p[i];
                b += a;
            }
        }
        a %= modulus;
        b %= modulus;
    }
    for (; left > 0; --left, ++p) {
        a += *p;
        b += a;
    }
    a %= modulus;
    b %= modulus;
    return (b << 16) | a;
}

// One deflate state per encoding thread, reset between frames instead of re-allocated.
class Deflater {
public:
    Deflater() {
        // Negative window bits: a raw deflate stream, wrapped below with our own zlib header and
        // Adler-32 (zlib's scalar Adler-32 was 18 % of the deflate's instructions).
        m_ok = ::deflateInit2(&m_stream, deflate_level, Z_DEFLATED, -deflate_window_bits,
                              deflate_mem_level, Z_DEFAULT_STRATEGY) == Z_OK;
    }
    ~Deflater() {
        if (m_ok) ::deflateEnd(&m_stream);
    }
    Deflater(const Deflater&) = delete;
    Deflater& operator=(const Deflater&) = delete;

    // Appends the zlib stream of `data` to `out`; false on failure.
    bool compress(const std::vector<std::uint8_t>& data, std::vector<std::uint8_t>& out) {
        if (!m_ok || ::deflateReset(&m_stream) != Z_OK) return false;
        // Deflated into a scratch buffer of the worst-case size that is kept between frames
        // (zero-filling 1.4 MB per frame showed in the profile), then copied: frames compress
        // about 30:1.
        // The zlib wrapper (RFC 1950): CMF 0x78 (deflate, 32 KB window), FLG 0x01 (fastest
        // level, no dictionary, check bits making 0x7801 a multiple of 31), the raw stream, then
        // the Adler-32 of the data, most significant byte first: the bytes zlib writes itself.
        out.push_back(0x78);
        out.push_back(0x01);
        const std::size_t bound = ::deflateBound(&m_stream, static_cast<uLong>(data.size()));
        if (m_scratch.size() < bound) m_scratch.resize(bound);
        m_stream.next_in = const_cast<Bytef*>(data.data());
        m_stream.avail_in = static_cast<uInt>(data.size());
        m_stream.next_out = m_scratch.data();
        m_stream.avail_out = static_cast<uInt>(bound);
        // deflateBound guarantees room for the whole stream in one call.
        if (::deflate(&m_stream, Z_FINISH) != Z_STREAM_END) return false;
        out.insert(out.end(), m_scratch.begin(),
                   m_scratch.begin() + static_cast<std::ptrdiff_t>(m_stream.total_out));
        put_u32(out, adler32_of(data));
        return true;
    }

private:
    z_stream m_stream{};
    std::vector<std::uint8_t> m_scratch;
    bool m_ok = false;
};

} // namespace

std::vector<std::uint8_t> encode_png(RgbaView image) {
    assert(image.width >= 1 && image.height >= 1 && "encode_png: empty image");
    assert(image.pixels.size() ==
               static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4 &&
           "encode_png: pixel buffer size does not match width * height * 4");
    const auto width = static_cast<std::size_t>(image.width);
    const auto height = static_cast<std::size_t>(image.height);
    // The filtered scanlines (filter type byte 2 "up", then RGB minus the row above; the first
    // row's "above" is zero), in one scratch buffer per encoding thread kept between frames: no
    // 1.4 MB allocation (and its page faults) per frame.
    thread_local std::vector<std::uint8_t> raw;
    thread_local std::vector<std::uint8_t> difference; // one RGBA row minus the row above
    thread_local Deflater deflater;
    const std::size_t row = 1 + 3 * width;
    const std::size_t stride = 4 * width;
    raw.resize(row * height);
    difference.resize(stride);
    const std::uint8_t* src = image.pixels.data();
    for (std::size_t y = 0; y < height; ++y) {
        const std::uint8_t* line = src + y * stride;
        // Two passes that each compile to tight loops: the subtraction over whole RGBA rows
        // (modulo 256, as the filter is defined; vectorized), then the alpha bytes dropped with one
        // 4-byte copy per pixel, each overlapping the next pixel's first byte, which that pixel's
        // copy then overwrites (the last pixel copies 3). About a third of the instructions of a
        // per-channel loop.
        const std::uint8_t* rgba = line;
        if (y > 0) {
            const std::uint8_t* above = line - stride;
            std::uint8_t* d = difference.data();
            for (std::size_t i = 0; i < stride; ++i)
                d[i] = static_cast<std::uint8_t>(line[i] - above[i]);
            rgba = d;
        }
        std::uint8_t* dst = raw.data() + y * row;
        *dst++ = 2;
        for (std::size_t x = 0; x + 1 < width; ++x)
            std::memcpy(dst + 3 * x, rgba + 4 * x, 4);
        std::memcpy(dst + 3 * (width - 1), rgba + 4 * (width - 1), 3);
    }
    std::vector<std::uint8_t> png;
    png.reserve(raw.size() / 16 + 1024);
    static constexpr std::array<std::uint8_t, 8> signature{137, 80, 78, 71, 13, 10, 26, 10};
    png.insert(png.end(), signature.begin(), signature.end());
    // IHDR: size, bit depth 8, colour type 2 (RGB), deflate, adaptive filtering, no interlace.
    const std::size_t ihdr = open_chunk(png, "IHDR");
    put_u32(png, static_cast<std::uint32_t>(width));
    put_u32(png, static_cast<std::uint32_t>(height));
    png.insert(png.end(), {8, 2, 0, 0, 0});
    close_chunk(png, ihdr);
    const std::size_t idat = open_chunk(png, "IDAT");
    if (!deflater.compress(raw, png)) return {};
    close_chunk(png, idat);
    close_chunk(png, open_chunk(png, "IEND"));
    return png;
}

Status write_png_atomically(const std::filesystem::path& path, RgbaView image) {
    const std::vector<std::uint8_t> png = encode_png(image);
    if (png.empty()) return Error{path.string(), "", "PNG encoding failed (out of memory)"};
    // The one atomic writer (src/io): special files, links and owners are left alone there.
    return write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()),
        WriteSync::unflushed);
}

} // namespace mp::cli
