// The exact method's direct interpolant of u(s) on a knot interval, and the cache that holds it.
//
// On a knot interval where it is accurate to rounding, a lookup evaluates one polynomial in the
// fraction of the interval's distance instead of the quadrature polish (docs/arc-length.md,
// "The direct interpolant"). Building one costs about 0.7 us, some fifteen lookups and more than
// the table's whole build budget per segment, so intervals get theirs on their first lookup,
// from any thread; the answer is bitwise the same whether the interpolant was cached,
// being built by another thread, or built for this one lookup.
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace mp::detail {

// The Taylor order K of u(s) at each end of an interval; the interpolant has degree 2K + 1.
inline constexpr int direct_order = 11;

// u(s_k + t) = u_k + sum_{j=1..K} a[j] t^j at a knot (a[0] unused): from du/ds = 1 / f(u),
// f = |P'(u)| with P'(u) = (da u + db) u + dc, by power-series arithmetic (about 250 flops).
// Not finite where the speed vanishes.
using UTaylor = std::array<double, direct_order + 1>;
UTaylor u_taylor(glm::dvec2 da, glm::dvec2 db, glm::dvec2 dc, double u);

// The two-point Hermite interpolant of u(s) matching both knots' Taylor series to order K, in
// sigma in [0, 1] (the fraction of the interval's distance), normalized so that
// u = u_k + width * P(sigma), and written as
//   P(sigma) = sigma + sigma (1 - sigma) R(sigma),
//   R(sigma) = (1 - sigma)^K sum_j left[j] sigma^j + sigma^K sum_j right[j] (sigma - 1)^j,
// j = 0 .. K - 1: the correction sigma (1 - sigma) R is small, so P is good to about one
// rounding (the plain monomial form cancels).
struct DirectInterpolant {
    // Deliberately left uninitialized: the cache allocates one per knot without touching the
    // memory, and values are read only after they were written.
    DirectInterpolant() {}
    double left[direct_order];
    double right[direct_order];
};

// The interpolant of an interval of `width` in u and `ds` in distance from the Taylor data at its
// ends, if it is exact to rounding there: the orders K and K - 1 must agree to 2^-50 of the width
// at the middle, where both errors peak (the next order gains a factor of 20 or more on intervals
// whose speed has no zero or singularity within the rho = 12 ellipse, so order K is then below
// 2^-54). False (and `out` unspecified) otherwise.
bool make_direct_interpolant(const UTaylor& at_lo, const UTaylor& at_hi, double width, double ds,
                             DirectInterpolant& out);

// sum_{j<11} c[j] x^j by Estrin's scheme (pairs, then pairs of pairs): 4 dependent steps instead
// of Horner's 10. Written out: GCC kept the generic loop's levels on the stack.
inline double estrin11(const double* c, double x) {
    const double x2 = x * x;
    const double x4 = x2 * x2;
    const double x8 = x4 * x4;
    const double p01 = c[0] + c[1] * x, p23 = c[2] + c[3] * x, p45 = c[4] + c[5] * x;
    const double p67 = c[6] + c[7] * x, p89 = c[8] + c[9] * x;
    const double q03 = p01 + p23 * x2, q47 = p45 + p67 * x2, q8a = p89 + c[10] * x2;
    return (q03 + q47 * x4) + q8a * x8;
}

// P(sigma): both sums of R by Estrin's scheme and the K-th powers by squaring, the chains side
// by side.
inline double direct_value(const DirectInterpolant& p, double sigma) {
    const double w = 1.0 - sigma;
    const double w2 = w * w, w4 = w2 * w2, w8 = w4 * w4;
    const double s2 = sigma * sigma, s4 = s2 * s2, s8 = s4 * s4;
    static_assert(direct_order == 11, "the powers and sums below are of order 11");
    const double w11 = (w8 * w2) * w;
    const double s11 = (s8 * s2) * sigma;
    const double r = w11 * estrin11(p.left, sigma) + s11 * estrin11(p.right, sigma - 1.0);
    return sigma + (sigma * w) * r;
}

// One slot per knot of the exact method (the interval the knot starts), filled on first use.
// Thread-safe for lookups (const), which may run concurrently on `sample`'s workers: a slot is
// claimed by one thread, written, then published with a release store; a reader that finds it
// unpublished builds its own copy (the same bits) and uses that. Non-const operations (resize,
// forget) need the table to themselves, as every non-const member does. A copy starts empty.
class DirectInterpolantCache {
public:
    enum class State : std::uint8_t {
        unknown,  // not built yet
        claimed,  // a thread is writing it
        ready,    // value() is the interval's interpolant
        polished, // the interval has no direct interpolant: lookups polish
    };

    DirectInterpolantCache() = default;
    DirectInterpolantCache(const DirectInterpolantCache& other) { reset(other.m_size); }
    DirectInterpolantCache& operator=(const DirectInterpolantCache& other) {
        if (this != &other) reset(other.m_size);
        return *this;
    }
    DirectInterpolantCache(DirectInterpolantCache&&) noexcept = default;
    DirectInterpolantCache& operator=(DirectInterpolantCache&&) noexcept = default;

    std::size_t size() const { return m_size; }
    // `size` slots, all unknown.
    void reset(std::size_t size);
    // Grows to `size` slots keeping the published ones; the new ones are unknown.
    void grow(std::size_t size);
    // Marks slots first .. first + count - 1 unknown (their knots were rebuilt).
    void forget(std::size_t first, std::size_t count);
    // Slots from_first .. + count of `from` into to_first .. + count (when knots move).
    void copy_slots(const DirectInterpolantCache& from, std::size_t from_first,
                    std::size_t to_first, std::size_t count);

    State state(std::size_t i) const { return m_states[i].load(std::memory_order_acquire); }
    const DirectInterpolant& value(std::size_t i) const { return m_values[i]; }
    // Publishes slot i's outcome (`value` null: no interpolant) unless another thread claimed it.
    void publish(std::size_t i, const DirectInterpolant* value) const;

private:
    std::size_t m_size = 0;
    std::size_t m_capacity = 0;
    std::unique_ptr<std::atomic<State>[]> m_states;
    std::unique_ptr<DirectInterpolant[]> m_values;
};

} // namespace mp::detail
