#include "svg_viewport.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace mp::exporting {

namespace {

bool is_space(char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && is_space(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && is_space(s.back()))
        s.remove_suffix(1);
    return s;
}

// A leading number of `s` (consumed); nothing when there is none.
std::optional<double> take_number(std::string_view& s) {
    double v = 0.0;
    const char* first = s.data();
    if (!s.empty() && s.front() == '+') ++first; // from_chars refuses a leading '+'
    const auto r = std::from_chars(first, s.data() + s.size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) return {};
    s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()));
    return v;
}

struct Alignment {
    bool none = false; // scale x and y apart
    double ax = 0.5;   // 0 min, 0.5 mid, 1 max
    double ay = 0.5;
    bool slice = false; // cover the viewport instead of fitting inside it
};

Expected<Alignment> parse_aspect(std::string_view text) {
    Alignment out;
    std::string_view s = trimmed(text);
    if (s.substr(0, 5) == "defer") s = trimmed(s.substr(5));
    const std::size_t end = std::min(s.find_first_of(" \t\r\n"), s.size());
    const std::string_view align = s.substr(0, end);
    const std::string_view rest = trimmed(s.substr(end));
    if (align == "none") {
        out.none = true;
    } else {
        constexpr std::array<std::string_view, 3> parts{"Min", "Mid", "Max"};
        bool ok = align.size() == 8 && align[0] == 'x' && align[4] == 'Y';
        if (ok) {
            const auto ix = std::find(parts.begin(), parts.end(), align.substr(1, 3));
            const auto iy = std::find(parts.begin(), parts.end(), align.substr(5, 3));
            ok = ix != parts.end() && iy != parts.end();
            if (ok) {
                out.ax = 0.5 * static_cast<double>(ix - parts.begin());
                out.ay = 0.5 * static_cast<double>(iy - parts.begin());
            }
        }
        if (!ok)
            return Error{"", "preserveAspectRatio",
                         "expected none or x(Min|Mid|Max)Y(Min|Mid|Max), got '" +
                             std::string(align.substr(0, 40)) + "'"};
    }
    if (rest == "slice")
        out.slice = true;
    else if (!rest.empty() && rest != "meet")
        return Error{"", "preserveAspectRatio",
                     "expected meet or slice after the alignment, got '" +
                         std::string(rest.substr(0, 40)) + "'"};
    return out;
}

Expected<std::optional<double>> length_attribute(const XmlElement& e, std::string_view name) {
    const XmlAttribute* a = e.attribute(name);
    if (!a) return std::optional<double>{};
    auto v = parse_svg_length(a->value);
    if (!v) return Error{"", std::string(name), v.error().message};
    return v;
}

} // namespace

Expected<std::optional<double>> parse_svg_length(std::string_view text) {
    std::string_view s = trimmed(text);
    const auto v = take_number(s);
    if (!v)
        return Error{"", "", "expected a length, got '" + std::string(text.substr(0, 40)) + "'"};
    s = trimmed(s);
    if (s.empty() || s == "px") return std::optional<double>(*v);
    if (s == "%" || s == "em" || s == "ex") return std::optional<double>{};
    constexpr double px_per_inch = 96.0;
    const std::array<std::pair<std::string_view, double>, 5> units{{{"in", px_per_inch},
                                                                    {"cm", px_per_inch / 2.54},
                                                                    {"mm", px_per_inch / 25.4},
                                                                    {"pt", px_per_inch / 72.0},
                                                                    {"pc", px_per_inch / 6.0}}};
    for (const auto& [unit, scale] : units)
        if (s == unit) return std::optional<double>(*v * scale);
    return Error{"", "",
                 "unknown unit '" + std::string(s.substr(0, 20)) + "' in '" +
                     std::string(text.substr(0, 40)) + "' (px, pt, pc, mm, cm, in or %)"};
}

Expected<Affine> svg_viewport_transform(const XmlElement& svg) {
    Affine m;
    const auto x = length_attribute(svg, "x");
    if (!x) return x.error();
    const auto y = length_attribute(svg, "y");
    if (!y) return y.error();
    const double x0 = x->value_or(0.0), y0 = y->value_or(0.0);
    const XmlAttribute* box = svg.attribute("viewBox");
    if (!box) {
        m.e = x0;
        m.f = y0;
        return m;
    }
    std::array<double, 4> v{};
    std::string_view s = box->value;
    for (std::size_t i = 0; i < v.size(); ++i) {
        while (!s.empty() && (is_space(s.front()) || (i > 0 && s.front() == ',')))
            s.remove_prefix(1);
        const auto n = take_number(s);
        if (!n)
            return Error{"", "viewBox",
                         "expected four numbers 'min-x min-y width height', got '" +
                             std::string(box->value.substr(0, 60)) + "'"};
        v[i] = *n;
    }
    if (!trimmed(s).empty())
        return Error{"", "viewBox",
                     "more than four numbers in '" + std::string(box->value.substr(0, 60)) + "'"};
    if (!(v[2] > 0.0) || !(v[3] > 0.0))
        return Error{"", "viewBox",
                     "width and height must be positive (a zero viewBox draws nothing), got '" +
                         std::string(box->value.substr(0, 60)) + "'"};
    const auto w = length_attribute(svg, "width");
    if (!w) return w.error();
    const auto h = length_attribute(svg, "height");
    if (!h) return h.error();
    const double vw = w->value_or(v[2]), vh = h->value_or(v[3]);
    Alignment align;
    if (const XmlAttribute* par = svg.attribute("preserveAspectRatio")) {
        auto a = parse_aspect(par->value);
        if (!a) return a.error();
        align = *a;
    }
    double sx = vw / v[2], sy = vh / v[3];
    if (!align.none) sx = sy = align.slice ? std::max(sx, sy) : std::min(sx, sy);
    // The scaled box, placed in the viewport as the alignment says (SVG 1.1 section 7.8).
    m.a = sx;
    m.d = sy;
    m.e = x0 - v[0] * sx + align.ax * (vw - v[2] * sx);
    m.f = y0 - v[1] * sy + align.ay * (vh - v[3] * sy);
    return m;
}

} // namespace mp::exporting
