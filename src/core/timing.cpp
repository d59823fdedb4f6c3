// The profile names of the scene file and the dispatch over the profiles. The profiles
// themselves live one per file: timing_sine.inl (inline, for the keyed timing's fast path),
// timing_sine_constant.cpp, timing_trapezoid.cpp.
#include "timing.hpp"

#include <array>
#include <utility>

namespace mp {

namespace {

constexpr std::array<std::pair<ProfileKind, std::string_view>, 8> profile_names{{
    {ProfileKind::linear, "linear"},
    {ProfileKind::sine, "sine"},
    {ProfileKind::sine_constant, "sine-constant"},
    {ProfileKind::trapezoid, "trapezoid"},
    {ProfileKind::hold, "hold"},
    {ProfileKind::cubic_bezier, "cubic-bezier"},
    {ProfileKind::min_jerk, "min-jerk"},
    {ProfileKind::preset, "preset"},
}};

constexpr std::array<std::pair<TrapezoidParameter, std::string_view>, 3> parameter_names{{
    {TrapezoidParameter::t1, "t1"},
    {TrapezoidParameter::t2, "t2"},
    {TrapezoidParameter::v, "v"},
}};

} // namespace

std::string_view to_string(ProfileKind kind) {
    for (const auto& [k, name] : profile_names)
        if (k == kind) return name;
    return "?";
}

std::optional<ProfileKind> profile_kind_from_string(std::string_view name) {
    for (const auto& [k, n] : profile_names)
        if (n == name) return k;
    return std::nullopt;
}

std::string_view to_string(TrapezoidParameter p) {
    for (const auto& [k, name] : parameter_names)
        if (k == p) return name;
    return "?";
}

std::optional<TrapezoidParameter> trapezoid_parameter_from_string(std::string_view name) {
    for (const auto& [k, n] : parameter_names)
        if (n == name) return k;
    return std::nullopt;
}

Status validate(const TimingFunction& f) {
    // Both parameter sets are checked whatever the active profile is: the document keeps them
    // all, and switching the profile in the editor must never reveal an invalid one.
    if (Status s = validate(f.sine_constant); !s) return s;
    if (Status s = validate(f.trapezoid, f.derived); !s) return s;
    return validate(f.cubic_bezier);
}

TimingSample hold_ease(double t) {
    return {clamp_unit(t) >= 1.0 ? 1.0 : 0.0, 0.0, 0.0};
}

TimingSample min_jerk_ease(double t) {
    t = clamp_unit(t);
    const double w = 1.0 - t;
    // s = t^3 (10 - 15 t + 6 t^2), the quintic with s' = s'' = 0 at both ends.
    return {t * t * t * (10.0 + t * (-15.0 + 6.0 * t)), 30.0 * t * t * w * w,
            60.0 * t * w * (1.0 - 2.0 * t)};
}

double start_velocity(const TimingFunction& f) {
    return evaluate(f, 0.0).v;
}

double end_velocity(const TimingFunction& f) {
    return evaluate(f, 1.0).v;
}

TimingSample evaluate(const TimingFunction& f, double t) {
    switch (f.kind) {
    case ProfileKind::linear:
        return linear_ease(t);
    case ProfileKind::sine:
        return sine_ease(t);
    case ProfileKind::sine_constant:
        return evaluate(f.sine_constant, t);
    case ProfileKind::trapezoid:
        return evaluate(f.trapezoid, t);
    case ProfileKind::hold:
        return hold_ease(t);
    case ProfileKind::cubic_bezier:
        return evaluate(f.cubic_bezier, t);
    case ProfileKind::min_jerk:
        return min_jerk_ease(t);
    case ProfileKind::preset:
        return evaluate(f.preset, t);
    }
    return linear_ease(t);
}

} // namespace mp
