// sin and cos on [0, pi/4] for the timing functions, which only ever need that quarter (they use
// half angles and mirror the second half of each ease). glibc's general sin/cos reduce the
// argument first and take about 15 ns for the pair; these truncated Taylor series take a few,
// which is what brings every profile above the 50 million evaluations per second of issue 2.
// Accuracy on [0, pi/4]: the first omitted terms are below 5e-17 (sin, x^17/17!) and 3e-18
// (cos, x^18/18!), so the results are within about one ulp of the true values
// (tests/core/timing_*_test.cpp compare against std::sin and std::cos).
#pragma once

namespace mp::detail {

struct SinCos {
    double sin;
    double cos;
};

// sin x = x + x z P(z), z = x^2, P with the Taylor coefficients (-1)^k / (2k+1)!, k >= 1,
// evaluated by Estrin's scheme (pairs, then the powers z^2 and z^4) rather than Horner's: in the
// keyed timing the angle is known only after the span lookup and this is the longest chain of
// dependent operations left, which Estrin halves (about 7 operations deep instead of 15).
// Rounding stays at the ulp level because the tail P is multiplied by x z before the final sum,
// which alone rounds at full weight. Precondition: 0 <= x <= pi/4 (a little beyond only loses
// accuracy gradually).
inline double quarter_sin(double x) {
    const double z = x * x;
    const double z2 = z * z;
    const double z4 = z2 * z2;
    const double p =
        (-1.0 / 6 + z * (1.0 / 120)) + z2 * (-1.0 / 5040 + z * (1.0 / 362880)) +
        z4 * ((-1.0 / 39916800 + z * (1.0 / 6227020800)) + z2 * (-1.0 / 1307674368000));
    return x + (x * z) * p;
}

// sin x as quarter_sin, cos x = 1 + z Q(z) the same way, Q with (-1)^k / (2k)!, k >= 1.
inline SinCos quarter_sincos(double x) {
    const double z = x * x;
    const double z2 = z * z;
    const double z4 = z2 * z2;
    const double q = (-1.0 / 2 + z * (1.0 / 24)) + z2 * (-1.0 / 720 + z * (1.0 / 40320)) +
                     z4 * ((-1.0 / 3628800 + z * (1.0 / 479001600)) +
                           z2 * (-1.0 / 87178291200 + z * (1.0 / 20922789888000)));
    return {quarter_sin(x), 1.0 + z * q};
}

} // namespace mp::detail
