// The direct interpolant of u(s) on a knot interval of the exact method (arc_length_direct.hpp).
#include "arc_length_direct.hpp"

#include <algorithm>
#include <cmath>

namespace mp::detail {

namespace {

constexpr auto order = static_cast<std::size_t>(direct_order);

constexpr std::array<double, order + 1> reciprocals = [] {
    std::array<double, order + 1> r{};
    for (std::size_t n = 1; n < r.size(); ++n)
        r[n] = 1.0 / static_cast<double>(n);
    return r;
}();

// (-j/2 - (n - j)) / n: the weights of the recurrence of a power, n h_0 g_n =
// sum_j (-j/2 - (n - j)) h_j g_(n-j), for g = h^(-1/2).
constexpr std::array<std::array<double, order>, order> inverse_root_weights = [] {
    std::array<std::array<double, order>, order> w{};
    for (std::size_t n = 1; n < w.size(); ++n) {
        for (std::size_t j = 1; j <= n; ++j) {
            w[n][j - 1] = (-0.5 * static_cast<double>(j) - static_cast<double>(n - j)) /
                          static_cast<double>(n);
        }
    }
    return w;
}();

// C(n, k) for n <= 2K.
constexpr std::array<std::array<double, 2 * order + 1>, 2 * order + 1> binomials = [] {
    std::array<std::array<double, 2 * order + 1>, 2 * order + 1> c{};
    for (std::size_t n = 0; n < c.size(); ++n) {
        c[n][0] = 1.0;
        for (std::size_t k = 1; k <= n; ++k)
            c[n][k] = c[n - 1][k - 1] + (k < n ? c[n - 1][k] : 0.0);
    }
    return c;
}();

// With W_k(m) = sum_{n <= m} C(k + n, n) 2^-n, the two-point interpolant of order k takes at the
// middle P(1/2) = 2^-(k+1) sum_{i <= k} (A_i + B_i (-1)^i) 2^-i W_k(k - i).
constexpr std::array<std::array<double, order + 1>, order + 1> half_weights = [] {
    std::array<std::array<double, order + 1>, order + 1> w{};
    for (std::size_t k = 0; k <= order; ++k) {
        double sum = 0.0;
        double half = 1.0;
        for (std::size_t m = 0; m <= k; ++m) {
            sum += binomials[k + m][m] * half;
            half *= 0.5;
            w[k][m] = sum;
        }
    }
    return w;
}();

// P(1/2) of the two-point interpolant of order k, from the normalized Taylor data.
double two_point_at_half(const UTaylor& a, const UTaylor& b, std::size_t k) {
    double sum = 0.0;
    double half = 1.0;
    for (std::size_t i = 0; i <= k; ++i) {
        sum += ((i % 2 == 0 ? b[i] : -b[i]) + a[i]) * half * half_weights[k][k - i];
        half *= 0.5;
    }
    return sum * std::ldexp(1.0, -static_cast<int>(k + 1));
}

// R's coefficients from the normalized Taylor data A (at sigma = 0, A[0] = 0) and B (at 1,
// B[0] = 1). R is the order-(K - 1) two-point interpolant of (P - sigma) / (sigma (1 - sigma)):
// its Taylor data at 0 and 1 follow from A and B by dividing by sigma (1 - sigma) (running sums),
// and each side is (1 - sigma)^-K resp. sigma^-K expanded to order K - 1 (binomial series).
void r_coefficients(const UTaylor& a, const UTaylor& b, DirectInterpolant& out) {
    std::array<double, order> at_lo{};
    std::array<double, order> at_hi{};
    double lo_sum = 0.0;
    double hi_sum = 0.0;
    for (std::size_t j = 0; j < order; ++j) {
        lo_sum += j == 0 ? a[1] - 1.0 : a[j + 1];
        at_lo[j] = lo_sum;
        hi_sum = (j == 0 ? b[1] - 1.0 : b[j + 1]) - hi_sum;
        at_hi[j] = -hi_sum;
    }
    for (std::size_t j = 0; j < order; ++j) {
        double l = 0.0;
        double m = 0.0;
        for (std::size_t i = 0; i <= j; ++i) {
            const double c = binomials[order - 1 + j - i][j - i];
            l += at_lo[i] * c;
            m += ((j - i) % 2 == 0 ? at_hi[i] : -at_hi[i]) * c;
        }
        out.left[j] = l;
        out.right[j] = m;
    }
}

// The gap between orders K and K - 1 at the middle below which order K is taken as exact.
constexpr double direct_gap = 0x1p-50;

} // namespace

UTaylor u_taylor(glm::dvec2 da, glm::dvec2 db, glm::dvec2 dc, double u) {
    // P'(u + delta) = v0 + v1 delta + v2 delta^2 with delta = u(s) - u the series being built,
    // h = |P'|^2 and g = h^(-1/2) = du/ds, so a[n + 1] = g_n / (n + 1). Symmetric sums are taken
    // once per pair and no division is left in the loop.
    const double v1x = 2.0 * da.x * u + db.x;
    const double v1y = 2.0 * da.y * u + db.y;
    std::array<double, order> vx{};
    std::array<double, order> vy{};
    std::array<double, order> h{};
    std::array<double, order> g{};
    UTaylor a{};
    vx[0] = (da.x * u + db.x) * u + dc.x;
    vy[0] = (da.y * u + db.y) * u + dc.y;
    h[0] = vx[0] * vx[0] + vy[0] * vy[0];
    const double inv_h0 = 1.0 / h[0];
    g[0] = std::sqrt(inv_h0);
    a[1] = g[0];
    for (std::size_t n = 1; n < order; ++n) {
        // Coefficient n of delta^2.
        double e = n % 2 == 0 ? a[n / 2] * a[n / 2] : 0.0;
        double e_pairs = 0.0;
        for (std::size_t i = 1; 2 * i < n; ++i)
            e_pairs += a[i] * a[n - i];
        e += 2.0 * e_pairs;
        vx[n] = v1x * a[n] + da.x * e;
        vy[n] = v1y * a[n] + da.y * e;
        double hx = 0.0;
        double hy = 0.0;
        for (std::size_t i = 0; 2 * i < n; ++i) {
            hx += vx[i] * vx[n - i];
            hy += vy[i] * vy[n - i];
        }
        double hn = 2.0 * (hx + hy);
        if (n % 2 == 0) hn += vx[n / 2] * vx[n / 2] + vy[n / 2] * vy[n / 2];
        h[n] = hn;
        double g_even = 0.0;
        double g_odd = 0.0;
        for (std::size_t j = 1; j <= n; j += 2) {
            g_odd += inverse_root_weights[n][j - 1] * h[j] * g[n - j];
            if (j + 1 <= n) g_even += inverse_root_weights[n][j] * h[j + 1] * g[n - j - 1];
        }
        g[n] = (g_odd + g_even) * inv_h0;
        a[n + 1] = g[n] * reciprocals[n + 1];
    }
    return a;
}

bool make_direct_interpolant(const UTaylor& at_lo, const UTaylor& at_hi, double width, double ds,
                             DirectInterpolant& out) {
    if (!(width > 0.0 && ds > 0.0)) return false;
    // Normalized: u = u_k + width P(sigma), sigma = t / ds.
    UTaylor a{};
    UTaylor b{};
    b[0] = 1.0;
    double power = 1.0 / width;
    for (std::size_t j = 1; j <= order; ++j) {
        power *= ds;
        a[j] = at_lo[j] * power;
        b[j] = at_hi[j] * power;
    }
    const double gap = two_point_at_half(a, b, order) - two_point_at_half(a, b, order - 1);
    if (!(std::abs(gap) <= direct_gap)) return false;
    r_coefficients(a, b, out);
    for (std::size_t j = 0; j < order; ++j) {
        if (!std::isfinite(out.left[j]) || !std::isfinite(out.right[j])) return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------------
// DirectInterpolantCache

void DirectInterpolantCache::reset(std::size_t size) {
    m_size = size;
    m_capacity = size;
    m_states = size > 0 ? std::make_unique<std::atomic<State>[]>(size) : nullptr;
    // Never touched until written: a table's first lookups pay for the pages they use only.
    m_values = size > 0 ? std::make_unique_for_overwrite<DirectInterpolant[]>(size) : nullptr;
}

void DirectInterpolantCache::grow(std::size_t size) {
    if (size <= m_size) return;
    if (size > m_capacity) {
        // Doubling, as the knot array grows: an edit that moves a run to the end costs O(1)
        // amortized here too.
        DirectInterpolantCache bigger;
        bigger.reset(std::max(size, 2 * m_capacity));
        bigger.copy_slots(*this, 0, 0, m_size);
        *this = std::move(bigger);
    }
    forget(m_size, size - m_size);
    m_size = size;
}

void DirectInterpolantCache::forget(std::size_t first, std::size_t count) {
    for (std::size_t i = first; i < first + count && i < m_capacity; ++i)
        m_states[i].store(State::unknown, std::memory_order_relaxed);
}

void DirectInterpolantCache::copy_slots(const DirectInterpolantCache& from, std::size_t from_first,
                                        std::size_t to_first, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        // No lookup runs during a non-const call, so no slot is claimed; only published values
        // are read.
        const State s = from.m_states[from_first + k].load(std::memory_order_relaxed);
        const bool ready = s == State::ready;
        if (ready) m_values[to_first + k] = from.m_values[from_first + k];
        m_states[to_first + k].store(ready || s == State::polished ? s : State::unknown,
                                     std::memory_order_relaxed);
    }
}

// const, as the lookups that call it: the slots are shared state behind the pointers, guarded by
// their atomic states.
void DirectInterpolantCache::publish(std::size_t i, const DirectInterpolant* value) const {
    State expected = State::unknown;
    if (!m_states[i].compare_exchange_strong(expected, State::claimed, std::memory_order_relaxed))
        return;
    if (value) m_values[i] = *value;
    m_states[i].store(value ? State::ready : State::polished, std::memory_order_release);
}

} // namespace mp::detail
