// Text helpers shared by the writers.
#include "format_writers.hpp"

#include <core/format_number.hpp>

#include <cmath>

namespace mp::exporting {

std::string number_text(double x) {
    if (std::abs(x) < 1e-12) return "0";
    return format_number(x);
}

std::string svg_path_data(const BezierPath& path) {
    std::string d;
    auto point = [&d](glm::dvec2 p) { d += number_text(p.x) + " " + number_text(p.y); };
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const Bezier& b = path.pieces[i];
        if (i == 0) {
            d += "M ";
            point(b.p0);
        }
        d += " C ";
        point(b.p1);
        d += " ";
        point(b.p2);
        d += " ";
        point(b.p3);
    }
    return d;
}

} // namespace mp::exporting
