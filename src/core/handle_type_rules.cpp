#include "handle_type_rules.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mp {

namespace {

// Relative tolerance of the inference: equal or collinear to rounding of a typed or dragged value.
constexpr double infer_tolerance = 1e-9;

bool has_handles(const CurveSpec& spec) {
    return spec.kind == CurveKind::bezier ||
           (spec.kind == CurveKind::hermite && spec.tangents.size() == spec.points.size());
}

int count(const CurveSpec& spec) {
    return static_cast<int>(spec.points.size());
}

glm::dvec2 at(const std::vector<glm::dvec2>& v, int i) {
    return v[static_cast<std::size_t>(i)];
}
glm::dvec2& at(std::vector<glm::dvec2>& v, int i) {
    return v[static_cast<std::size_t>(i)];
}

double cross(glm::dvec2 a, glm::dvec2 b) {
    return a.x * b.y - a.y * b.x;
}

// `v` scaled to `length` (zero when v is zero: there is no direction to keep).
glm::dvec2 with_length(glm::dvec2 v, double length) {
    const double l = glm::length(v);
    return l > 0.0 ? v * (length / l) : glm::dvec2(0.0);
}

// Hermite: in tangents explicit from here on (one per point).
void store_in_tangents(CurveSpec& spec) {
    if (spec.tangents_in.size() != spec.points.size()) spec.tangents_in = spec.tangents;
}

// The Bezier anchors' positions as Hermite-like points: anchor k is control point 3k.
struct BezierAnchors {
    const CurveSpec& spec;
    glm::dvec2 anchor(int k) const { return at(spec.points, 3 * k); }
};

PointRange apply_hermite(CurveSpec& spec, int i, HandleType type) {
    const int n = count(spec);
    if (type == HandleType::automatic) {
        const glm::dvec2 t = auto_tangent(spec.points, i);
        at(spec.tangents, i) = t;
        if (spec.tangents_in.size() == spec.points.size()) at(spec.tangents_in, i) = t;
        return {i, i};
    }
    if (type == HandleType::vector) {
        if (n < 2) return {};
        store_in_tangents(spec);
        const glm::dvec2 p = at(spec.points, i);
        const glm::dvec2 out = i + 1 < n ? at(spec.points, i + 1) - p : p - at(spec.points, i - 1);
        const glm::dvec2 in = i > 0 ? p - at(spec.points, i - 1) : out;
        at(spec.tangents, i) = out;
        at(spec.tangents_in, i) = in;
        return {i, i};
    }
    return {};
}

PointRange apply_bezier(CurveSpec& spec, int a, HandleType type) {
    const int n = count(spec);
    if (a < 0 || a >= n) return {};
    const BezierAnchors anchors{spec};
    const int k = a / 3;
    const bool prev = k > 0, next = 3 * (k + 1) < n;
    const glm::dvec2 p = anchors.anchor(k);
    glm::dvec2 in(0.0), out(0.0); // tangents dP/du; the handles sit a third of them away
    if (type == HandleType::automatic) {
        std::vector<glm::dvec2> around;
        if (prev) around.push_back(anchors.anchor(k - 1));
        around.push_back(p);
        if (next) around.push_back(anchors.anchor(k + 1));
        in = out = auto_tangent(around, prev ? 1 : 0);
    } else if (type == HandleType::vector) {
        if (prev) in = p - anchors.anchor(k - 1);
        if (next) out = anchors.anchor(k + 1) - p;
    } else {
        return {};
    }
    PointRange written{a, a};
    if (prev) {
        at(spec.points, a - 1) = p - in / 3.0;
        written.first = a - 1;
    }
    // An out handle without a next anchor yet (a pending segment) keeps where the pen put it.
    if (a + 1 < n && (next || type == HandleType::automatic)) {
        at(spec.points, a + 1) = p + out / 3.0;
        written.last = a + 1;
    }
    return written;
}

} // namespace

bool handle_types_stored(const CurveSpec& spec) {
    return !spec.points.empty() && spec.handle_types.size() == spec.points.size();
}

int handle_type_owner(const CurveSpec& spec, int index) {
    if (index < 0 || index >= count(spec)) return -1;
    if (spec.kind != CurveKind::bezier) return index;
    switch (index % 3) {
    case 0:
        return index;
    case 1:
        return index - 1;
    default:
        return index + 1;
    }
}

HandleType inferred_handle_type(const CurveSpec& spec, int index) {
    const int o = handle_type_owner(spec, index);
    if (o < 0 || o >= count(spec) || !has_handles(spec)) return HandleType::free;
    if (spec.kind == CurveKind::hermite) {
        if (spec.tangents_in.size() != spec.points.size()) return HandleType::mirrored;
        const glm::dvec2 out = at(spec.tangents, o), in = at(spec.tangents_in, o);
        if (in == out) return HandleType::mirrored;
        const double lo = glm::length(out), li = glm::length(in);
        if (lo > 0.0 && li > 0.0 && glm::dot(in, out) > 0.0 &&
            std::abs(cross(in, out)) <= infer_tolerance * lo * li)
            return HandleType::aligned;
        return HandleType::free;
    }
    // Bezier: both handles of the anchor must exist.
    if (o == 0 || o + 1 >= count(spec)) return HandleType::free;
    const glm::dvec2 a = at(spec.points, o);
    const glm::dvec2 in = at(spec.points, o - 1) - a, out = at(spec.points, o + 1) - a;
    const double scale = std::max(1.0, glm::length(out));
    if (glm::length(in + out) <= infer_tolerance * scale) return HandleType::mirrored;
    const double lo = glm::length(out), li = glm::length(in);
    if (lo > 0.0 && li > 0.0 && glm::dot(in, out) < 0.0 &&
        std::abs(cross(in, out)) <= infer_tolerance * lo * li)
        return HandleType::aligned;
    return HandleType::free;
}

HandleType handle_type(const CurveSpec& spec, int index) {
    const int o = handle_type_owner(spec, index);
    if (o < 0 || o >= count(spec) || !has_handles(spec)) return HandleType::free;
    if (handle_types_stored(spec)) return spec.handle_types[static_cast<std::size_t>(o)];
    return inferred_handle_type(spec, o);
}

bool handle_types_are_inferred(const CurveSpec& spec) {
    if (!handle_types_stored(spec)) return true;
    for (int i = 0; i < count(spec); ++i) {
        if (handle_type_owner(spec, i) != i) continue; // a Bezier handle's entry is unused
        if (spec.handle_types[static_cast<std::size_t>(i)] != inferred_handle_type(spec, i))
            return false;
    }
    return true;
}

void store_handle_types(CurveSpec& spec) {
    if (handle_types_stored(spec)) return;
    std::vector<HandleType> types(spec.points.size(), HandleType::free);
    for (int i = 0; i < count(spec); ++i)
        types[static_cast<std::size_t>(i)] = handle_type(spec, i);
    spec.handle_types = std::move(types);
}

glm::dvec2 auto_tangent(const std::vector<glm::dvec2>& points, int i) {
    const int n = static_cast<int>(points.size());
    if (n < 2 || i < 0 || i >= n) return glm::dvec2(0.0);
    if (i == 0) return at(points, 1) - at(points, 0);
    if (i == n - 1) return at(points, n - 1) - at(points, n - 2);
    return 0.5 * (at(points, i + 1) - at(points, i - 1));
}

PointRange apply_handle_type(CurveSpec& spec, int index) {
    const int o = handle_type_owner(spec, index);
    if (o < 0 || o >= count(spec) || !has_handles(spec)) return {};
    const HandleType type = handle_type(spec, o);
    if (type != HandleType::automatic && type != HandleType::vector) return {};
    return spec.kind == CurveKind::hermite ? apply_hermite(spec, o, type)
                                           : apply_bezier(spec, o, type);
}

PointRange recompute_handles_near(CurveSpec& spec, PointRange changed) {
    const int n = count(spec);
    if (changed.empty() || !has_handles(spec) || !handle_types_stored(spec)) return {};
    changed = {std::max(changed.first, 0), std::min(changed.last, n - 1)};
    if (changed.empty()) return {};
    PointRange written;
    if (spec.kind == CurveKind::hermite) {
        for (int i = std::max(changed.first - 1, 0); i <= std::min(changed.last + 1, n - 1); ++i)
            written = merged(written, apply_handle_type(spec, i));
        return written;
    }
    // Auto and vector handles read the anchors next to theirs: the anchors from one before the
    // first changed one (control point 3k - 1 .. 3k + 1 belongs to anchor k) to one after the last.
    const int first = std::max((changed.first + 1) / 3 - 1, 0);
    const int last = (changed.last + 1) / 3 + 1;
    for (int k = first; k <= last && 3 * k < n; ++k)
        written = merged(written, apply_handle_type(spec, 3 * k));
    return written;
}

void stop_computing(CurveSpec& spec, int index) {
    const int o = handle_type_owner(spec, index);
    if (o < 0 || o >= count(spec) || !handle_types_stored(spec)) return;
    HandleType& t = spec.handle_types[static_cast<std::size_t>(o)];
    if (t == HandleType::automatic) t = HandleType::aligned;
    if (t == HandleType::vector) t = HandleType::free;
}

PointRange set_handle_type(CurveSpec& spec, PointRange points, HandleType type) {
    const int n = count(spec);
    if (points.empty() || !has_handles(spec)) return {};
    store_handle_types(spec);
    PointRange written;
    for (int i = std::max(points.first, 0); i <= std::min(points.last, n - 1); ++i) {
        const int o = handle_type_owner(spec, i);
        if (o < 0 || o >= n) continue;
        spec.handle_types[static_cast<std::size_t>(o)] = type;
        if (type == HandleType::automatic || type == HandleType::vector) {
            written = merged(written, apply_handle_type(spec, o));
            continue;
        }
        if (type == HandleType::free) continue;
        if (spec.kind == CurveKind::hermite) {
            if (spec.tangents_in.size() != spec.points.size()) continue; // in = out already
            const glm::dvec2 out = at(spec.tangents, o);
            glm::dvec2& in = at(spec.tangents_in, o);
            in = type == HandleType::mirrored ? out : with_length(out, glm::length(in));
            if (in == glm::dvec2(0.0)) in = out;
            written = merged(written, {o, o});
            continue;
        }
        if (o == 0 || o + 1 >= n) continue; // an end anchor has one handle: nothing to match
        const glm::dvec2 a = at(spec.points, o);
        const glm::dvec2 out = at(spec.points, o + 1) - a;
        glm::dvec2& in = at(spec.points, o - 1);
        const glm::dvec2 side =
            type == HandleType::mirrored ? -out : with_length(-out, glm::length(in - a));
        if (side != glm::dvec2(0.0) || type == HandleType::mirrored) in = a + side;
        written = merged(written, {o - 1, o - 1});
    }
    return written;
}

std::optional<glm::dvec2> partner_handle(HandleType type, glm::dvec2 anchor, glm::dvec2 target,
                                         glm::dvec2 other) {
    switch (type) {
    case HandleType::mirrored:
        return 2.0 * anchor - target;
    case HandleType::aligned:
    case HandleType::automatic: {
        const glm::dvec2 side = with_length(anchor - target, glm::length(other - anchor));
        if (side == glm::dvec2(0.0)) return std::nullopt; // no direction to align to
        return anchor + side;
    }
    case HandleType::free:
    case HandleType::vector:
        break;
    }
    return std::nullopt;
}

} // namespace mp
