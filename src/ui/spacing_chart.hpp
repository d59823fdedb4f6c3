// The spacing chart's drag (no ImGui): pressing an in-between's tick and dragging it along the
// chart re-fits the span's profile so that frame lands where it is dropped (core/span_refit.hpp);
// the other ticks follow the new profile. One undo step per drag (a Document::EditScope of
// SetSpan edits); Escape cancels it. Every move re-fits from the span as it was at the press, so
// the result depends only on where the tick is, not on the path the pointer took.
#pragma once

#include "document.hpp"
#include "status_bar.hpp"

#include "core/keyed_timing.hpp"
#include "core/motion.hpp"

#include <optional>

namespace mp {

class SpacingChartDrag {
public:
    bool dragging() const { return m_scope.open(); }
    int span() const { return m_span; }
    long frame() const { return m_frame; }

    // Starts dragging frame `frame` of span `span` of `motion` (built from doc's scene).
    // Returns a refusal (a rest span, both keys smooth) and starts nothing then.
    std::optional<StatusMessage> begin(Document& doc, const Motion& motion, int span, long frame);
    // Moves the frame to `local`, its place within the span (0: key i, 1: key i+1; values
    // outside are allowed, the path's ends clamp them). Returns what to tell the user: the frame
    // and place, and the reason when the handles' limit clamped it.
    StatusMessage drag_to(double local);
    // Ends the drag: one undo step when the span changed (returns whether it did).
    bool end();
    void cancel();

private:
    Document::EditScope m_scope;
    std::optional<KeyedTiming> m_timing; // the timing at the press
    int m_span = -1;
    long m_frame = -1;
    double m_t = 0.0;
};

} // namespace mp
