// The one call behind `motionpath export` and the editor's File > Export: the scene's motion
// written in one format, checked by our own evaluator of that format against the core, written
// atomically.
//
//   ExportOptions o;  o.format = ExportFormat::lottie;  o.fps = 60;
//   Expected<ExportReport> r = export_motion_file(scene, o, "ball.json");
//   if (r) status_line(r->summary());  else show(r.error().describe());
#pragma once

#include "format_evaluators.hpp"
#include "motion_keys.hpp"

#include <core/expected.hpp>
#include <core/scene.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mp::exporting {

enum class ExportFormat { lottie, css, svg, ae_keys, csv };
std::string_view to_string(ExportFormat f); // "lottie", "css", "svg", "ae-keys", "csv"
std::optional<ExportFormat> export_format_from_string(std::string_view name);
std::string_view default_extension(ExportFormat f); // ".json", ".html", ".svg", ".txt", ".csv"

inline constexpr int max_export_size = 8192; // pixels, each side (as render --size)
inline constexpr double max_export_fps = 1000.0;
inline constexpr long max_export_frames = 1000000;

struct ExportOptions {
    ExportFormat format = ExportFormat::lottie;
    double fps = 60.0;
    int width = 800, height = 600;
    double tolerance = 1e-5; // key fit, fraction of the path length (motion_keys.hpp)
    // Lottie only: longest key path piece in pixels. rlottie's own arc-length approximation of
    // a key's spatial Bezier errs more on longer pieces: on the test set its ball was up to
    // 0.7 px off with 48 px pieces, 0.2 px with 16 px and 0.05 px with 4 px (docs/export.md).
    double lottie_max_piece_px = 16.0;
};
// Checks fps in (0, 1000], size 1..8192, the frame count, tolerance in (0, 0.01]. Error field
// "--fps", "--size" or "tolerance" (the CLI's option names).
Status validate(const ExportOptions& o, double duration);

struct ExportResult {
    std::string text;                // the file contents
    long frames = 0;                 // frames 0 .. frames - 1
    std::size_t keys = 0;            // key intervals (keyed formats), frames otherwise
    double max_error_px = 0.0;       // our evaluator of the file against the core, over all frames
    double max_error_fraction = 0.0; // the same over the path length in pixels (0 when no length)
    double path_length_px = 0.0;
    // "lottie: 181 frames, 12 keys, max position error 3.1e-05 px (4.2e-08 of the path length)"
    std::string summary() const;
    ExportFormat format = ExportFormat::lottie;
};

// Builds the file in memory and evaluates it. Precondition: validate(scene) and
// validate(options) are ok. `breakpoints`: normalized times where the timing is not smooth;
// empty means timing_breakpoints(the motion's keyed timing).
Expected<ExportResult> export_motion(const Scene& scene, const ExportOptions& options,
                                     std::span<const double> breakpoints = {});

// export_motion, then an atomic write to `path` (temporary file + rename; nothing half-written
// is left). Errors: bad options (validate), the evaluator refusing the file (a bug, reported),
// or the write (file name and system message).
Expected<ExportResult> export_motion_file(const Scene& scene, const ExportOptions& options,
                                          const std::filesystem::path& path);

// The one place exports write files; re-point it when file I/O moves.
Status write_export_file(const std::filesystem::path& path, std::string_view contents);

} // namespace mp::exporting
