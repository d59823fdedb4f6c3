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

// Precondition: 0 <= x <= pi/4 (a little beyond only loses accuracy gradually).
inline SinCos quarter_sincos(double x) {
    const double x2 = x * x;
    // Horner in x^2 with the Taylor coefficients (-1)^k / (2k+1)! and (-1)^k / (2k)!.
    const double s =
        x * (1.0 +
             x2 * (-1.0 / 6 +
                   x2 * (1.0 / 120 +
                         x2 * (-1.0 / 5040 +
                               x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800 +
                                                          x2 * (1.0 / 6227020800 +
                                                                x2 * (-1.0 / 1307674368000))))))));
    const double c =
        1.0 +
        x2 * (-1.0 / 2 +
              x2 * (1.0 / 24 +
                    x2 * (-1.0 / 720 +
                          x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800 +
                                                    x2 * (1.0 / 479001600 +
                                                          x2 * (-1.0 / 87178291200 +
                                                                x2 * (1.0 / 20922789888000))))))));
    return {s, c};
}

} // namespace mp::detail
