// `motionpath render`: the canvas (and with --plot the velocity and distance plots) rendered
// headless on OSMesa, as one PNG or as a frame sequence. No display is needed.
//
//   motionpath render SCENE --out FILE.png [--t T] [--size WxH] [--plot]
//   motionpath render SCENE --out-dir DIR --fps F [--size WxH] [--plot]
//
// Everything the user gives is checked before any file is created; a failure while writing
// removes every frame this run wrote (and the output directory, if this run created it).
#include "cli.hpp"
#include "command_args.hpp"
#include "frame_writer.hpp"
#include "png_writer.hpp"
#include "video_writer.hpp"

#include <core/motion.hpp>
#include <io/image_file.hpp>
#include <io/scene_file.hpp>
#include <render/canvas_renderer.hpp>
#include <render/offscreen_osmesa.hpp>
#include <render/plot_renderer.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

namespace mp::cli {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view usage =
    "usage: motionpath render SCENE --out FILE.png [--t T] [--size WxH] [--plot]\n"
    "       motionpath render SCENE --out-dir DIR --fps F [--size WxH] [--plot]\n"
    "       motionpath render SCENE --out FILE.mp4|FILE.gif [--fps F] [--size WxH] [--plot]\n"
    "  --out FILE     one frame at normalized time T (default 0) as a PNG\n"
    "  --out-dir DIR  the whole motion as DIR/frame_0000.png ..., frame n at n / F seconds for\n"
    "                 n = 0 .. floor(duration x F), named by frame number; DIR is created when\n"
    "                 missing\n"
    "  --out FILE.mp4|.gif  a video preview through ffmpeg (H.264 yuv420p, or a palette GIF):\n"
    "                 frame n at n / F seconds (F default 30), n = 0 .. floor(duration x F)\n"
    "  --size WxH     image size in pixels, 1..8192 each (default 800x600)\n"
    "  --plot         velocity-time and distance-time plots beside the canvas (35% of the width)\n";

constexpr double max_fps = 1000.0;
constexpr long max_frames = 1000000;
constexpr double plot_fraction = 0.35; // of the width, for the plots when --plot is given
constexpr int min_plot_width = 320, min_plot_height = 200;

struct Options {
    fs::path scene;
    std::optional<fs::path> out;
    std::optional<fs::path> out_dir;
    double t = 0.0;
    bool t_given = false;
    std::optional<double> fps;
    int width = 800, height = 600;
    bool plot = false;
};

// A bad-usage message with the command's prefix.
struct UsageError {
    std::string message;
};

std::optional<double> parse_double(std::string_view text) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return {};
    return v;
}

// The shared tokenizer (command_args.hpp) reads the words; the checks here are render's own.
std::optional<UsageError> parse(std::span<const std::string_view> args, Options& o) {
    static constexpr std::array<OptionSpec, 6> options{
        {{"--out"}, {"--out-dir"}, {"--t"}, {"--fps"}, {"--size"}, {"--plot", false}}};
    const Expected<ParsedArgs> parsed = parse_args(args, options);
    if (!parsed) return UsageError{parsed.error().describe()};
    if (parsed->positional.size() > 1)
        return UsageError{"unexpected argument '" + std::string(parsed->positional[1]) +
                          "' (only one SCENE is read)"};
    const bool have_scene = !parsed->positional.empty();
    if (have_scene) o.scene = fs::path(std::string(parsed->positional[0]));
    o.plot = parsed->has("--plot");
    if (auto v = parsed->value("--out")) o.out = fs::path(std::string(*v));
    if (auto v = parsed->value("--out-dir")) o.out_dir = fs::path(std::string(*v));
    if (auto v = parsed->value("--t")) {
        const auto t = parse_double(*v);
        if (!t || *t < 0.0 || *t > 1.0)
            return UsageError{"--t: expected a normalized time in [0, 1], got '" + std::string(*v) +
                              "'"};
        o.t = *t;
        o.t_given = true;
    }
    if (auto v = parsed->value("--fps")) {
        const auto fps = parse_double(*v);
        if (!fps || *fps <= 0.0 || *fps > max_fps)
            return UsageError{"--fps: expected frames per second in (0, " +
                              std::to_string(static_cast<int>(max_fps)) + "], got '" +
                              std::string(*v) + "'"};
        o.fps = *fps;
    }
    if (auto v = parsed->value("--size")) {
        const Expected<PixelSize> size = parse_size("--size", *v, OffscreenContext::max_size);
        if (!size) return UsageError{size.error().describe()};
        o.width = size->width;
        o.height = size->height;
    }
    if (!have_scene) return UsageError{"missing SCENE"};
    if (o.out.has_value() == o.out_dir.has_value())
        return UsageError{"give exactly one of --out FILE.png or --out-dir DIR"};
    if (o.out_dir && !o.fps) return UsageError{"--out-dir needs --fps F"};
    const bool video = o.out && video_format_for(*o.out).has_value();
    if (o.out && o.fps && !video)
        return UsageError{"--fps is for --out-dir or a video; --out FILE.png renders one frame"};
    if (video && o.t_given) return UsageError{"--t is for --out FILE.png; a video renders every t"};
    if (o.out_dir && o.t_given) return UsageError{"--t is for --out; --out-dir renders every t"};
    if (o.plot && (o.width < min_plot_width || o.height < min_plot_height))
        return UsageError{"--plot needs a size of at least " + std::to_string(min_plot_width) +
                          "x" + std::to_string(min_plot_height) + ", got " +
                          std::to_string(o.width) + "x" + std::to_string(o.height)};
    return {};
}

std::string system_message(std::error_code ec) {
    return ec.message();
}

// Creates and removes a probe file: the only reliable answer to "can I write here" (permissions,
// read-only mounts, ACLs).
std::optional<std::string> check_writable_directory(const fs::path& dir) {
    const fs::path probe = dir / (".motionpath-write-test." + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) return std::error_code(errno, std::generic_category()).message();
    ::close(fd);
    ::unlink(probe.c_str());
    return {};
}

// Directories this run created, deepest last, so a failure can remove them again.
struct CreatedDirectories {
    std::vector<fs::path> paths;
    void remove_all_empty() {
        std::error_code ec;
        for (auto it = paths.rbegin(); it != paths.rend(); ++it)
            fs::remove(*it, ec); // only if empty
    }
};

std::optional<std::string> prepare_out_dir(const fs::path& dir, CreatedDirectories& created) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) return "exists and is not a directory";
    } else {
        // Create the missing tail of the path, remembering each level for the clean-up.
        std::vector<fs::path> missing;
        for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec);
             p = p.parent_path()) {
            missing.push_back(p);
            if (p == p.parent_path()) break;
        }
        for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
            if (!fs::create_directory(*it, ec) && ec) {
                created.remove_all_empty();
                return "cannot create directory: " + system_message(ec);
            }
            created.paths.push_back(*it);
        }
    }
    if (auto why = check_writable_directory(dir)) {
        created.remove_all_empty();
        return "not writable: " + *why;
    }
    return {};
}

std::optional<std::string> check_out_file(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec)) return "is a directory";
    const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        return "its directory " + parent.string() + " does not exist";
    if (auto why = check_writable_directory(parent))
        return "its directory is not writable: " + *why;
    return {};
}

std::string frame_name(long index, int digits) {
    std::string number = std::to_string(index);
    if (static_cast<int>(number.size()) < digits)
        number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
    return "frame_" + number + ".png";
}

// Everything needed to draw one frame of the scene at some t.
class FrameRenderer {
public:
    // An image of the scene (sprite, reference) that cannot be read is a warning on `warn`; the
    // frames are drawn without it (the arrow stands in for a sprite).
    static std::optional<FrameRenderer> create(const Scene& scene, const Options& o,
                                               std::string& error, std::ostream& warn) {
        FrameRenderer r;
        auto ctx = OffscreenContext::create(o.width, o.height);
        if (!ctx) {
            error = ctx.error().message;
            return {};
        }
        r.m_context = std::move(ctx).value();
        r.m_canvas = CanvasRenderer::create(&error);
        if (!r.m_canvas) return {};
        r.m_scene = &scene;
        r.m_motion.emplace(scene);
        r.m_canvas_width =
            o.plot ? static_cast<int>(std::lround(o.width * (1.0 - plot_fraction))) : o.width;
        if (o.plot) {
            r.m_plots = PlotRenderer::create(&error);
            if (!r.m_plots) return {};
            r.m_series = PlotSeries::compute(*r.m_motion);
        }
        const glm::dvec2 canvas(r.m_canvas_width, o.height);
        const SceneBounds box = scene_bounds(scene, r.m_motion->curve(), r.m_style.tangent_scale);
        r.m_view = ViewTransform::fit(box.lo, box.hi, canvas);
        r.load_images(o.scene, warn);
        r.m_size = {o.width, o.height};
        return r;
    }

    // Renders the frame at t and reads it into `rgba` (top row first).
    void render(double t, std::vector<std::uint8_t>& rgba) {
        CanvasFrame frame;
        frame.scene = m_scene;
        frame.motion = &*m_motion;
        frame.t = t;
        const MotionSample sample = m_motion->at(std::clamp(t, 0.0, 1.0));
        frame.sample = &sample;
        const ObjectDrawing object =
            object_drawing(m_scene->object, m_heading, *m_motion, sample, pixels_of(m_sprite));
        frame.object = &object;
        ReferenceLayer reference;
        if (m_reference) {
            reference = reference_layer(*m_scene->reference_image, pixels_of(m_reference));
            frame.reference = &reference;
        }
        m_canvas->draw(frame, m_view, m_style, {0, 0});
        if (m_plots)
            m_plots->draw(m_series, t, {m_canvas_width, 0}, {m_size.x - m_canvas_width, m_size.y});
        m_context->read_rgba(rgba);
    }

private:
    FrameRenderer() = default;
    static ImagePixels pixels_of(const std::optional<RgbaImage>& image) {
        if (!image) return {};
        return {image->rgba.data(), image->width, image->height, 0};
    }
    void load_images(const fs::path& scene_file, std::ostream& warn) {
        // The ball has no heading (object_drawing reads the track only for an arrow or a sprite).
        if (m_scene->object.shape != ObjectShape::ball)
            m_heading = make_heading_track(*m_motion, heading_options(m_scene->object));
        if (m_scene->object.shape == ObjectShape::sprite) {
            Expected<RgbaImage> sprite =
                read_image_file(resolve_scene_relative(scene_file, m_scene->object.sprite));
            if (sprite)
                m_sprite = std::move(sprite).value();
            else
                warn << "motionpath render: warning: /object/sprite: " << sprite.error().describe()
                     << " (drawn as an arrow)\n";
        }
        if (const auto& spec = m_scene->reference_image) {
            Expected<RgbaImage> image =
                read_image_file(resolve_scene_relative(scene_file, spec->path));
            if (image)
                m_reference = std::move(image).value();
            else
                warn << "motionpath render: warning: /reference_image/path: "
                     << image.error().describe() << " (drawn without it)\n";
        }
    }
    HeadingTrack m_heading;
    std::optional<RgbaImage> m_sprite, m_reference;
    std::unique_ptr<OffscreenContext> m_context;
    std::unique_ptr<CanvasRenderer> m_canvas;
    std::unique_ptr<PlotRenderer> m_plots;
    const Scene* m_scene = nullptr;
    std::optional<Motion> m_motion;
    PlotSeries m_series;
    CanvasStyle m_style;
    ViewTransform m_view;
    glm::ivec2 m_size{0};
    int m_canvas_width = 0;
};

int render_one(const Scene& scene, const Options& o, std::ostream& err) {
    if (auto why = check_out_file(*o.out)) {
        err << "motionpath render: --out " << o.out->string() << ": " << *why << "\n";
        return exit_bad_input;
    }
    std::string error;
    auto renderer = FrameRenderer::create(scene, o, error, err);
    if (!renderer) {
        err << "motionpath render: " << error << "\n";
        return exit_internal_error;
    }
    std::vector<std::uint8_t> rgba;
    renderer->render(o.t, rgba);
    const Status written = write_png_atomically(*o.out, RgbaView{o.width, o.height, rgba});
    if (!written) {
        err << "motionpath render: " << written.error().describe() << "\n";
        return exit_bad_input;
    }
    err << "render: wrote " << o.out->string() << " (" << o.width << "x" << o.height
        << ", t = " << o.t << ")\n";
    return exit_ok;
}

int render_sequence(const Scene& scene, const Options& o, std::ostream& err) {
    const double duration = scene.motion.duration();
    if (!(std::floor(duration * *o.fps) + 1.0 <= static_cast<double>(max_frames))) {
        err << "motionpath render: duration " << duration << " s x " << *o.fps
            << " fps is more than " << max_frames << " frames\n";
        return exit_bad_input;
    }
    // Frames 0 .. floor(duration F), frame n at n / F seconds (a 24 fps timeline's frames).
    const long frames = last_frame_of(duration, *o.fps) + 1;
    int digits = 4;
    for (long n = frames - 1; n >= 10000; n /= 10)
        ++digits;

    CreatedDirectories created;
    if (auto why = prepare_out_dir(*o.out_dir, created)) {
        err << "motionpath render: --out-dir " << o.out_dir->string() << ": " << *why << "\n";
        return exit_bad_input;
    }
    std::string error;
    auto renderer = FrameRenderer::create(scene, o, error, err);
    if (!renderer) {
        created.remove_all_empty();
        err << "motionpath render: " << error << "\n";
        return exit_internal_error;
    }

    // Encoders on every core: the render thread mostly waits on llvmpipe's own threads, and the
    // bounded queue makes it wait instead of piling up frames when encoding is the slower side.
    const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    FrameWriter writer(threads, 2 * threads + 2);
    const auto start = std::chrono::steady_clock::now();
    auto last_progress = start;
    bool progress_shown = false;
    for (long i = 0; i < frames && !writer.failed(); ++i) {
        // Frame i at i / F seconds, from i (never accumulated); t = that over the duration.
        const double t = std::min(frame_time(i, *o.fps) / duration, 1.0);
        std::vector<std::uint8_t> rgba = writer.take_buffer();
        renderer->render(t, rgba);
        writer.submit(*o.out_dir / frame_name(i, digits), o.width, o.height, std::move(rgba));
        const auto now = std::chrono::steady_clock::now();
        if (now - last_progress > std::chrono::milliseconds(250) || i + 1 == frames) {
            err << "\rrender: frame " << (i + 1) << "/" << frames << std::flush;
            last_progress = now;
            progress_shown = true;
        }
    }
    if (progress_shown) err << "\n";
    const Status status = writer.finish();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!status) {
        for (const fs::path& p : writer.written()) {
            std::error_code ec;
            fs::remove(p, ec);
        }
        created.remove_all_empty();
        err << "motionpath render: " << status.error().describe()
            << " (removed the frames written by this run)\n";
        return exit_bad_input;
    }
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.2f s, %.1f frames/s", seconds,
                  frames / std::max(seconds, 1e-9));
    err << "render: wrote " << frames << " frames (" << o.width << "x" << o.height << ") to "
        << o.out_dir->string() << " in " << rate << "\n";
    return exit_ok;
}

// A video through ffmpeg (video_writer.hpp): frame n at n / fps seconds, n = 0 .. floor(d fps).
int render_video(const Scene& scene, const Options& o, std::ostream& err) {
    if (auto why = check_out_file(*o.out)) {
        err << "motionpath render: --out " << o.out->string() << ": " << *why << "\n";
        return exit_bad_input;
    }
    const double fps = o.fps.value_or(30.0), d = scene.motion.duration();
    const double exact = d * fps;
    if (!(exact < static_cast<double>(max_frames))) {
        err << "motionpath render: duration " << d << " s x " << fps << " fps is more than "
            << max_frames << " frames\n";
        return exit_bad_input;
    }
    const long last = last_frame_of(d, fps);
    auto video = VideoWriter::open(*o.out, *video_format_for(*o.out), o.width, o.height, fps);
    if (!video) {
        err << "motionpath render: " << video.error().describe() << "\n";
        return exit_bad_input;
    }
    std::string error;
    auto renderer = FrameRenderer::create(scene, o, error, err);
    if (!renderer) {
        err << "motionpath render: " << error << "\n";
        return exit_internal_error;
    }
    std::vector<std::uint8_t> rgba;
    for (long n = 0; n <= last; ++n) {
        renderer->render(std::min(1.0, frame_time(n, fps) / d), rgba);
        if (Status s = (*video)->write_frame(rgba); !s) {
            err << "motionpath render: " << s.error().describe() << "\n";
            return exit_bad_input;
        }
    }
    if (Status s = (*video)->finish(); !s) {
        err << "motionpath render: " << s.error().describe() << "\n";
        return exit_bad_input;
    }
    err << "render: wrote " << o.out->string() << " (" << (last + 1) << " frames, " << o.width
        << "x" << o.height << ", " << fps << " fps)\n";
    return exit_ok;
}

} // namespace

int render_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        out << usage;
        return exit_ok;
    }
    Options o;
    if (auto e = parse(args, o)) {
        err << "motionpath render: " << e->message << "\n" << usage;
        return exit_bad_input;
    }
    const Expected<Scene> scene = read_scene_file(o.scene);
    if (!scene) {
        err << "motionpath render: " << scene.error().describe() << "\n";
        return exit_bad_input;
    }
    if (o.out && video_format_for(*o.out)) return render_video(*scene, o, err);
    return o.out ? render_one(*scene, o, err) : render_sequence(*scene, o, err);
}

} // namespace mp::cli
