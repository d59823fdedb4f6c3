#include "video_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace mp::cli {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string full = dir + "/" + name;
        if (!dir.empty() && ::access(full.c_str(), X_OK) == 0) return full;
    }
    return {};
}

// Single quotes for /bin/sh ('\'' for a quote inside).
std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        if (c == '\'')
            q += "'\\''";
        else
            q += c;
    }
    q += '\'';
    return q;
}

// ffmpeg dying mid-stream must not kill us with SIGPIPE: the write fails with EPIPE instead.
struct IgnoreSigpipe {
    struct sigaction old {};
    IgnoreSigpipe() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        ::sigaction(SIGPIPE, &ignore, &old);
    }
    ~IgnoreSigpipe() { ::sigaction(SIGPIPE, &old, nullptr); }
};

} // namespace

std::optional<VideoFormat> video_format_for(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".mp4") return VideoFormat::mp4;
    if (ext == ".gif") return VideoFormat::gif;
    return {};
}

Expected<std::unique_ptr<VideoWriter>> VideoWriter::open(const fs::path& out, VideoFormat format,
                                                         int width, int height, double fps) {
    const auto ffmpeg = find_on_path("ffmpeg");
    if (!ffmpeg)
        return Error{out.string(), "",
                     "ffmpeg not found on PATH: a video needs the ffmpeg program (Debian package "
                     "ffmpeg; scripts/dev installs it)"};
    std::unique_ptr<VideoWriter> w(new VideoWriter());
    w->m_out = out;
    const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
    w->m_temp =
        dir / (std::string(".") + out.filename().string() + ".tmp-" + std::to_string(::getpid()));
    w->m_frame_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.17g", fps);
    std::string cmd = shell_quote(*ffmpeg) +
                      " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgba -s " +
                      std::to_string(width) + "x" + std::to_string(height) + " -r " + rate +
                      " -i -";
    if (format == VideoFormat::mp4)
        cmd += " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -preset veryfast -crf 18"
               " -pix_fmt yuv420p -movflags +faststart -f mp4 ";
    else
        cmd +=
            " -vf 'split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a'"
            " -f gif ";
    cmd += shell_quote(w->m_temp.string());
    w->m_pipe = ::popen(cmd.c_str(), "w");
    if (!w->m_pipe)
        return Error{out.string(), "", std::string("cannot start ffmpeg: ") + std::strerror(errno)};
    return w;
}

VideoWriter::~VideoWriter() {
    if (m_pipe) abandon();
}

void VideoWriter::abandon() {
    IgnoreSigpipe guard;
    ::pclose(m_pipe);
    m_pipe = nullptr;
    std::error_code ec;
    fs::remove(m_temp, ec);
}

Status VideoWriter::write_frame(std::span<const std::uint8_t> rgba) {
    if (!m_pipe) return Error{m_out.string(), "", "the video stream is closed"};
    if (rgba.size() != m_frame_bytes)
        return Error{m_out.string(), "",
                     "frame of " + std::to_string(rgba.size()) + " bytes, expected " +
                         std::to_string(m_frame_bytes)};
    IgnoreSigpipe guard;
    if (std::fwrite(rgba.data(), 1, rgba.size(), m_pipe) != rgba.size()) {
        abandon();
        return Error{m_out.string(), "", "ffmpeg stopped reading frames (see its message above)"};
    }
    return Status::ok();
}

Status VideoWriter::finish() {
    if (!m_pipe) return Error{m_out.string(), "", "the video stream is closed"};
    IgnoreSigpipe guard;
    const int status = ::pclose(m_pipe);
    m_pipe = nullptr;
    std::error_code ec;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        fs::remove(m_temp, ec);
        return Error{m_out.string(), "",
                     "ffmpeg failed to encode the video (exit status " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"};
    }
    fs::rename(m_temp, m_out, ec);
    if (ec) {
        fs::remove(m_temp, ec);
        return Error{m_out.string(), "",
                     "cannot rename the encoded video into place: " + ec.message()};
    }
    return Status::ok();
}

} // namespace mp::cli
