// A video preview for `render --out FILE.mp4|FILE.gif`: raw RGBA frames streamed through a pipe
// to the `ffmpeg` program (Debian's, installed by scripts/dev), which encodes H.264 in MP4
// (yuv420p, which every player decodes; odd sizes padded by one pixel) or a palette-optimized
// GIF (palettegen + paletteuse over the whole clip). ffmpeg writes a temporary file beside the
// target that is renamed over it only when encoding succeeded, so nothing half-written is left.
#pragma once

#include <core/expected.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>

namespace mp::cli {

enum class VideoFormat { mp4, gif };
// By extension (case-insensitive): .mp4 or .gif; nullopt otherwise.
std::optional<VideoFormat> video_format_for(const std::filesystem::path& path);

class VideoWriter {
public:
    // Finds ffmpeg on PATH ("ffmpeg not found: install the Debian package ffmpeg" otherwise) and
    // starts it. width, height >= 1; fps > 0. Errors name the output file.
    static Expected<std::unique_ptr<VideoWriter>>
    open(const std::filesystem::path& out, VideoFormat format, int width, int height, double fps);
    ~VideoWriter(); // without finish(): stops ffmpeg and removes the temporary file
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // One frame, width x height x 4 bytes, top row first.
    Status write_frame(std::span<const std::uint8_t> rgba);
    // Closes the stream, waits for ffmpeg, renames the temporary file over the target.
    Status finish();

private:
    VideoWriter() = default;
    void abandon();
    std::FILE* m_pipe = nullptr;
    std::filesystem::path m_out, m_temp;
    std::size_t m_frame_bytes = 0;
};

} // namespace mp::cli
