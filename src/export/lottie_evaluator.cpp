// A Lottie position player from the bodymovin schema: between key k and k + 1 (times t in
// frames) the value moves along the cubic (s_k, s_k + to_k, s_k+1 + ti_k, s_k+1) by arc length,
// the fraction of its length given by the easing cubic-bezier(o.x, o.y, i.x, i.y) of the
// fraction of the time; a key with h = 1 holds s_k; before the first key the first value, after
// the last key the last value.
#include "bezier_math.hpp"
#include "format_evaluators.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace mp::exporting {

namespace {

using json = nlohmann::json;

Error lottie_error(std::string field, std::string message) {
    return Error{"", std::move(field), "lottie: " + std::move(message)};
}

double scalar(const json& v) { // Lottie writes easing components as numbers or 1-arrays
    if (v.is_array() && !v.empty()) return v[0].get<double>();
    return v.get<double>();
}

glm::dvec2 vec2(const json& v) {
    return {v.at(0).get<double>(), v.at(1).get<double>()};
}

glm::dvec2 static_vec2(const json& property) {
    if (!property.is_object() || property.value("a", 0) != 0) return glm::dvec2(0.0);
    return vec2(property.at("k"));
}

struct Key {
    double t = 0.0;
    glm::dvec2 s{0.0};
    bool hold = false;
    bool has_ease = false;
    double ox = 0, oy = 0, ix = 1, iy = 1;
    glm::dvec2 to{0.0}, ti{0.0};
};

} // namespace

Expected<Positions> evaluate_lottie(std::string_view text, long frame_count) {
    const json root = json::parse(text, nullptr, false);
    if (root.is_discarded()) return lottie_error("", "not valid JSON");
    try {
        const json* ball = nullptr;
        for (const json& layer : root.at("layers"))
            if (layer.value("nm", "") == "ball") ball = &layer;
        if (!ball) return lottie_error("/layers", "no layer named \"ball\"");
        const json& ks = ball->at("ks");
        const glm::dvec2 anchor = ks.contains("a") ? static_vec2(ks.at("a")) : glm::dvec2(0.0);
        // The ellipse centre inside the layer: the group's transform offset plus its own p.
        glm::dvec2 offset{0.0};
        for (const json& shape : ball->at("shapes"))
            if (shape.value("ty", "") == "gr")
                for (const json& item : shape.at("it")) {
                    if (item.value("ty", "") == "el") offset += static_vec2(item.at("p"));
                    if (item.value("ty", "") == "tr")
                        offset += static_vec2(item.at("p")) - static_vec2(item.at("a"));
                }
        const json& p = ks.at("p");
        std::vector<Key> keys;
        if (p.value("a", 0) == 0) {
            keys.push_back(Key{0.0, vec2(p.at("k"))});
        } else {
            for (const json& k : p.at("k")) {
                Key key;
                key.t = k.at("t").get<double>();
                key.s = vec2(k.at("s"));
                key.hold = k.value("h", 0) == 1;
                if (k.contains("o") && k.contains("i")) {
                    key.has_ease = true;
                    key.ox = scalar(k.at("o").at("x"));
                    key.oy = scalar(k.at("o").at("y"));
                    key.ix = scalar(k.at("i").at("x"));
                    key.iy = scalar(k.at("i").at("y"));
                }
                if (k.contains("to")) key.to = vec2(k.at("to"));
                if (k.contains("ti")) key.ti = vec2(k.at("ti"));
                keys.push_back(key);
            }
        }
        if (keys.empty()) return lottie_error("/layers/ball/ks/p/k", "no keyframes");
        for (std::size_t i = 1; i < keys.size(); ++i)
            if (!(keys[i].t >= keys[i - 1].t))
                return lottie_error("/layers/ball/ks/p/k/" + std::to_string(i) + "/t",
                                    "key times must not decrease");
        Positions out;
        for (long n = 0; n < frame_count; ++n) {
            const double f = static_cast<double>(n);
            glm::dvec2 value;
            if (f <= keys.front().t) {
                value = keys.front().s;
            } else if (f >= keys.back().t) {
                value = keys.back().s;
            } else {
                const auto next = std::upper_bound(keys.begin(), keys.end(), f,
                                                   [](double x, const Key& k) { return x < k.t; });
                const Key& a = *(next - 1);
                const Key& b = *next;
                if (a.hold || !a.has_ease) {
                    value = a.s;
                } else {
                    const double x = (f - a.t) / (b.t - a.t);
                    const double progress = cubic_bezier_ease(a.ox, a.oy, a.ix, a.iy, x);
                    const Bezier spatial{a.s, a.s + a.to, b.s + a.ti, b.s};
                    value = spatial.position(param_at_length_fraction(spatial, progress));
                }
            }
            out.push_back(value + offset - anchor);
        }
        return out;
    } catch (const json::exception& e) {
        return lottie_error("", std::string("missing or malformed field: ") + e.what());
    }
}

} // namespace mp::exporting
