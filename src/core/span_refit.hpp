// Re-fitting a span's profile through a dragged in-between: the spacing chart's gesture (an
// animator slides one tick of the chart on a key drawing; the others follow the new ease).
//
// The profile becomes (or stays) a CSS cubic-bezier (timing.hpp). Its x handles x1, x2 are kept,
// so theta*(tau) with x(theta*) = tau is unchanged for every frame, and
//   s(tau) = 3 (1 - theta)^2 theta y1 + 3 (1 - theta) theta^2 y2 + theta^3
// is linear in (y1, y2): the dragged frame lands on the wanted place by one linear solve (the
// smallest change of (y1, y2) that does it), exact up to rounding, and s(0) = 0, s(1) = 1 hold by
// construction. Every other frame follows the re-fitted curve. A handle beside a smooth key is
// left as smoothing sets it (keyed_timing.hpp): only the free one moves; with both keys smooth
// the span has no free handle and the re-fit is refused.
// Another profile is first replaced by the cubic-bezier x1 = 1/3, x2 = 2/3 with y1 = v(0) / 3 and
// y2 = 1 - v(1) / 3 (x(theta) = theta; the cubic with the profile's end speeds: linear stays
// s = t exactly, sine becomes 3 t^2 - 2 t^3).
#pragma once

#include "expected.hpp"
#include "keyed_timing.hpp"
#include "timing.hpp"

namespace mp {

// The cubic-bezier a re-fit starts from (see above); a cubic-bezier profile is returned as is.
// End speeds beyond 3 max_bezier_y (vertical starts) are clamped so |y| <= max_bezier_y.
TimingFunction as_cubic_bezier(const TimingFunction& profile);

struct SpanRefit {
    TimingFunction profile; // the span's new given profile (for SetSpan)
    double place = 0.0;     // where the frame lands (fraction of the path), = the wanted one
                            // unless clamped
    bool clamped = false; // the wanted place needed |y| > max_bezier_y: it lands as near as it can
};

// Span `span` of `timing` re-fitted so that the motion at normalized time `t` (a frame strictly
// inside the span) is at `place` (fraction of the path length). Errors (field "spans/i"): no such
// span, t not strictly inside it, a span whose two keys share one place (a rest: every in-between
// sits on it), both keys smooth, a non-finite place. Cost: one copy of `timing` (O(keys)) and a
// few span evaluations.
Expected<SpanRefit> refit_span(const KeyedTiming& timing, int span, double t, double place);

} // namespace mp
