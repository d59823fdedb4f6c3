// An SVG <animateMotion> player (SVG 1.1 section 19.2.12 with SMIL Animation's calcMode
// spline): at simple time fraction g the keyTimes interval i holds g, its keySpline eases the
// fraction within the interval, keyPoints interpolate the distance fraction along `path`
// (measured by arc length), and the result translates the element (cx, cy of the circle).
// fill="freeze" holds the end.
#include "bezier_math.hpp"
#include "format_evaluators.hpp"
#include "svg_path.hpp"
#include "xml_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>

namespace mp::exporting {

namespace {

Error svg_error(std::string field, std::string message) {
    return Error{"", std::move(field), "svg: " + std::move(message)};
}

const XmlElement* find_id(const XmlElement& e, std::string_view id) {
    if (const XmlAttribute* a = e.attribute("id"); a && a->value == id) return &e;
    for (const XmlElement& c : e.children)
        if (const XmlElement* f = find_id(c, id)) return f;
    return nullptr;
}

std::optional<std::vector<double>> numbers(std::string_view text, char separator) {
    std::vector<double> out;
    std::size_t at = 0;
    while (at <= text.size()) {
        std::size_t end = text.find(separator, at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view item = text.substr(at, end - at);
        while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front())))
            item.remove_prefix(1);
        while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back())))
            item.remove_suffix(1);
        if (item.empty()) {
            if (end == text.size() && !out.empty()) break;
            return {};
        }
        double v = 0.0;
        const auto r = std::from_chars(item.data(), item.data() + item.size(), v);
        if (r.ec != std::errc() || r.ptr != item.data() + item.size()) return {};
        out.push_back(v);
        at = end + 1;
    }
    return out;
}

double attribute_number(const XmlElement& e, std::string_view name) {
    const XmlAttribute* a = e.attribute(name);
    if (!a) return 0.0;
    const auto v = numbers(a->value, ' ');
    return v && v->size() == 1 ? (*v)[0] : 0.0;
}

} // namespace

Expected<Positions> evaluate_svg_animation(std::string_view svg, std::span<const double> seconds) {
    const auto root = parse_xml(svg);
    if (!root) return svg_error(root.error().field, root.error().message);
    const XmlElement* ball = find_id(*root, "ball");
    if (!ball) return svg_error("ball", "no element with id=\"ball\"");
    const XmlElement* motion = nullptr;
    for (const XmlElement& c : ball->children)
        if (c.name == "animateMotion") motion = &c;
    if (!motion) return svg_error("animateMotion", "the ball has no <animateMotion>");
    auto attr = [&](std::string_view name) -> const std::string* {
        const XmlAttribute* a = motion->attribute(name);
        return a ? &a->value : nullptr;
    };
    const std::string* dur = attr("dur");
    if (!dur || dur->size() < 2 || dur->back() != 's')
        return svg_error("dur", "expected seconds like \"3s\"");
    const bool ms = dur->size() > 2 && (*dur)[dur->size() - 2] == 'm';
    const auto dv = numbers(std::string_view(*dur).substr(0, dur->size() - (ms ? 2 : 1)), ' ');
    if (!dv || dv->size() != 1 || !((*dv)[0] > 0.0)) return svg_error("dur", "bad duration");
    const double duration = (*dv)[0] / (ms ? 1000.0 : 1.0);
    const std::string* mode = attr("calcMode");
    if (!mode || *mode != "spline") return svg_error("calcMode", "expected \"spline\"");
    const std::string* kt = attr("keyTimes");
    const std::string* kp = attr("keyPoints");
    const std::string* ks = attr("keySplines");
    const std::string* d = attr("path");
    if (!kt || !kp || !ks || !d)
        return svg_error("animateMotion", "needs keyTimes, keyPoints, keySplines and path");
    const auto times = numbers(*kt, ';');
    const auto points = numbers(*kp, ';');
    if (!times || !points || times->size() != points->size() || times->size() < 2)
        return svg_error("keyTimes",
                         "keyTimes and keyPoints must be lists of the same length >= 2");
    std::vector<std::array<double, 4>> splines;
    std::string_view rest = *ks;
    while (!rest.empty()) {
        const std::size_t semi = rest.find(';');
        std::string one(rest.substr(0, semi));
        std::replace(one.begin(), one.end(), ',', ' ');
        std::string squeezed;
        for (char c : one)
            if (!(c == ' ' && (squeezed.empty() || squeezed.back() == ' '))) squeezed += c;
        while (!squeezed.empty() && squeezed.back() == ' ')
            squeezed.pop_back();
        const auto v = numbers(squeezed, ' ');
        if (!v || v->size() != 4) return svg_error("keySplines", "each spline needs 4 numbers");
        splines.push_back({(*v)[0], (*v)[1], (*v)[2], (*v)[3]});
        rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
    }
    if (splines.size() + 1 != times->size())
        return svg_error("keySplines", "needs one spline per keyTimes interval");
    const auto subpaths = parse_path_data(*d);
    if (!subpaths) return svg_error("path", subpaths.error().message);
    BezierPath pieces;
    for (const SvgSubpath& sp : *subpaths)
        pieces.pieces.insert(pieces.pieces.end(), sp.pieces.begin(), sp.pieces.end());
    const MeasuredPath path(std::move(pieces));
    const glm::dvec2 origin{attribute_number(*ball, "cx"), attribute_number(*ball, "cy")};

    Positions out;
    for (double tau : seconds) {
        const double g = std::clamp(tau / duration, 0.0, 1.0);
        double fraction = points->back();
        if (g < times->back()) {
            const auto next = std::upper_bound(times->begin(), times->end(), g);
            const std::size_t i = static_cast<std::size_t>(next - times->begin()) - 1;
            const double x = ((*times)[i + 1] - (*times)[i]) > 0.0
                                 ? (g - (*times)[i]) / ((*times)[i + 1] - (*times)[i])
                                 : 0.0;
            const auto& sp = splines[i];
            const double e = cubic_bezier_ease(sp[0], sp[1], sp[2], sp[3], x);
            fraction = (*points)[i] + ((*points)[i + 1] - (*points)[i]) * e;
        }
        out.push_back(origin + path.point_at_length_fraction(fraction));
    }
    return out;
}

} // namespace mp::exporting
