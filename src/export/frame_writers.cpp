// The per-frame formats: After Effects keyframe data and CSV. Both hold the core's position at
// every frame, so their only error is the printed precision.
#include "format_writers.hpp"

#include <charconv>

namespace mp::exporting {

namespace {

std::string g17(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
    return std::string(buf, r.ptr);
}

} // namespace

std::string write_ae_keys(const ExportInput& in) {
    const ExportFraming& f = in.framing;
    // The clipboard format After Effects reads on paste: tab-separated, a header block, one row
    // per key (frame, x, y, z) for the Position property, and the end marker.
    std::string text = "Adobe After Effects 8.0 Keyframe Data\n\n";
    text += "\tUnits Per Second\t" + number_text(f.fps) + "\n";
    text += "\tSource Width\t" + std::to_string(f.width) + "\n";
    text += "\tSource Height\t" + std::to_string(f.height) + "\n";
    text += "\tSource Pixel Aspect Ratio\t1\n\tComp Pixel Aspect Ratio\t1\n\n";
    text += "Transform\tPosition\n\tFrame\tX pixels\tY pixels\tZ pixels\t\n";
    for (std::size_t n = 0; n < in.frame_positions.size(); ++n) {
        const glm::dvec2 p = in.frame_positions[n];
        text +=
            std::string("\t") + std::to_string(n) + "\t" + g17(p.x) + "\t" + g17(p.y) + "\t0\t\n";
    }
    text += "\n\nEnd of Keyframe Data\n";
    return text;
}

std::string write_frame_csv(const ExportInput& in) {
    std::string text = "frame,seconds,x,y\n";
    for (std::size_t n = 0; n < in.frame_positions.size(); ++n) {
        const glm::dvec2 p = in.frame_positions[n];
        text += std::to_string(n) + "," + g17(in.framing.frame_seconds(static_cast<long>(n))) +
                "," + g17(p.x) + "," + g17(p.y) + "\n";
    }
    return text;
}

} // namespace mp::exporting
