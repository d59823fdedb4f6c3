#include "graph_view.hpp"

#include <algorithm>
#include <cmath>

namespace mp {

double GraphView::x_of(double t, double x0, double x1) const {
    return x0 + (t - m_t0) / (m_t1 - m_t0) * (x1 - x0);
}

double GraphView::t_at(double x, double x0, double x1) const {
    if (!(x1 != x0)) return m_t0;
    return m_t0 + (x - x0) / (x1 - x0) * (m_t1 - m_t0);
}

void GraphView::set(double t0, double t1) {
    if (!std::isfinite(t0) || !std::isfinite(t1)) return;
    if (t1 < t0) std::swap(t0, t1);
    double w = std::clamp(t1 - t0, min_width, 1.0);
    // Keep the centre where it was asked for, then slide the window back inside [0, 1].
    const double centre = 0.5 * (t0 + t1);
    double lo = centre - 0.5 * w;
    lo = std::clamp(lo, 0.0, 1.0 - w);
    m_t0 = lo;
    m_t1 = w >= 1.0 ? 1.0 : lo + w;
    if (w >= 1.0) m_t0 = 0.0;
}

void GraphView::zoom(double factor, double about) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    about = std::clamp(about, m_t0, m_t1);
    double w = std::clamp(width() / factor, min_width, 1.0);
    // The point under the pointer keeps its place on screen: its share of the window stays.
    const double share = width() > 0.0 ? (about - m_t0) / width() : 0.5;
    double lo = about - share * w;
    lo = std::clamp(lo, 0.0, 1.0 - w);
    m_t0 = w >= 1.0 ? 0.0 : lo;
    m_t1 = w >= 1.0 ? 1.0 : lo + w;
}

void GraphView::wheel(double notches, double about) {
    if (notches == 0.0 || !std::isfinite(notches)) return;
    zoom(std::pow(1.25, notches), about);
}

void GraphView::pan(double dt) {
    if (!std::isfinite(dt)) return;
    const double w = width();
    const double lo = std::clamp(m_t0 + dt, 0.0, 1.0 - w);
    m_t0 = lo;
    m_t1 = lo + w;
    if (w >= 1.0) m_t0 = 0.0, m_t1 = 1.0;
}

void GraphView::fit() {
    m_t0 = 0.0;
    m_t1 = 1.0;
}

} // namespace mp
