#include "svg_path.hpp"

#include "quoted_char.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

namespace mp::exporting {

namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

// A cursor over path data or a transform list.
struct Scanner {
    std::string_view text;
    std::size_t at = 0;

    void skip_space() {
        while (at < text.size() && is_space(text[at]))
            ++at;
    }
    void skip_separator() { // white space with at most one comma
        skip_space();
        if (at < text.size() && text[at] == ',') {
            ++at;
            skip_space();
        }
    }
    bool done() {
        skip_space();
        return at >= text.size();
    }
    char peek() const { return at < text.size() ? text[at] : '\0'; }
    std::string found() const {
        return at < text.size() ? quoted(text[at]) : std::string("the end");
    }
    bool number_next() {
        skip_space();
        const char c = peek();
        return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
    }
    // An SVG number: sign, digits, fraction, exponent ("1e-3", ".5", "-.5"; "1.5.5" is 1.5 .5).
    std::optional<double> number() {
        skip_space();
        std::size_t i = at;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
        const std::size_t digits_start = i;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9')
            ++i;
        bool any = i > digits_start;
        if (i < text.size() && text[i] == '.') {
            ++i;
            const std::size_t f = i;
            while (i < text.size() && text[i] >= '0' && text[i] <= '9')
                ++i;
            any = any || i > f;
        }
        if (!any) return {};
        if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
            std::size_t j = i + 1;
            if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
            const std::size_t e = j;
            while (j < text.size() && text[j] >= '0' && text[j] <= '9')
                ++j;
            if (j > e) i = j;
        }
        std::size_t begin = at;
        if (text[begin] == '+') ++begin; // from_chars takes no '+'
        double v = 0.0;
        const auto r = std::from_chars(text.data() + begin, text.data() + i, v);
        if (r.ec != std::errc() || !std::isfinite(v)) return {};
        at = i;
        return v;
    }
    // An arc flag: a single '0' or '1', which may run into what follows ("a1 1 0 1012 12").
    std::optional<bool> flag() {
        skip_space();
        if (peek() == '0' || peek() == '1') return text[at++] == '1';
        return {};
    }
};

Bezier line_bezier(glm::dvec2 p0, glm::dvec2 p3) {
    return {p0, p0 + (p3 - p0) / 3.0, p0 + 2.0 * (p3 - p0) / 3.0, p3};
}

Bezier quadratic_bezier(glm::dvec2 p0, glm::dvec2 q, glm::dvec2 p3) { // degree elevation
    return {p0, p0 + 2.0 / 3.0 * (q - p0), p3 + 2.0 / 3.0 * (q - p3), p3};
}

// Elliptical arc (SVG implementation notes, "endpoint to centre parameterization"), as cubics
// on the unit circle mapped by the ellipse's radii and rotation.
void arc_beziers(glm::dvec2 p0, double rx, double ry, double phi_degrees, bool large, bool sweep,
                 glm::dvec2 p1, std::vector<Bezier>& out) {
    if (p0 == p1) return; // the arc is omitted
    rx = std::abs(rx);
    ry = std::abs(ry);
    if (rx == 0.0 || ry == 0.0) {
        out.push_back(line_bezier(p0, p1));
        return;
    }
    const double phi = phi_degrees * std::numbers::pi / 180.0;
    const double cphi = std::cos(phi), sphi = std::sin(phi);
    const glm::dvec2 h = (p0 - p1) * 0.5;
    const glm::dvec2 q{cphi * h.x + sphi * h.y, -sphi * h.x + cphi * h.y};
    // Radii too small for the end points are scaled up (F.6.6).
    const double lambda = (q.x * q.x) / (rx * rx) + (q.y * q.y) / (ry * ry);
    if (lambda > 1.0) {
        rx *= std::sqrt(lambda);
        ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * q.y * q.y - ry * ry * q.x * q.x;
    const double den = rx * rx * q.y * q.y + ry * ry * q.x * q.x;
    double k = den > 0.0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (large == sweep) k = -k;
    const glm::dvec2 cq{k * rx * q.y / ry, -k * ry * q.x / rx};
    const glm::dvec2 centre{cphi * cq.x - sphi * cq.y + (p0.x + p1.x) * 0.5,
                            sphi * cq.x + cphi * cq.y + (p0.y + p1.y) * 0.5};
    auto angle = [](glm::dvec2 u, glm::dvec2 v) {
        return std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y);
    };
    const glm::dvec2 u{(q.x - cq.x) / rx, (q.y - cq.y) / ry};
    const glm::dvec2 v{(-q.x - cq.x) / rx, (-q.y - cq.y) / ry};
    const double theta0 = angle({1.0, 0.0}, u);
    double delta = angle(u, v);
    if (!sweep && delta > 0.0) delta -= 2.0 * std::numbers::pi;
    if (sweep && delta < 0.0) delta += 2.0 * std::numbers::pi;

    auto to_user = [&](glm::dvec2 c) { // unit circle -> user space
        const glm::dvec2 e{c.x * rx, c.y * ry};
        return glm::dvec2{cphi * e.x - sphi * e.y + centre.x, sphi * e.x + cphi * e.y + centre.y};
    };
    // The arc's size: its bounding box diagonal from samples of the true ellipse.
    glm::dvec2 lo = p0, hi = p0;
    for (int i = 1; i <= 64; ++i) {
        const double a = theta0 + delta * i / 64.0;
        const glm::dvec2 p = to_user({std::cos(a), std::sin(a)});
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double size = glm::length(hi - lo);
    const double tolerance = arc_tolerance * size / std::max(rx, ry); // in unit-circle units

    // Standard quarter-circle construction with handle k = 4/3 tan(d/4) per piece; its radial
    // error grows like d^6, so pieces are added until the measured error is within tolerance.
    auto unit_piece = [](double a0, double d) {
        const double kk = 4.0 / 3.0 * std::tan(d / 4.0);
        const glm::dvec2 s{std::cos(a0), std::sin(a0)}, e{std::cos(a0 + d), std::sin(a0 + d)};
        return Bezier{s, s + kk * glm::dvec2(-s.y, s.x), e - kk * glm::dvec2(-e.y, e.x), e};
    };
    int n = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / (std::numbers::pi / 2))));
    for (; n < 4096; n *= 2) {
        const Bezier b = unit_piece(0.0, delta / n);
        double worst = 0.0;
        for (int i = 1; i < 32; ++i)
            worst = std::max(worst, std::abs(glm::length(b.position(i / 32.0)) - 1.0));
        if (worst <= tolerance) break;
    }
    for (int i = 0; i < n; ++i) {
        Bezier b = unit_piece(theta0 + delta * i / n, delta / n);
        b = {to_user(b.p0), to_user(b.p1), to_user(b.p2), to_user(b.p3)};
        if (i == 0) b.p0 = p0;
        if (i == n - 1) b.p3 = p1; // end points exactly as written
        out.push_back(b);
    }
}

Error path_error(std::size_t at, const std::string& message) {
    return Error{"", "d", "at character " + std::to_string(at + 1) + ": " + message};
}

} // namespace

Expected<std::vector<SvgSubpath>> parse_path_data(std::string_view d, std::size_t* error_offset) {
    auto fail = [error_offset](std::size_t at, const std::string& message) {
        if (error_offset) *error_offset = at;
        return path_error(at, message);
    };
    Scanner s{d};
    std::vector<SvgSubpath> paths;
    glm::dvec2 current{0.0}, start{0.0};
    glm::dvec2 last_control{0.0}; // for S/T reflection
    char previous = 0;
    char command = 0;
    if (s.done()) return fail(0, "the path data is empty");
    while (!s.done()) {
        const std::size_t command_at = s.at;
        const char c = s.peek();
        if (std::isalpha(static_cast<unsigned char>(c))) {
            command = c;
            ++s.at;
        } else if (command == 0) {
            return fail(s.at, "a path must start with M or m, found " + s.found());
        } else if (!s.number_next()) {
            return fail(s.at, "expected a command letter or a number, found " + s.found());
        }
        // (otherwise: an implicit repetition of `command`)
        const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
        const bool relative = command != upper;
        if (paths.empty() && upper != 'M')
            return fail(command_at, "a path must start with M or m, found " + quoted(command));
        if (std::string_view("MLHVCSQTAZ").find(upper) == std::string_view::npos)
            return fail(command_at, "unknown path command " + quoted(command));

        auto num = [&](std::optional<double>& v) -> std::optional<Error> {
            s.skip_separator();
            v = s.number();
            if (!v)
                return fail(s.at,
                            "expected a number for " + quoted(command) + ", found " + s.found());
            return {};
        };
        auto point = [&](glm::dvec2& p) -> std::optional<Error> {
            std::optional<double> x, y;
            if (auto e = num(x)) return e;
            if (auto e = num(y)) return e;
            p = glm::dvec2(*x, *y) + (relative ? current : glm::dvec2(0.0));
            return {};
        };
        switch (upper) {
        case 'M': {
            glm::dvec2 p;
            if (auto e = point(p)) return *e;
            paths.push_back(SvgSubpath{{}, false, command_at});
            current = start = p;
            command = relative ? 'l' : 'L'; // further pairs are line-tos
            previous = 'M';
            last_control = current;
            break;
        }
        case 'L': {
            glm::dvec2 p;
            if (auto e = point(p)) return *e;
            paths.back().pieces.push_back(line_bezier(current, p));
            current = p;
            break;
        }
        case 'H':
        case 'V': {
            std::optional<double> v;
            if (auto e = num(v)) return *e;
            glm::dvec2 p = current;
            if (upper == 'H')
                p.x = *v + (relative ? current.x : 0.0);
            else
                p.y = *v + (relative ? current.y : 0.0);
            paths.back().pieces.push_back(line_bezier(current, p));
            current = p;
            break;
        }
        case 'C':
        case 'S': {
            glm::dvec2 c1, c2, p;
            if (upper == 'C') {
                if (auto e = point(c1)) return *e;
            } else {
                const bool smooth = previous == 'C' || previous == 'S';
                c1 = smooth ? 2.0 * current - last_control : current;
            }
            if (auto e = point(c2)) return *e;
            if (auto e = point(p)) return *e;
            paths.back().pieces.push_back({current, c1, c2, p});
            last_control = c2;
            current = p;
            break;
        }
        case 'Q':
        case 'T': {
            glm::dvec2 q, p;
            if (upper == 'Q') {
                if (auto e = point(q)) return *e;
            } else {
                const bool smooth = previous == 'Q' || previous == 'T';
                q = smooth ? 2.0 * current - last_control : current;
            }
            if (auto e = point(p)) return *e;
            paths.back().pieces.push_back(quadratic_bezier(current, q, p));
            last_control = q;
            current = p;
            break;
        }
        case 'A': {
            std::optional<double> rx, ry, phi;
            if (auto e = num(rx)) return *e;
            if (auto e = num(ry)) return *e;
            if (auto e = num(phi)) return *e;
            s.skip_separator();
            const auto large = s.flag();
            if (!large) return fail(s.at, "expected an arc flag 0 or 1, found " + s.found());
            s.skip_separator();
            const auto sweep = s.flag();
            if (!sweep) return fail(s.at, "expected an arc flag 0 or 1, found " + s.found());
            glm::dvec2 p;
            if (auto e = point(p)) return *e;
            arc_beziers(current, *rx, *ry, *phi, *large, *sweep, p, paths.back().pieces);
            current = p;
            break;
        }
        case 'Z': {
            if (current != start) paths.back().pieces.push_back(line_bezier(current, start));
            paths.back().closed = true;
            current = start;
            command = 0; // a number right after Z is an error
            break;
        }
        }
        if (upper != 'M') previous = upper;
        if (upper != 'C' && upper != 'S' && upper != 'Q' && upper != 'T') last_control = current;
        s.skip_separator();
        if (command == 0 && s.number_next() && !s.done())
            return fail(s.at, "expected a command letter after 'Z', found " + s.found());
    }
    return paths;
}

Affine Affine::then(const Affine& o) const {
    // o * this: x'' = o.a x' + o.c y' + o.e with x' = a x + c y + e, ...
    return {o.a * a + o.c * b, o.b * a + o.d * b,       o.a * c + o.c * d,
            o.b * c + o.d * d, o.a * e + o.c * f + o.e, o.b * e + o.d * f + o.f};
}

Expected<Affine> parse_transform(std::string_view text) {
    Scanner s{text};
    Affine total;
    auto fail = [&](const std::string& message) {
        return Error{"", "transform", "at character " + std::to_string(s.at + 1) + ": " + message};
    };
    while (!s.done()) {
        const std::size_t name_start = s.at;
        while (s.at < text.size() && std::isalpha(static_cast<unsigned char>(text[s.at])))
            ++s.at;
        const std::string_view name = text.substr(name_start, s.at - name_start);
        s.skip_space();
        if (name.empty()) return fail("expected a transform name, found " + s.found());
        if (s.peek() != '(') return fail("expected '(' after " + std::string(name));
        ++s.at;
        std::vector<double> args;
        for (;;) {
            s.skip_separator();
            if (s.peek() == ')') {
                ++s.at;
                break;
            }
            const auto v = s.number();
            if (!v)
                return fail("expected a number or ')' in " + std::string(name) + ", found " +
                            s.found());
            args.push_back(*v);
        }
        const std::size_t n = args.size();
        Affine m;
        const double deg = std::numbers::pi / 180.0;
        if (name == "matrix" && n == 6) {
            m = {args[0], args[1], args[2], args[3], args[4], args[5]};
        } else if (name == "translate" && (n == 1 || n == 2)) {
            m.e = args[0];
            m.f = n == 2 ? args[1] : 0.0;
        } else if (name == "scale" && (n == 1 || n == 2)) {
            m.a = args[0];
            m.d = n == 2 ? args[1] : args[0];
        } else if (name == "rotate" && (n == 1 || n == 3)) {
            const double c = std::cos(args[0] * deg), sn = std::sin(args[0] * deg);
            m = {c, sn, -sn, c, 0.0, 0.0};
            if (n == 3) { // translate(cx, cy) rotate(a) translate(-cx, -cy)
                const Affine to{1, 0, 0, 1, -args[1], -args[2]}, back{1, 0, 0, 1, args[1], args[2]};
                m = to.then(m).then(back);
            }
        } else if (name == "skewX" && n == 1) {
            m.c = std::tan(args[0] * deg);
        } else if (name == "skewY" && n == 1) {
            m.b = std::tan(args[0] * deg);
        } else {
            return fail("unknown transform '" + std::string(name) + "' with " + std::to_string(n) +
                        " numbers (expected matrix(6), translate(1-2), scale(1-2), rotate(1 or 3), "
                        "skewX(1), skewY(1))");
        }
        // "A B" means A applied after B: the list is applied right to left to a point.
        total = m.then(total);
        s.skip_separator();
    }
    return total;
}

Bezier transformed(const Bezier& b, const Affine& m) {
    return {m.apply(b.p0), m.apply(b.p1), m.apply(b.p2), m.apply(b.p3)};
}

} // namespace mp::exporting
