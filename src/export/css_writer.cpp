// CSS motion path: the ball's centre (offset-anchor 50% 50%) is placed at offset-distance along
// offset-path, which CSS measures by arc length over the whole path, as a percentage of its
// length. One @keyframes offset per key; each key's animation-timing-function (which CSS applies
// from that keyframe to the next) is the key's cubic-bezier easing.
#include "format_writers.hpp"

namespace mp::exporting {

namespace {

std::string rgb(glm::dvec3 c) {
    auto channel = [](double x) { return std::to_string(static_cast<int>(x * 255.0 + 0.5)); };
    return "rgb(" + channel(c.r) + "," + channel(c.g) + "," + channel(c.b) + ")";
}

std::string percent(double fraction) {
    return number_text(fraction * 100.0) + "%";
}

} // namespace

std::string write_css_page(const ExportInput& in) {
    const ExportFraming& f = in.framing;
    const std::string d = svg_path_data(in.curve);
    const std::string w = std::to_string(f.width), h = std::to_string(f.height);
    const double r = in.style.ball_radius_px;
    std::string keyframes;
    for (const MotionKey& k : in.keys.keys) {
        keyframes += "  " + percent(k.t0) + " { offset-distance: " + percent(k.s0) + "; ";
        if (k.hold)
            keyframes += "animation-timing-function: linear; }\n";
        else
            keyframes += "animation-timing-function: cubic-bezier(" + number_text(1.0 / 3.0) +
                         ", " + number_text(k.ease_y1()) + ", " + number_text(2.0 / 3.0) + ", " +
                         number_text(k.ease_y2()) + "); }\n";
    }
    if (!in.keys.keys.empty())
        keyframes += "  100% { offset-distance: " + percent(in.keys.keys.back().s1) + "; }\n";

    std::string page;
    page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    page += "<title>motionpath export</title>\n<style>\n";
    page +=
        "html, body { margin: 0; padding: 0; background: " + rgb(in.style.background_rgb) + "; }\n";
    page += "#stage { position: relative; width: " + w + "px; height: " + h +
            "px; overflow: hidden; }\n";
    page += "#stage > svg { position: absolute; left: 0; top: 0; }\n";
    page += "#ball {\n  position: absolute; left: 0; top: 0;\n  width: " + number_text(2 * r) +
            "px; height: " + number_text(2 * r) +
            "px; border-radius: 50%;\n  background: " + rgb(in.style.ball_rgb) + ";\n";
    page += "  offset-path: path(\"" + d + "\");\n";
    page += "  offset-anchor: 50% 50%; offset-rotate: 0deg; offset-distance: 0%;\n";
    page +=
        "  animation: motionpath " + number_text(f.duration) + "s linear 0s 1 normal both;\n}\n";
    page += "@keyframes motionpath {\n" + keyframes + "}\n";
    page += "</style>\n</head>\n<body>\n<div id=\"stage\">\n";
    page += "<svg width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
            "\" xmlns=\"http://www.w3.org/2000/svg\">\n";
    page += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + rgb(in.style.curve_rgb) +
            "\" stroke-width=\"" + number_text(in.style.curve_width_px) +
            "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n</svg>\n";
    page += "<div id=\"ball\"></div>\n</div>\n</body>\n</html>\n";
    return page;
}

} // namespace mp::exporting
