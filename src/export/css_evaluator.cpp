// A CSS motion-path player for the page write_css_page() makes (CSS Motion Path Level 1, CSS
// Animations Level 1, CSS Easing Level 1): the element's centre is at offset-distance (a
// percentage of the path's length) along offset-path: path(); @keyframes interpolate
// offset-distance between keyframe offsets, each interval eased by the timing function of the
// keyframe that starts it; with fill-mode both the ends hold.
#include "bezier_math.hpp"
#include "format_evaluators.hpp"
#include "svg_path.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

namespace mp::exporting {

namespace {

Error css_error(std::string field, std::string message) {
    return Error{"", std::move(field), "css: " + std::move(message)};
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

std::optional<double> leading_number(std::string_view s, std::string_view unit) {
    s = trim(s);
    if (unit.size() > 0) {
        if (s.size() < unit.size() || s.substr(s.size() - unit.size()) != unit) return {};
        s.remove_suffix(unit.size());
    }
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return {};
    return v;
}

struct Keyframe {
    double offset = 0.0;   // fraction of the duration
    double distance = 0.0; // fraction of the path length
    bool linear = true;
    double x1 = 0, y1 = 0, x2 = 1, y2 = 1;
};

} // namespace

Expected<Positions> evaluate_css_page(std::string_view html, std::span<const double> seconds) {
    // offset-path: path("...")
    const std::size_t op = html.find("offset-path:");
    if (op == std::string_view::npos) return css_error("offset-path", "not found");
    const std::size_t q0 = html.find("path(\"", op);
    const std::size_t q1 = q0 == std::string_view::npos ? q0 : html.find("\")", q0 + 6);
    if (q1 == std::string_view::npos) return css_error("offset-path", "expected path(\"...\")");
    const auto subpaths = parse_path_data(html.substr(q0 + 6, q1 - q0 - 6));
    if (!subpaths) return css_error("offset-path", subpaths.error().message);
    BezierPath pieces;
    for (const SvgSubpath& sp : *subpaths)
        pieces.pieces.insert(pieces.pieces.end(), sp.pieces.begin(), sp.pieces.end());
    const MeasuredPath path(std::move(pieces));

    // animation: NAME DURATIONs ...
    const std::size_t an = html.find("animation: motionpath ");
    if (an == std::string_view::npos) return css_error("animation", "no animation 'motionpath'");
    const std::size_t dur_start = an + std::string_view("animation: motionpath ").size();
    const std::size_t dur_end = html.find(' ', dur_start);
    const auto duration = leading_number(html.substr(dur_start, dur_end - dur_start), "s");
    if (!duration || !(*duration > 0.0)) return css_error("animation", "bad duration");

    const std::size_t kf = html.find("@keyframes motionpath");
    if (kf == std::string_view::npos) return css_error("@keyframes", "no @keyframes motionpath");
    std::size_t at = html.find('{', kf);
    if (at == std::string_view::npos) return css_error("@keyframes", "expected '{'");
    ++at;
    std::vector<Keyframe> frames;
    for (;;) {
        const std::size_t open = html.find_first_of("{}", at);
        if (open == std::string_view::npos) return css_error("@keyframes", "not closed");
        if (html[open] == '}') break;
        const std::size_t close = html.find('}', open);
        if (close == std::string_view::npos) return css_error("@keyframes", "keyframe not closed");
        Keyframe k;
        const std::string_view selector = trim(html.substr(at, open - at));
        const auto offset = selector == "from" ? 0.0
                            : selector == "to" ? 100.0
                                               : leading_number(selector, "%").value_or(NAN);
        if (!std::isfinite(offset))
            return css_error("@keyframes", "bad keyframe selector '" + std::string(selector) + "'");
        k.offset = offset / 100.0;
        bool have_distance = false;
        std::string_view body = html.substr(open + 1, close - open - 1);
        while (!body.empty()) {
            const std::size_t semi = body.find(';');
            const std::string_view decl = trim(body.substr(0, semi));
            body = semi == std::string_view::npos ? std::string_view() : body.substr(semi + 1);
            if (decl.empty()) continue;
            const std::size_t colon = decl.find(':');
            if (colon == std::string_view::npos)
                return css_error("@keyframes", "bad declaration '" + std::string(decl) + "'");
            const std::string_view name = trim(decl.substr(0, colon));
            const std::string_view value = trim(decl.substr(colon + 1));
            if (name == "offset-distance") {
                const auto d = leading_number(value, "%");
                if (!d)
                    return css_error("offset-distance",
                                     "expected a percentage, got '" + std::string(value) + "'");
                k.distance = *d / 100.0;
                have_distance = true;
            } else if (name == "animation-timing-function") {
                if (value == "linear") continue;
                if (value.substr(0, 13) != "cubic-bezier(" || value.back() != ')')
                    return css_error("animation-timing-function",
                                     "unsupported '" + std::string(value) + "'");
                std::string_view args = value.substr(13, value.size() - 14);
                double c[4];
                for (int i = 0; i < 4; ++i) {
                    const std::size_t comma = args.find(',');
                    const auto v = leading_number(args.substr(0, comma), "");
                    if (!v)
                        return css_error("animation-timing-function",
                                         "bad cubic-bezier '" + std::string(value) + "'");
                    c[i] = *v;
                    args = comma == std::string_view::npos ? std::string_view()
                                                           : args.substr(comma + 1);
                }
                k.linear = false;
                k.x1 = c[0];
                k.y1 = c[1];
                k.x2 = c[2];
                k.y2 = c[3];
            }
        }
        if (!have_distance) return css_error("@keyframes", "a keyframe without offset-distance");
        frames.push_back(k);
        at = close + 1;
    }
    if (frames.empty()) return css_error("@keyframes", "no keyframes");
    std::stable_sort(frames.begin(), frames.end(),
                     [](const Keyframe& a, const Keyframe& b) { return a.offset < b.offset; });

    Positions out;
    for (double tau : seconds) {
        const double g = std::clamp(tau / *duration, 0.0, 1.0);
        double distance = frames.front().distance;
        if (g >= frames.back().offset) {
            distance = frames.back().distance;
        } else if (g > frames.front().offset) {
            const auto next =
                std::upper_bound(frames.begin(), frames.end(), g,
                                 [](double x, const Keyframe& k) { return x < k.offset; });
            const Keyframe& a = *(next - 1);
            const Keyframe& b = *next;
            const double x = (g - a.offset) / (b.offset - a.offset);
            const double e = a.linear ? x : cubic_bezier_ease(a.x1, a.y1, a.x2, a.y2, x);
            distance = a.distance + (b.distance - a.distance) * e;
        }
        out.push_back(path.point_at_length_fraction(distance));
    }
    return out;
}

} // namespace mp::exporting
