#include "curve_edit.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>

namespace mp {

namespace {

// An exact split scales the handles at the split segment's ends (`first`, `last`): computed ones
// would no longer be what their type computes, so they stop being computed and the shape stays.
void settle_split_ends(CurveSpec& spec, int first, int last) {
    stop_computing(spec, first);
    stop_computing(spec, last);
}

// Hermite: in tangents are explicit from here on (one per point), copied from the shared ones.
void make_in_tangents_explicit(CurveSpec& spec) {
    if (spec.tangents_in.empty()) spec.tangents_in = spec.tangents;
}

template <class T>
void insert_at_index(std::vector<T>& v, int index, const T& value) {
    v.insert(v.begin() + index, value);
}

} // namespace

BezierRole bezier_role(int index) {
    assert(index >= 0 && "a control point index");
    switch (index % 3) {
    case 0:
        return BezierRole::anchor;
    case 1:
        return BezierRole::handle_out;
    default:
        return BezierRole::handle_in;
    }
}

std::vector<glm::dvec2> default_hermite_tangents(const std::vector<glm::dvec2>& points) {
    std::vector<glm::dvec2> t(points.size(), glm::dvec2(0.0));
    for (std::size_t i = 0; i < points.size(); ++i)
        t[i] = auto_tangent(points, static_cast<int>(i));
    return t;
}

bool tangents_in_step(const CurveSpec& spec) {
    return spec.tangents.size() == spec.points.size() &&
           (spec.kind == CurveKind::hermite || !spec.tangents.empty());
}

// -------------------------------------------------------------------------------------------------
// Structural edits

int append_point(CurveSpec& spec, glm::dvec2 position) {
    const int index = static_cast<int>(spec.points.size());
    const bool hermite = spec.kind == CurveKind::hermite;
    const bool with_tangents = tangents_in_step(spec) || hermite;
    const bool with_in = !spec.tangents_in.empty() && spec.tangents_in.size() == spec.points.size();
    const bool with_types = hermite || handle_types_stored(spec);
    if (with_types) store_handle_types(spec); // the old points keep the types they have now
    spec.points.push_back(position);
    if (with_types) spec.handle_types.push_back(hermite ? HandleType::automatic : HandleType::free);
    if (!with_tangents) return index;
    spec.tangents.resize(static_cast<std::size_t>(index), glm::dvec2(0.0));
    glm::dvec2 t(0.0);
    if (index > 0) {
        t = position - spec.points[static_cast<std::size_t>(index - 1)];
        glm::dvec2& prev = spec.tangents[static_cast<std::size_t>(index - 1)];
        if (prev == glm::dvec2(0.0)) prev = t;
    }
    spec.tangents.push_back(t);
    if (with_in) spec.tangents_in.push_back(t);
    // The new point and an auto neighbour read each other: both from the new neighbours.
    if (hermite) recompute_handles_near(spec, {index, index});
    return index;
}

int insert_at(CurveSpec& spec, CurveParam at) {
    const int seg = at.segment;
    assert(seg >= 0 && seg < segment_count(spec) && "insert on an existing segment");
    const double u = std::clamp(at.u, 0.0, 1.0);
    const bool with_tangents = tangents_in_step(spec);
    auto& p = spec.points;

    if (spec.kind == CurveKind::bezier) {
        // de Casteljau at u: the segment becomes two with the same shape.
        const std::size_t b = static_cast<std::size_t>(3 * seg);
        const glm::dvec2 p0 = p[b], p1 = p[b + 1], p2 = p[b + 2], p3 = p[b + 3];
        const glm::dvec2 q0 = glm::mix(p0, p1, u), q1 = glm::mix(p1, p2, u),
                         q2 = glm::mix(p2, p3, u);
        const glm::dvec2 r0 = glm::mix(q0, q1, u), r1 = glm::mix(q1, q2, u);
        const glm::dvec2 m = glm::mix(r0, r1, u);
        p[b + 1] = q0;
        p[b + 2] = r0;
        const glm::dvec2 inserted[3] = {m, r1, q2};
        p.insert(p.begin() + static_cast<std::ptrdiff_t>(b + 3), inserted, inserted + 3);
        // Tangents kept from a Hermite life stay one per point (the new ones start at zero).
        const auto pad = [&](std::vector<glm::dvec2>& t) {
            if (t.size() + 3 == p.size())
                t.insert(t.begin() + static_cast<std::ptrdiff_t>(b + 3), 3, glm::dvec2(0.0));
        };
        if (with_tangents) pad(spec.tangents);
        if (!spec.tangents_in.empty()) pad(spec.tangents_in);
        if (spec.handle_types.size() + 3 == p.size()) {
            // The split leaves the new anchor's handles collinear with lengths u : 1 - u.
            const HandleType types[3] = {HandleType::aligned, HandleType::free, HandleType::free};
            spec.handle_types.insert(spec.handle_types.begin() + static_cast<std::ptrdiff_t>(b + 3),
                                     types, types + 3);
            settle_split_ends(spec, static_cast<int>(b), static_cast<int>(b + 6));
        }
        return 3 * seg + 3;
    }

    const int index = seg + 1;
    if (spec.kind == CurveKind::hermite && with_tangents) {
        // The exact split (see the header): both halves are the old cubic on [0, u] and [u, 1]
        // reparameterized to [0, 1], so their end derivatives are scaled by u and 1 - u.
        const CubicSegment s = hermite_segment(spec, seg);
        const glm::dvec2 position = s.position(u);
        const glm::dvec2 d = s.derivative(u);
        make_in_tangents_explicit(spec);
        const auto i = static_cast<std::size_t>(seg);
        spec.tangents[i] *= u;
        spec.tangents_in[i + 1] *= 1.0 - u;
        insert_at_index(p, index, position);
        insert_at_index(spec.tangents, index, (1.0 - u) * d);
        insert_at_index(spec.tangents_in, index, u * d);
        if (spec.handle_types.size() + 1 == p.size()) {
            insert_at_index(spec.handle_types, index, HandleType::aligned);
            settle_split_ends(spec, index - 1, index + 1);
        }
        return index;
    }

    const CubicSegment s = spec.kind == CurveKind::catmull_rom ? catmull_rom_segment(spec, seg)
                                                               : polyline_segment(spec, seg);
    insert_at_index(p, index, s.position(u));
    if (spec.handle_types.size() + 1 == p.size())
        insert_at_index(spec.handle_types, index,
                        with_tangents ? HandleType::automatic : HandleType::free);
    if (with_tangents) {
        // Kept tangents of another kind: the default at the new point, for a later Hermite life.
        insert_at_index(spec.tangents, index,
                        0.5 * (p[static_cast<std::size_t>(index + 1)] -
                               p[static_cast<std::size_t>(index - 1)]));
        if (spec.tangents_in.size() + 1 == p.size())
            insert_at_index(spec.tangents_in, index,
                            spec.tangents[static_cast<std::size_t>(index)]);
    }
    return index;
}

std::optional<PointRange> deletion_range(const CurveSpec& spec, int index) {
    const int n = static_cast<int>(spec.points.size());
    assert(index >= 0 && index < n && "delete an existing point");
    if (spec.kind != CurveKind::bezier || index == n - 1) return PointRange{index, index};
    if (bezier_role(index) != BezierRole::anchor) return std::nullopt;
    const int last_anchor = 3 * ((n - 1) / 3);
    PointRange r{index - 1, index + 1};
    if (index == 0)
        r = {0, 2};
    else if (index == last_anchor)
        r = {index - 2, index};
    r.last = std::min(r.last, n - 1);
    return r;
}

void erase_points(CurveSpec& spec, PointRange range) {
    assert(range.first >= 0 && range.last < static_cast<int>(spec.points.size()) &&
           "erase points that exist");
    if (range.empty()) return;
    const std::size_t n = spec.points.size();
    const auto erase = [&](std::vector<glm::dvec2>& v) {
        if (v.size() != n) return;
        v.erase(v.begin() + range.first, v.begin() + range.last + 1);
    };
    erase(spec.tangents);
    erase(spec.tangents_in);
    if (spec.handle_types.size() == n)
        spec.handle_types.erase(spec.handle_types.begin() + range.first,
                                spec.handle_types.begin() + range.last + 1);
    erase(spec.points);
    // The points either side of the gap are neighbours now.
    recompute_handles_near(spec, {range.first - 1, range.first});
}

// -------------------------------------------------------------------------------------------------
// Handle rules

DragBase drag_base(const CurveSpec& spec, int index) {
    DragBase base;
    base.index = index;
    const int n = static_cast<int>(spec.points.size());
    for (int j = -1; j <= 1; ++j) {
        const int k = index + j;
        base.around[static_cast<std::size_t>(j + 1)] =
            k >= 0 && k < n ? spec.points[static_cast<std::size_t>(k)] : glm::dvec2(0.0);
    }
    if (spec.kind != CurveKind::bezier || index < 0 || index >= n) return base;
    if (bezier_role(index) == BezierRole::anchor) return base;
    base.type = handle_type(spec, index);
    return base;
}

PointsWrite drag_point(const CurveSpec& spec, const DragBase& base, glm::dvec2 target, bool alone) {
    const int n = static_cast<int>(spec.points.size());
    const int k = base.index;
    assert(k >= 0 && k < n && "drag an existing point");
    if (spec.kind != CurveKind::bezier || alone) return {k, {target}};
    if (bezier_role(k) == BezierRole::anchor) {
        // The anchor carries its handles: they belong to the segments the anchor touches.
        const glm::dvec2 delta = target - base.around[1];
        PointsWrite w;
        w.first = std::max(k - 1, 0);
        if (k - 1 >= 0) w.positions.push_back(base.around[0] + delta);
        w.positions.push_back(target);
        if (k + 1 < n) w.positions.push_back(base.around[2] + delta);
        return w;
    }
    const int anchor = bezier_role(k) == BezierRole::handle_out ? k - 1 : k + 1;
    const int other = 2 * anchor - k;
    if (anchor < 0 || anchor >= n || other < 0 || other >= n) return {k, {target}};
    const glm::dvec2 a = spec.points[static_cast<std::size_t>(anchor)];
    const std::optional<glm::dvec2> partner =
        partner_handle(base.type, a, target, spec.points[static_cast<std::size_t>(other)]);
    if (!partner) return {k, {target}};
    if (k < other) return {k, {target, a, *partner}};
    return {other, {*partner, a, target}};
}

PointRange move_points(CurveSpec& spec, int first, const std::vector<glm::dvec2>& positions) {
    const int count = static_cast<int>(positions.size());
    assert(first >= 0 && first + count <= static_cast<int>(spec.points.size()) &&
           "move points that exist");
    if (count == 0) return {};
    const auto new_position = [&](int i) {
        return i >= first && i < first + count ? positions[static_cast<std::size_t>(i - first)]
                                               : spec.points[static_cast<std::size_t>(i)];
    };
    if (spec.kind == CurveKind::bezier && handle_types_stored(spec)) {
        // A handle that moves while its anchor stays was put there by hand.
        for (int i = first; i < first + count; ++i) {
            const int o = handle_type_owner(spec, i);
            if (o == i || o < 0 || o >= static_cast<int>(spec.points.size())) continue;
            if (new_position(i) != spec.points[static_cast<std::size_t>(i)] &&
                new_position(o) == spec.points[static_cast<std::size_t>(o)])
                stop_computing(spec, o);
        }
    }
    std::copy(positions.begin(), positions.end(), spec.points.begin() + first);
    const PointRange moved{first, first + count - 1};
    return merged(moved, recompute_handles_near(spec, moved));
}

void set_hermite_tangent(CurveSpec& spec, int index, glm::dvec2 tangent, TangentSide side) {
    assert(tangents_in_step(spec) && index >= 0 && index < static_cast<int>(spec.points.size()) &&
           "a tangent that exists");
    const auto i = static_cast<std::size_t>(index);
    HandleType type = handle_type(spec, index);
    // A computed tangent set by hand stops being computed (Blender: auto -> aligned, vector ->
    // free). Auto and vector are never inferred, so the types are stored here.
    if (type == HandleType::automatic) type = spec.handle_types[i] = HandleType::aligned;
    if (type == HandleType::vector) type = spec.handle_types[i] = HandleType::free;
    // Setting the in side on its own needs in tangents of its own.
    if (type == HandleType::free || side == TangentSide::in) make_in_tangents_explicit(spec);
    if (spec.tangents_in.size() != spec.points.size()) { // mirrored, out side: one tangent
        spec.tangents[i] = tangent;
        return;
    }
    glm::dvec2& set = side == TangentSide::out ? spec.tangents[i] : spec.tangents_in[i];
    glm::dvec2& other = side == TangentSide::out ? spec.tangents_in[i] : spec.tangents[i];
    const double set_length = glm::length(set);
    const double other_length = glm::length(other);
    if (type == HandleType::mirrored)
        other = tangent;
    else if (type == HandleType::aligned)
        // Same direction, the old ratio of lengths; equal when there is no ratio to keep.
        other = set_length > 0.0 ? tangent * (other_length / set_length) : tangent;
    set = tangent;
}

bool hermite_in_handle_shown(const CurveSpec& spec, int index) {
    if (spec.kind != CurveKind::hermite || !tangents_in_step(spec)) return false;
    const HandleType type = handle_type(spec, index);
    return type == HandleType::free || type == HandleType::aligned || type == HandleType::vector;
}

std::vector<glm::dvec2> bezier_pen_tail(int base_count, glm::dvec2 last, glm::dvec2 anchor,
                                        glm::dvec2 handle) {
    const glm::dvec2 mirror = 2.0 * anchor - handle;
    if (base_count <= 0) return {anchor, handle};
    switch (base_count % 3) {
    case 0: // the last point is an in handle: it becomes the mirror image
        return {mirror, anchor, handle};
    case 1: // the last point is an anchor without its out handle: a third of the way, straight
        return {last, last + (anchor - last) / 3.0, mirror, anchor, handle};
    default: // the last point is an out handle
        return {last, mirror, anchor, handle};
    }
}

} // namespace mp
