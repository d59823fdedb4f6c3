// Keyed timing (keyed_timing.hpp): spans between keys, the smoothing of smooth keys, evaluation
// by a binary search over the key times and one span profile.
#include "keyed_timing.hpp"

#include "format_number.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

namespace mp {

namespace {

constexpr double smooth_tolerance = 1e-9; // relative, for "the same speed on both sides"

// ds/dt in path fractions per second from a local slope over a span of `width` seconds moving
// `delta` of the path. A span that does not move has speed 0 whatever its profile's slope.
double world_speed(double local_slope, double delta, double width) {
    if (delta == 0.0) return 0.0;
    return local_slope * delta / width;
}

bool same_speed(double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
    return std::fabs(a - b) <= smooth_tolerance * std::max(std::fabs(a), std::fabs(b));
}

} // namespace

std::string_view to_string(KeyContinuity c) {
    switch (c) {
    case KeyContinuity::free:
        return "free";
    case KeyContinuity::smooth:
        return "smooth";
    case KeyContinuity::stop:
        return "stop";
    case KeyContinuity::impossible:
        return "cannot be made smooth";
    }
    return "?";
}

Status validate_keys(const std::vector<ResolvedKey>& keys,
                     const std::vector<TimingFunction>& spans) {
    if (keys.size() < 2)
        return Error{"", "keys",
                     "needs at least 2 keys (the start and the end), got " +
                         std::to_string(keys.size())};
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string path = "keys/" + std::to_string(i);
        const double t = keys[i].time;
        if (!std::isfinite(t))
            return Error{"", path + "/time", "must be a finite number, got " + format_number(t)};
        if (i == 0 && t != 0.0)
            return Error{"", path + "/time",
                         "the first key must be at time 0, got " + format_number(t)};
        if (i > 0 && !(t > keys[i - 1].time))
            return Error{"", path + "/time",
                         "must be greater than the previous key's " +
                             format_number(keys[i - 1].time) + ", got " + format_number(t)};
        const double p = keys[i].place;
        if (!std::isfinite(p) || p < 0.0 || p > 1.0)
            return Error{"", path + "/at",
                         "must be a fraction of the path length between 0 and 1, got " +
                             format_number(p)};
    }
    if (spans.size() != keys.size() - 1)
        return Error{"", "spans",
                     "needs one span per gap between keys: " + std::to_string(keys.size()) +
                         " keys need " + std::to_string(keys.size() - 1) + " spans, got " +
                         std::to_string(spans.size())};
    for (std::size_t i = 0; i < spans.size(); ++i) {
        if (Status s = validate(spans[i]); !s) {
            Error e = s.error();
            e.field = "spans/" + std::to_string(i) + "/" + e.field;
            return e;
        }
    }
    return Status::ok();
}

KeyedTiming::KeyedTiming()
    : KeyedTiming({{0.0, 0.0, false}, {1.0, 1.0, false}}, {TimingFunction{}}) {}

KeyedTiming::KeyedTiming(std::vector<ResolvedKey> keys, std::vector<TimingFunction> spans)
    : m_keys(std::move(keys)), m_given(std::move(spans)) {
    assert(validate_keys(m_keys, m_given).is_ok() && "KeyedTiming built from invalid keys");
    Span sentinel;
    sentinel.start = std::numeric_limits<double>::infinity();
    m_spans.assign(m_given.size() + 2, sentinel); // place_span sets the first one's p0
    m_kinds.resize(m_given.size());
    m_profiles.resize(m_given.size());
    m_bezier.reset(span_count());
    m_bucket.assign(m_given.size() + 1, 0);
    m_bucket_count = static_cast<double>(span_count());
    m_continuity.assign(m_keys.size(), KeyContinuity::free);
    for (int i = 0; i < span_count(); ++i)
        place_span(i);
    index_buckets(0, span_count());
    for (int i = 0; i < key_count(); ++i)
        smooth_key(i);
}

int KeyedTiming::bucket_of(double t) const {
    // Monotone in t (the rounding of t n is), which is all the index relies on. floor(t n), the
    // last bucket taking t = 1, with n kept as a double: no integer conversion before the
    // multiplication, and a min instead of a branch.
    const double scaled = t * m_bucket_count;
    const double last = m_bucket_count - 1.0;
    return static_cast<int>(scaled < last ? scaled : last);
}

int KeyedTiming::search(double t, int lo, int hi) const {
    // The last start <= t among spans lo..hi (the start of lo <= t is known).
    const auto first = m_spans.begin() + lo + 1;
    const auto last = m_spans.begin() + hi + 1;
    const auto after =
        std::partition_point(first, last, [t](const Span& s) { return s.start <= t; });
    return static_cast<int>(after - m_spans.begin()) - 1;
}

void KeyedTiming::index_buckets(int first, int last) {
    // m_bucket[b] = (the first span whose start is in bucket b or later) - 1: starts are
    // increasing and bucket_of monotone, so that is a partition point (0 when it is span 0).
    const int n = span_count();
    const auto spans_end = m_spans.begin() + n;
    for (int b = std::max(first, 0); b <= std::min(last, n); ++b) {
        const auto later = std::partition_point(
            m_spans.begin(), spans_end, [&](const Span& s) { return bucket_of(s.start) < b; });
        m_bucket[static_cast<std::size_t>(b)] =
            std::max(0, static_cast<int>(later - m_spans.begin()) - 1);
    }
}

void KeyedTiming::place_span(int i) {
    const auto k = static_cast<std::size_t>(i);
    const double d = duration();
    Span& s = m_spans[k];
    // Normalized key times; the last key is t = 1 exactly and the first t = 0, so a single span
    // has start 0 and width 1 and evaluates its profile at t itself.
    const double start = k == 0 ? 0.0 : m_keys[k].time / d;
    const double end = k + 2 == m_keys.size() ? 1.0 : m_keys[k + 1].time / d;
    s.start = start;
    s.inv_width = 1.0 / (end - start);
    s.p0 = m_keys[k].place;
    s.delta = m_keys[k + 1].place - s.p0;
    if (k + 2 == m_keys.size()) m_spans[k + 1].p0 = m_keys[k + 1].place; // the first sentinel
    m_profiles[k] = m_given[k];
    m_kinds[k] = m_given[k].kind;
    if (m_kinds[k] == ProfileKind::cubic_bezier)
        m_bezier.assign(i, m_given[k].cubic_bezier);
    else
        m_bezier.clear(i);
}

void KeyedTiming::renormalize() {
    for (int i = 0; i < span_count(); ++i) {
        // Only the times change: keep the smoothed profiles (the smoothing is in seconds and
        // does not depend on the duration).
        const auto k = static_cast<std::size_t>(i);
        const double d = duration();
        const double start = k == 0 ? 0.0 : m_keys[k].time / d;
        const double end = k + 2 == m_keys.size() ? 1.0 : m_keys[k + 1].time / d;
        m_spans[k].start = start;
        m_spans[k].inv_width = 1.0 / (end - start);
    }
    index_buckets(0, span_count());
}

void KeyedTiming::smooth_key(int i) {
    const auto k = static_cast<std::size_t>(i);
    m_continuity[k] = KeyContinuity::free;
    if (i <= 0 || i >= span_count() || !m_keys[k].smooth) return;
    const Span& left = m_spans[k - 1];
    const Span& right = m_spans[k];
    const TimingFunction& given_left = m_given[k - 1];
    const TimingFunction& given_right = m_given[k];
    const double width_left = m_keys[k].time - m_keys[k - 1].time;
    const double width_right = m_keys[k + 1].time - m_keys[k].time;
    const double delta_left = left.delta;
    const double delta_right = right.delta;
    const double v_left = world_speed(end_velocity(given_left), delta_left, width_left);
    const double v_right = world_speed(start_velocity(given_right), delta_right, width_right);
    // A cubic-bezier side is free when it moves and its handle has influence (x2 < 1 at its end,
    // x1 > 0 at its start): its slope is then (1 - y2) / (1 - x2) or y1 / x1.
    const bool free_left = given_left.kind == ProfileKind::cubic_bezier && delta_left != 0.0 &&
                           given_left.cubic_bezier.x2 < 1.0;
    const bool free_right = given_right.kind == ProfileKind::cubic_bezier && delta_right != 0.0 &&
                            given_right.cubic_bezier.x1 > 0.0;
    std::optional<double> target;
    if (free_left && free_right) {
        const bool fl = std::isfinite(v_left), fr = std::isfinite(v_right);
        target = fl && fr ? 0.5 * (v_left + v_right) : fl ? v_left : fr ? v_right : 0.0;
    } else if (free_left && std::isfinite(v_right)) {
        target = v_right;
    } else if (free_right && std::isfinite(v_left)) {
        target = v_left;
    }
    bool clamped = false;
    if (target) {
        if (free_left) {
            CubicBezierProfile& b = m_profiles[k - 1].cubic_bezier;
            const double slope = *target * width_left / delta_left;
            const double y2 = 1.0 - slope * (1.0 - b.x2);
            b.y2 = std::clamp(y2, -max_bezier_y, max_bezier_y);
            clamped = clamped || b.y2 != y2;
            m_bezier.set_heights(i - 1, b.y1, b.y2);
        }
        if (free_right) {
            CubicBezierProfile& b = m_profiles[k].cubic_bezier;
            const double slope = *target * width_right / delta_right;
            const double y1 = slope * b.x1;
            b.y1 = std::clamp(y1, -max_bezier_y, max_bezier_y);
            clamped = clamped || b.y1 != y1;
            m_bezier.set_heights(i, b.y1, b.y2);
        }
    }
    const KeySpeeds now = speeds(i);
    if (!clamped && same_speed(now.before, now.after))
        m_continuity[k] =
            now.before == 0.0 && now.after == 0.0 ? KeyContinuity::stop : KeyContinuity::smooth;
    else if (!clamped && now.before == 0.0 && now.after == 0.0)
        m_continuity[k] = KeyContinuity::stop;
    else
        m_continuity[k] = KeyContinuity::impossible;
}

KeySpeeds KeyedTiming::speeds(int i) const {
    const auto k = static_cast<std::size_t>(i);
    KeySpeeds out;
    if (i > 0) {
        const Span& s = m_spans[k - 1];
        out.before = world_speed(end_velocity(m_profiles[k - 1]), s.delta,
                                 m_keys[k].time - m_keys[k - 1].time);
    }
    if (i < span_count()) {
        const Span& s = m_spans[k];
        out.after = world_speed(start_velocity(m_profiles[k]), s.delta,
                                m_keys[k + 1].time - m_keys[k].time);
    }
    out.continuity = m_continuity[k];
    out.jump = i > 0 && i < span_count() && !same_speed(out.before, out.after) &&
               !(out.before == 0.0 && out.after == 0.0);
    return out;
}

inline int KeyedTiming::find_span(double t) const {
    // t is in [0, 1] (evaluate() and span_at() clamp it).
    const auto b = static_cast<std::size_t>(bucket_of(t));
    const int lo = m_bucket[b];
    const int hi = m_bucket[b + 1];
    if (hi - lo > 2) return search(t, lo, hi);
    // The span is the last one starting at or before t, and it lies in lo .. hi: starts up to lo
    // are <= t and starts after hi are > t (the sentinels too), so counting the next two is enough.
    const Span* next = m_spans.data() + lo + 1;
    return lo + static_cast<int>(next[0].start <= t) + static_cast<int>(next[1].start <= t);
}

int KeyedTiming::span_at(double t) const {
    return find_span(clamp_unit(t));
}

TimingSample KeyedTiming::evaluate(double t) const {
    t = clamp_unit(t);
    const auto i = static_cast<std::size_t>(find_span(t));
    const Span& s = m_spans[i];
    // t = 1 is tau = 1 exactly (the product with the reciprocal width may round below it), and
    // tau may round above 1 by an ulp just before the next key (t >= the start, so tau >= 0).
    const double scaled = (t - s.start) * s.inv_width;
    const double tau = t >= 1.0 ? 1.0 : scaled < 1.0 ? scaled : 1.0;
    TimingSample local;
    switch (m_kinds[i]) { // the profiles without parameters without touching the profile's memory
    case ProfileKind::linear:
        local = linear_ease(tau);
        break;
    case ProfileKind::sine: // tau is in [0, 1]: no second clamp
        local = detail::sine_ease_unit(tau);
        break;
    case ProfileKind::min_jerk:
        local = min_jerk_ease(tau);
        break;
    case ProfileKind::hold:
        local = hold_ease(tau);
        break;
    case ProfileKind::cubic_bezier:
        local = m_bezier.evaluate(static_cast<int>(i), tau);
        break;
    default:
        local = mp::evaluate(m_profiles[i], tau);
        break;
    }
    const double delta = s.delta;
    TimingSample out;
    // s(1) = 1 lands on the next key's place exactly (p0 + delta may round off it).
    out.s = local.s == 1.0 ? m_spans[i + 1].p0 : s.p0 + local.s * delta;
    if (delta == 0.0) return {out.s, 0.0, 0.0};
    out.v = local.v * delta * s.inv_width;
    out.a = local.a * delta * s.inv_width * s.inv_width;
    if (out.s < 0.0 || out.s > 1.0) // an overshoot stops at the path's end
        return {std::clamp(out.s, 0.0, 1.0), 0.0, 0.0};
    return out;
}

void KeyedTiming::update_key(int i, const ResolvedKey& key) {
    const auto k = static_cast<std::size_t>(i);
    const bool duration_changed = k + 1 == m_keys.size() && key.time != m_keys[k].time;
    const int old_bucket = i < span_count() ? bucket_of(m_spans[k].start) : 0;
    m_keys[k] = key;
    if (i > 0) place_span(i - 1);
    if (i < span_count()) place_span(i);
    if (duration_changed)
        renormalize();
    else if (i < span_count()) { // the buckets the moved boundary swept over
        const int new_bucket = bucket_of(m_spans[k].start);
        index_buckets(std::min(old_bucket, new_bucket), std::max(old_bucket, new_bucket) + 1);
    }
    for (int j = std::max(0, i - 1); j <= std::min(key_count() - 1, i + 1); ++j)
        smooth_key(j);
}

void KeyedTiming::update_span(int i, const TimingFunction& profile) {
    m_given[static_cast<std::size_t>(i)] = profile;
    place_span(i);
    smooth_key(i);
    smooth_key(i + 1);
}

} // namespace mp
