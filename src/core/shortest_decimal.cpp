#include "shortest_decimal.hpp"

#include <array>
#include <bit>
#include <cassert>
#include <cmath>

// The method, for x = c * 2^q (c < 2^53 an integer):
//   x reads back from every decimal in its rounding interval R = [x - 2^q / 2, x + 2^q / 2] (only
//   2^q / 4 below x when c = 2^52 and the binade below has half the spacing); the bounds belong to
//   R when c is even (ties to even on reading).
//   Take k = floor(log10(width of R)). Then R is at least 10^k wide, so it holds a multiple of
//   10^k, and it is narrower than 10^(k+1), so it holds at most one multiple of 10^(k+1).
//   If it holds one, that one has the fewest digits (after dropping its trailing zeros). Else the
//   answer is s * 10^k or (s + 1) * 10^k with s = floor(x / 10^k): whichever lies in R, and when
//   both do, the closer to x (the even one on a tie).
// Everything is compared in units of 10^k / 4, on the integers V(cp) = cp * 2^q * 10^-k for
// cp = 4c - 2 (or 4c - 1), 4c and 4c + 2: the lower bound, x and the upper bound times four. Each
// V is rounded to odd (its floor, with the last bit set when it is not an integer), which orders
// exactly like V against the even numbers it is compared with (4s, 4(s + 1), 2(2s + 1)).
// V is computed as floor(g * (cp << h) / 2^128) with g a 128-bit upper approximation of
// 10^-k * 2^(something), so that g * 2^(h - 128) = 10^-k * 2^q * (1 + e), 0 < e <= 2^-127.

namespace mp {

namespace {

__extension__ using u128 = unsigned __int128;

// ---- floor of logarithms, as integer products -----------------------------------------------
// Each is checked below, for every exponent it is used with, against exact big-integer powers.

// floor(q * log10(2)): 78913 = floor(log10(2) * 2^18).
constexpr int floor_log10_pow2(int q) {
    return (q * 78913) >> 18;
}

// floor(log10(3/4 * 2^q)): 1262611 = floor(log10(2) * 2^22), 524031 ~ -log10(3/4) * 2^22.
constexpr int floor_log10_three_quarters_pow2(int q) {
    return (q * 1262611 - 524031) >> 22;
}

// floor(e * log2(10)): 1741647 = floor(log2(10) * 2^19).
constexpr int floor_log2_pow10(int e) {
    return (e * 1741647) >> 19;
}

// The exponents of a double: q from -1074 (subnormals and the first binade) to 971, so k from
// floor_log10_three_quarters_pow2(-1073) = -324 to floor_log10_pow2(971) = 292.
constexpr int q_min = -1074;
constexpr int q_max = 971;
constexpr int k_min = -324;
constexpr int k_max = 292;

// ---- exact big integers, only at compile time -----------------------------------------------

// Little-endian 32-bit limbs, the first `size` of them in use (the rest zero); 1152 bits hold
// 10^325 and 2^1120.
struct BigInt {
    std::array<std::uint32_t, 36> limb{};
    std::size_t size = 0;
};

constexpr void multiply(BigInt& a, std::uint32_t m) {
    std::uint64_t carry = 0;
    for (std::size_t i = 0; i < a.size; ++i) {
        const std::uint64_t p = std::uint64_t{a.limb[i]} * m + carry;
        a.limb[i] = static_cast<std::uint32_t>(p);
        carry = p >> 32;
    }
    if (carry != 0) a.limb[a.size++] = static_cast<std::uint32_t>(carry);
}

constexpr void divide(BigInt& a, std::uint32_t d) { // a = floor(a / d)
    std::uint64_t rest = 0;
    for (std::size_t i = a.size; i-- > 0;) {
        const std::uint64_t n = (rest << 32) | a.limb[i];
        a.limb[i] = static_cast<std::uint32_t>(n / d);
        rest = n % d;
    }
    while (a.size > 0 && a.limb[a.size - 1] == 0)
        --a.size;
}

constexpr int bit_length(const BigInt& a) {
    return a.size == 0 ? 0
                       : static_cast<int>(32 * (a.size - 1)) + std::bit_width(a.limb[a.size - 1]);
}

constexpr bool bit(const BigInt& a, int i) {
    return i >= 0 && ((a.limb[static_cast<std::size_t>(i / 32)] >> (i % 32)) & 1u) != 0;
}

constexpr std::uint32_t limb_at(const BigInt& a, int i) {
    return i >= 0 && i < static_cast<int>(a.limb.size()) ? a.limb[static_cast<std::size_t>(i)] : 0;
}

// floor(a / 2^from) when from >= 0, a * 2^-from when from < 0; the result must fit 128 bits.
// Whole limbs at a time, so that the table stays well within compilers' constexpr step limits.
constexpr u128 bits_from(const BigInt& a, int from) {
    if (from < 0) {
        u128 r = 0;
        for (int j = 3; j >= 0; --j)
            r = (r << 32) | limb_at(a, j);
        return r << -from;
    }
    const int word = from / 32;
    const int offset = from % 32;
    u128 r = 0;
    for (int j = 3; j >= 0; --j)
        r = (r << 32) | limb_at(a, word + j);
    r >>= offset;
    if (offset > 0) r |= u128{limb_at(a, word + 4)} << (128 - offset);
    return r;
}

// ---- the table: g(k) = floor(10^-k * 2^r) + 1 in (2^127, 2^128), k in [k_min, k_max] ---------
// r is the one that puts the top bit at 127. Rounding up makes g * (cp << h) an upper bound of the
// exact product, too large by at most cp << h < 2^60 in units of its 128 fraction bits, so an
// integer V has nothing in the upper 64 of them. That a V which is not an integer is never that
// close to an integer, from above or below, is what Giulietti's paper proves for every exponent of
// a double (by continued fractions) with a 126-bit g; ours has two more bits, so a quarter of the
// error. So the floor is V's, and "the upper 64 fraction bits are not all zero" says exactly "V is
// not an integer". (This step rests on the paper; the tests check it on millions of values.)

struct Pow10 {
    std::uint64_t hi = 0;
    std::uint64_t lo = 0;
};

constexpr int powers = 326; // 10^0 .. 10^325, for the checks below

struct Tables {
    std::array<Pow10, k_max - k_min + 1> g{};
    std::array<int, powers> bits10{};    // bit_length(10^j)
    std::array<bool, powers> second10{}; // the bit below the top one of 10^j
    std::array<int, powers> bits3x10{};  // bit_length(3 * 10^j)
    bool fits = true;                    // no g reached 2^128
};

constexpr Pow10 split(u128 v) {
    return {static_cast<std::uint64_t>(v >> 64), static_cast<std::uint64_t>(v)};
}

constexpr Tables make_tables() {
    Tables t;
    // 10^j exactly: g(-j) is its top 128 bits (exact when 10^j < 2^128), plus one.
    BigInt p;
    p.limb[0] = 1;
    p.size = 1;
    for (int j = 0; j < powers; ++j) {
        const int length = bit_length(p);
        t.bits10[static_cast<std::size_t>(j)] = length;
        t.second10[static_cast<std::size_t>(j)] = bit(p, length - 2);
        BigInt p3 = p;
        multiply(p3, 3);
        t.bits3x10[static_cast<std::size_t>(j)] = bit_length(p3);
        if (-j >= k_min) {
            const u128 top = bits_from(p, length - 128);
            t.fits = t.fits && top != ~u128{0};
            t.g[static_cast<std::size_t>(-j - k_min)] = split(top + 1);
        }
        multiply(p, 10);
    }
    // 10^-j for j >= 1: floor(2^1120 / 10^j) by repeated division by ten (floor(floor(a / b) / c)
    // = floor(a / (b c))); its bits from 1120 - (127 + bit_length(10^j)) up are floor(10^-j * 2^r)
    // with r = 127 + bit_length(10^j) <= 1098, which puts the top bit at 127.
    BigInt x;
    x.limb[35] = 1; // 2^1120
    x.size = 36;
    for (int j = 1; j <= k_max; ++j) {
        divide(x, 10);
        const int r = 127 + t.bits10[static_cast<std::size_t>(j)];
        const u128 top = bits_from(x, 1120 - r);
        t.fits = t.fits && top != ~u128{0};
        t.g[static_cast<std::size_t>(j - k_min)] = split(top + 1);
    }
    return t;
}

constexpr Tables tables = make_tables();
static_assert(tables.fits);

// ---- the logarithm formulas, checked exactly -------------------------------------------------

// 10^j <= 2^q, from the bit lengths of the powers of ten (10^j, j >= 1, is never a power of two).
constexpr bool pow10_at_most_pow2(int j, int q) {
    if (j >= 0 && q >= 0) return j == 0 || tables.bits10[static_cast<std::size_t>(j)] <= q;
    if (j >= 0) return false;
    if (q >= 0) return true;
    return -q <= tables.bits10[static_cast<std::size_t>(-j)] - 1; // 2^-q <= 10^-j
}

// 10^j <= 3 * 2^m (never equal).
constexpr bool pow10_at_most_3pow2(int j, int m) {
    if (j >= 0 && m >= 0) {
        const int length = tables.bits10[static_cast<std::size_t>(j)];
        if (length <= m + 1) return true;
        if (length >= m + 3) return false;
        return !tables.second10[static_cast<std::size_t>(j)]; // below 3 * 2^m = 0b11 << m
    }
    if (j >= 0) return j == 0 && -m <= 1; // 10^j * 2^-m <= 3
    if (m >= 0) return true;
    return -m <= tables.bits3x10[static_cast<std::size_t>(-j)] - 1; // 2^-m <= 3 * 10^-j
}

constexpr bool logarithms_hold() {
    for (int q = q_min; q <= q_max; ++q) {
        const int k = floor_log10_pow2(q);
        if (!pow10_at_most_pow2(k, q) || pow10_at_most_pow2(k + 1, q)) return false;
        if (k < k_min || k > k_max) return false;
        const int h = q + floor_log2_pow10(-k) + 1;
        if (h < 1 || h > 4) return false;
    }
    for (int q = q_min + 1; q <= q_max; ++q) { // 3/4 * 2^q = 3 * 2^(q - 2)
        const int k = floor_log10_three_quarters_pow2(q);
        if (!pow10_at_most_3pow2(k, q - 2) || pow10_at_most_3pow2(k + 1, q - 2)) return false;
        if (k < k_min || k > k_max) return false;
        const int h = q + floor_log2_pow10(-k) + 1;
        if (h < 1 || h > 4) return false;
    }
    for (int e = -k_max; e <= -k_min; ++e) {
        const int exact = e >= 0 ? tables.bits10[static_cast<std::size_t>(e)] - 1
                                 : -tables.bits10[static_cast<std::size_t>(-e)];
        if (floor_log2_pow10(e) != exact) return false;
    }
    return true;
}

static_assert(logarithms_hold());

// ---- the products --------------------------------------------------------------------------

// V = cp * 2^q * 10^-k rounded to odd, from g(k) and cp << h (below 2^60): see the table's note.
inline std::uint64_t round_to_odd(const Pow10& g, std::uint64_t cp) {
    const u128 low = u128{g.lo} * cp;
    const u128 high = u128{g.hi} * cp + (low >> 64);
    const auto integer = static_cast<std::uint64_t>(high >> 64);
    const auto fraction = static_cast<std::uint64_t>(high);
    return integer | (fraction != 0 ? 1u : 0u);
}

// A multiple of ten (the one of 10^(k+1) in R) without its trailing zeros.
ShortestDecimal without_trailing_zeros(std::uint64_t significand, int exponent) {
    significand /= 10;
    exponent += 1;
    while (significand % 100 == 0) {
        significand /= 100;
        exponent += 2;
    }
    if (significand % 10 == 0) {
        significand /= 10;
        exponent += 1;
    }
    return {significand, exponent};
}

} // namespace

ShortestDecimal shortest_decimal(double x) {
    assert(std::isfinite(x) && x > 0.0 && "shortest_decimal: x must be finite and positive");
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
    const auto biased = static_cast<int>(bits >> 52);
    const std::uint64_t c = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
    const int q = biased == 0 ? q_min : biased - 1075;

    // The binade below has half the spacing: R reaches only a quarter ulp down.
    const bool lower_closer = fraction == 0 && biased > 1;
    const int k = lower_closer ? floor_log10_three_quarters_pow2(q) : floor_log10_pow2(q);
    const int h = q + floor_log2_pow10(-k) + 1;
    const Pow10& g = tables.g[static_cast<std::size_t>(k - k_min)];

    const std::uint64_t cb = c << 2;
    const std::uint64_t vb = round_to_odd(g, cb << h);
    const std::uint64_t vl = round_to_odd(g, (cb - (lower_closer ? 1 : 2)) << h);
    const std::uint64_t vr = round_to_odd(g, (cb + 2) << h);
    // An odd c leaves R's bounds to its neighbours: then a candidate must be strictly inside.
    const std::uint64_t open = c & 1;

    const std::uint64_t s = vb >> 2; // floor(x / 10^k)
    // The one multiple of 10^(k+1) R may hold: the one at or below x, or the one above.
    const std::uint64_t s10 = s / 10 * 10;
    const std::uint64_t t10 = s10 + 10;
    const bool s10_in = vl + open <= s10 << 2;
    const bool t10_in = (t10 << 2) + open <= vr;
    if (s10_in != t10_in) return without_trailing_zeros(s10_in ? s10 : t10, k);

    // From here the answer ends in a nonzero digit: were it s = s10 or t = t10, in R, the test
    // above would have returned it.
    const std::uint64_t t = s + 1;
    const bool s_in = vl + open <= s << 2;
    const bool t_in = (t << 2) + open <= vr;
    if (s_in != t_in) return {s_in ? s : t, k};
    // Both: the closer to x, whose V is compared with the midpoint 4s + 2 = 2(s + t).
    const std::uint64_t mid = 2 * (s + t);
    const bool take_s = vb < mid || (vb == mid && (s & 1) == 0);
    return {take_s ? s : t, k};
}

} // namespace mp
