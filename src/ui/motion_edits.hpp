// Edits of the motion parameters as the panel makes them: a typed or dragged value that would
// break a constraint of the paper is clamped to the nearest valid value, or refused, and the
// reason is returned for the status bar. The result is never NaN and always validates.
#pragma once

#include "status_bar.hpp"

#include "core/scene.hpp"

#include <optional>

namespace mp {

struct MotionEdit {
    MotionSpec motion;                    // the spec to use (the old one when refused)
    bool accepted = false;                // false: refused, nothing changes
    std::optional<StatusMessage> message; // why a value was clamped or refused
};

// Sine-constant k1 or k2 (eq. 4-12 need 0 <= k1 <= k2 <= 1): clamped into [0, 1] and against the
// other one. Non-finite values are refused.
MotionEdit edit_sine_constant(const MotionSpec& spec, bool edit_k1, double value);

// Trapezoid t1, t2 or v (eq. 14: v (1 + t2 - t1) / 2 = 1, 0 <= t1 <= t2 <= 1). The parameter in
// spec.timing.derived is recomputed by eq. 15, 16 or 17. A value whose derived partner would leave
// its range is clamped to the limit that keeps it valid, with the core's explanation, e.g.
// "v must be between 1 and 2 for t1 = 0.3: derived t2 would be 1.2 — v clamped to 1.54".
// Editing the derived parameter itself is refused.
MotionEdit edit_trapezoid(const MotionSpec& spec, TrapezoidParameter which, double value);

// Picks which trapezoid parameter is derived; the current values already satisfy eq. 14, so
// nothing else changes.
MotionSpec set_trapezoid_derived(const MotionSpec& spec, TrapezoidParameter derived);

// Duration in seconds, (0, 1e6] as Scene validation requires; clamped into [0.05, 1e6].
MotionEdit edit_duration(const MotionSpec& spec, double seconds);

// Arc-length table resolution (u step), [1e-4, 1]; clamped.
MotionEdit edit_resolution(const MotionSpec& spec, double resolution);

} // namespace mp
