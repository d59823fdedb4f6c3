#include "spacing_chart.hpp"

#include "key_edits.hpp"

#include "core/format_number.hpp"
#include "core/span_refit.hpp"

#include <string>

namespace mp {

std::optional<StatusMessage> SpacingChartDrag::begin(Document& doc, const Motion& motion, int span,
                                                     long frame) {
    cancel();
    const double t = frame_time(frame, motion.fps()) / motion.duration();
    // A trial re-fit at the frame's own place tells whether the span can be dragged at all.
    const Expected<SpanRefit> trial = refit_span(motion.timing(), span, t, motion.at(t).s);
    if (!trial)
        return warning_message("Cannot drag frame " + std::to_string(frame) + ": " +
                               trial.error().message);
    m_timing = motion.timing();
    m_span = span;
    m_frame = frame;
    m_t = t;
    m_scope = Document::EditScope(doc, "Drag in-between " + std::to_string(frame));
    return std::nullopt;
}

StatusMessage SpacingChartDrag::drag_to(double local) {
    if (!dragging() || !m_timing) return info_message("");
    const double p0 = m_timing->key(m_span).place, p1 = m_timing->key(m_span + 1).place;
    const double place = p0 + local * (p1 - p0);
    const Expected<SpanRefit> r = refit_span(*m_timing, m_span, m_t, place);
    if (!r)
        return warning_message("Cannot drag frame " + std::to_string(m_frame) + ": " +
                               r.error().message);
    if (Status s = m_scope.apply(SetSpan{m_span, r->profile}); !s)
        return error_message(s.error().describe());
    const std::string where = "Frame " + std::to_string(m_frame) + " at place " +
                              format_readable(r->place, 4) + " (span " + std::to_string(m_span) +
                              " re-fitted as a cubic-bezier)";
    if (r->clamped)
        return warning_message(where + ": clamped, the span's handles cannot reach " +
                               format_readable(place, 4) + " (|y| <= 100)");
    return info_message(where);
}

bool SpacingChartDrag::end() {
    m_timing.reset();
    return m_scope.open() && m_scope.commit();
}

void SpacingChartDrag::cancel() {
    m_timing.reset();
    if (m_scope.open()) m_scope.cancel();
}

} // namespace mp
