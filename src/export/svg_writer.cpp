// SVG <animateMotion>: keyPoints are fractions of the motion path's length (SMIL measures them
// by arc length), keyTimes fractions of dur, and with calcMode="spline" each interval's
// keySpline is the key's cubic-bezier easing (SMIL requires its four values in [0, 1], which
// KeyFitOptions::max_slope = 3 guarantees).
#include "format_writers.hpp"

namespace mp::exporting {

namespace {

std::string rgb(glm::dvec3 c) {
    auto channel = [](double x) { return std::to_string(static_cast<int>(x * 255.0 + 0.5)); };
    return "rgb(" + channel(c.r) + "," + channel(c.g) + "," + channel(c.b) + ")";
}

} // namespace

std::string write_svg_animation(const ExportInput& in) {
    const ExportFraming& f = in.framing;
    const std::string d = svg_path_data(in.curve);
    const std::string w = std::to_string(f.width), h = std::to_string(f.height);
    std::string key_times, key_points, key_splines;
    for (const MotionKey& k : in.keys.keys) {
        key_times += number_text(k.t0) + ";";
        key_points += number_text(k.s0) + ";";
        if (!key_splines.empty()) key_splines += ";";
        if (k.hold)
            key_splines += "0 0 1 1";
        else
            key_splines += number_text(1.0 / 3.0) + " " + number_text(k.ease_y1()) + " " +
                           number_text(2.0 / 3.0) + " " + number_text(k.ease_y2());
    }
    key_times += "1";
    key_points += in.keys.keys.empty() ? "0" : number_text(in.keys.keys.back().s1);

    std::string svg;
    svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
           "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
    svg += "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"" + rgb(in.style.background_rgb) +
           "\"/>\n";
    svg += "<path id=\"curve\" d=\"" + d + "\" fill=\"none\" stroke=\"" + rgb(in.style.curve_rgb) +
           "\" stroke-width=\"" + number_text(in.style.curve_width_px) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n";
    svg += "<circle id=\"ball\" cx=\"0\" cy=\"0\" r=\"" + number_text(in.style.ball_radius_px) +
           "\" fill=\"" + rgb(in.style.ball_rgb) + "\">\n";
    svg += "<animateMotion dur=\"" + number_text(f.duration) +
           "s\" fill=\"freeze\" calcMode=\"spline\"\n  keyTimes=\"" + key_times +
           "\"\n  keyPoints=\"" + key_points + "\"\n  keySplines=\"" + key_splines +
           "\"\n  path=\"" + d + "\"/>\n";
    svg += "</circle>\n</svg>\n";
    return svg;
}

} // namespace mp::exporting
