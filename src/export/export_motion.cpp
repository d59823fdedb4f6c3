#include "export_motion.hpp"

#include "format_writers.hpp"

#include <core/format_number.hpp>
#include <core/motion.hpp>
#include <core/scene_json.hpp>
#include <io/file_io.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mp::exporting {

std::string_view to_string(ExportFormat f) {
    switch (f) {
    case ExportFormat::lottie:
        return "lottie";
    case ExportFormat::css:
        return "css";
    case ExportFormat::svg:
        return "svg";
    case ExportFormat::ae_keys:
        return "ae-keys";
    case ExportFormat::csv:
        return "csv";
    }
    return "lottie";
}

std::optional<ExportFormat> export_format_from_string(std::string_view name) {
    for (ExportFormat f : {ExportFormat::lottie, ExportFormat::css, ExportFormat::svg,
                           ExportFormat::ae_keys, ExportFormat::csv})
        if (to_string(f) == name) return f;
    return {};
}

std::string_view default_extension(ExportFormat f) {
    switch (f) {
    case ExportFormat::lottie:
        return ".json";
    case ExportFormat::css:
        return ".html";
    case ExportFormat::svg:
        return ".svg";
    case ExportFormat::ae_keys:
        return ".txt";
    case ExportFormat::csv:
        return ".csv";
    }
    return ".json";
}

Status validate(const ExportOptions& o, double duration) {
    if (!(o.fps > 0.0 && o.fps <= max_export_fps))
        return Error{"", "--fps",
                     "frames per second must be in (0, 1000], got " + format_number(o.fps)};
    if (o.width < 1 || o.height < 1 || o.width > max_export_size || o.height > max_export_size)
        return Error{"", "--size",
                     "width and height must be between 1 and " + std::to_string(max_export_size) +
                         " pixels, got " + std::to_string(o.width) + "x" +
                         std::to_string(o.height)};
    if (!(duration * o.fps < static_cast<double>(max_export_frames)))
        return Error{"", "--fps",
                     "duration " + format_number(duration) + " s x " + format_number(o.fps) +
                         " fps is more than " + std::to_string(max_export_frames) + " frames"};
    if (!(o.tolerance > 0.0 && o.tolerance <= 0.01))
        return Error{"", "tolerance", "must be in (0, 0.01], got " + format_number(o.tolerance)};
    return Status::ok();
}

std::string ExportResult::summary() const {
    return std::string(to_string(format)) + ": " + std::to_string(frames) + " frames, " +
           std::to_string(keys) + " keys, max position error " + format_number(max_error_px) +
           " px (" + format_number(max_error_fraction) + " of the path length)";
}

Expected<ExportResult> export_motion(const Scene& scene, const ExportOptions& options,
                                     std::span<const double> breakpoints) {
    if (Status s = validate(options, scene.motion.duration()); !s) return s.error();
    const Motion motion(scene);
    const ExportFraming framing =
        frame_export(scene, motion, options.width, options.height, options.fps);
    const ExportStyle style = renderer_style();
    const std::vector<glm::dvec2> reference = core_frame_positions(motion, framing);
    const BezierPath curve = curve_in_pixels(motion.curve(), framing);

    KeyFitOptions fit;
    fit.tolerance = options.tolerance;
    if (options.format == ExportFormat::lottie) fit.max_piece_px = options.lottie_max_piece_px;
    const std::vector<double> default_breaks = timing_breakpoints(motion.timing());
    const bool keyed = options.format == ExportFormat::lottie ||
                       options.format == ExportFormat::css || options.format == ExportFormat::svg;
    MotionKeys keys;
    if (keyed)
        keys = fit_motion_keys(motion, framing, breakpoints.empty() ? default_breaks : breakpoints,
                               fit);

    const ExportInput in{keys, curve, framing, style, reference};
    ExportResult r;
    r.format = options.format;
    r.frames = static_cast<long>(reference.size());
    r.keys = keyed ? keys.keys.size() : reference.size();
    r.path_length_px = framing.length_to_pixels(motion.length());
    std::vector<double> seconds;
    for (long n = 0; n < r.frames; ++n)
        seconds.push_back(framing.frame_seconds(n));
    Expected<Positions> played = Positions{};
    switch (options.format) {
    case ExportFormat::lottie:
        r.text = write_lottie(in);
        played = evaluate_lottie(r.text, r.frames);
        break;
    case ExportFormat::css:
        r.text = write_css_page(in);
        played = evaluate_css_page(r.text, seconds);
        break;
    case ExportFormat::svg:
        r.text = write_svg_animation(in);
        played = evaluate_svg_animation(r.text, seconds);
        break;
    case ExportFormat::ae_keys:
        r.text = write_ae_keys(in);
        played = evaluate_ae_keys(r.text);
        break;
    case ExportFormat::csv:
        r.text = write_frame_csv(in);
        played = evaluate_frame_csv(r.text);
        break;
    }
    if (!played) return played.error();
    if (played->size() != reference.size())
        return Error{"", "",
                     "our " + std::string(to_string(options.format)) + " evaluator read " +
                         std::to_string(played->size()) + " frames, expected " +
                         std::to_string(reference.size())};
    for (std::size_t n = 0; n < reference.size(); ++n)
        r.max_error_px = std::max(r.max_error_px, glm::length((*played)[n] - reference[n]));
    r.max_error_fraction = r.path_length_px > 0.0 ? r.max_error_px / r.path_length_px : 0.0;
    return r;
}

Status write_export_file(const std::filesystem::path& path, std::string_view contents) {
    return write_file_atomically(path, contents);
}

Expected<ExportResult> export_motion_file(const Scene& scene, const ExportOptions& options,
                                          const std::filesystem::path& path) {
    Expected<ExportResult> r = export_motion(scene, options);
    if (!r) return r;
    if (Status s = write_export_file(path, r->text); !s) return s.error();
    return r;
}

} // namespace mp::exporting
