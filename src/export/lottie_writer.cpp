// Lottie (bodymovin 5.x). Key times are in frames (t = normalized time x duration x fps); the
// position property of layer "ball" moves along the spatial Bezier of each key (s, s + to,
// next s + ti, next s) by arc length with progress = cubic-bezier(o.x, o.y, i.x, i.y)(time
// fraction), which is the model MotionKey is built for.
#include "format_writers.hpp"

#include <nlohmann/json.hpp>

namespace mp::exporting {

namespace {

// Insertion order kept, "ty" first: rlottie's streaming parser reads an object's type before its
// other members and ignores shapes whose "ty" comes later (nlohmann::json would sort the keys).
using json = nlohmann::ordered_json;

json fixed(json value) {
    return json{{"a", 0}, {"k", std::move(value)}};
}

json colour(glm::dvec3 rgb) {
    return json::array({rgb.r, rgb.g, rgb.b, 1.0});
}

json group_transform() {
    return json{{"ty", "tr"},         {"nm", "Transform"},      {"p", fixed({0, 0})},
                {"a", fixed({0, 0})}, {"s", fixed({100, 100})}, {"r", fixed(0)},
                {"o", fixed(100)},    {"sk", fixed(0)},         {"sa", fixed(0)}};
}

json layer_transform(json position) {
    return json{{"o", fixed(100)},
                {"r", fixed(0)},
                {"p", std::move(position)},
                {"a", fixed({0, 0, 0})},
                {"s", fixed({100, 100, 100})}};
}

json shape_layer(int index, std::string_view name, json transform, json shapes, double out_point) {
    return json{{"ty", 4},      {"ddd", 0},
                {"ind", index}, {"nm", name},
                {"sr", 1},      {"ks", std::move(transform)},
                {"ao", 0},      {"shapes", std::move(shapes)},
                {"ip", 0},      {"op", out_point},
                {"st", 0},      {"bm", 0}};
}

json xy(glm::dvec2 p) {
    return json::array({p.x, p.y});
}

} // namespace

std::string write_lottie(const ExportInput& in) {
    const ExportFraming& f = in.framing;
    const double frames_per_unit_t = f.duration * f.fps; // normalized time -> frames
    const double out_point = static_cast<double>(f.last_frame() + 1);

    json keys = json::array();
    for (const MotionKey& k : in.keys.keys) {
        json key{{"t", k.t0 * frames_per_unit_t}, {"s", xy(k.path.p0)}};
        if (k.hold) {
            key["h"] = 1;
        } else {
            key["o"] = json{{"x", json::array({1.0 / 3.0})}, {"y", json::array({k.ease_y1()})}};
            key["i"] = json{{"x", json::array({2.0 / 3.0})}, {"y", json::array({k.ease_y2()})}};
            key["to"] = xy(k.path.p1 - k.path.p0);
            key["ti"] = xy(k.path.p2 - k.path.p3);
        }
        keys.push_back(std::move(key));
    }
    if (!in.keys.keys.empty()) {
        const MotionKey& last = in.keys.keys.back();
        keys.push_back(json{{"t", last.t1 * frames_per_unit_t}, {"s", xy(last.path.p3)}});
    }

    const double diameter = 2.0 * in.style.ball_radius_px;
    json ball_shapes =
        json::array({json{{"ty", "gr"},
                          {"nm", "ball"},
                          {"it", json::array({json{{"ty", "el"},
                                                   {"nm", "circle"},
                                                   {"d", 1},
                                                   {"s", fixed({diameter, diameter})},
                                                   {"p", fixed({0, 0})}},
                                              json{{"ty", "fl"},
                                                   {"nm", "fill"},
                                                   {"c", fixed(colour(in.style.ball_rgb))},
                                                   {"o", fixed(100)},
                                                   {"r", 1}},
                                              group_transform()})}}});

    json vertices = json::array(), in_tangents = json::array(), out_tangents = json::array();
    const auto& pieces = in.curve.pieces;
    for (std::size_t i = 0; i <= pieces.size() && !pieces.empty(); ++i) {
        // Vertex i: the start of piece i (the end of the last one for i == n); tangents relative.
        const glm::dvec2 v = i < pieces.size() ? pieces[i].p0 : pieces.back().p3;
        vertices.push_back(xy(v));
        in_tangents.push_back(xy(i > 0 ? pieces[i - 1].p2 - v : glm::dvec2(0.0)));
        out_tangents.push_back(xy(i < pieces.size() ? pieces[i].p1 - v : glm::dvec2(0.0)));
    }
    json path_shapes = json::array(
        {json{{"ty", "gr"},
              {"nm", "path"},
              {"it", json::array({json{{"ty", "sh"},
                                       {"nm", "curve"},
                                       {"d", 1},
                                       {"ks", fixed(json{{"c", false},
                                                         {"v", vertices},
                                                         {"i", in_tangents},
                                                         {"o", out_tangents}})}},
                                  json{{"ty", "st"},
                                       {"nm", "stroke"},
                                       {"c", fixed(colour(in.style.curve_rgb))},
                                       {"o", fixed(100)},
                                       {"w", fixed(in.style.curve_width_px)},
                                       {"lc", 2},
                                       {"lj", 2}},
                                  group_transform()})}}});

    json root{{"v", "5.7.4"},  {"nm", "motionpath"}, {"fr", f.fps},
              {"ip", 0},       {"op", out_point},    {"w", f.width},
              {"h", f.height}, {"ddd", 0},           {"assets", json::array()}};
    // The first layer is drawn on top: the ball over the path.
    root["layers"] = json::array(
        {shape_layer(1, "ball", layer_transform(json{{"a", 1}, {"k", keys}}), ball_shapes,
                     out_point),
         shape_layer(2, "path", layer_transform(fixed({0, 0, 0})), path_shapes, out_point)});
    return root.dump() + "\n";
}

} // namespace mp::exporting
