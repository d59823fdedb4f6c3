#include "grid_spacing.hpp"

#include <cmath>
#include <initializer_list>

namespace mp {

GridSpacing grid_spacing(double pixels_per_unit, double min_step_px) {
    if (!(pixels_per_unit > 0.0) || !(min_step_px > 0.0) || !std::isfinite(pixels_per_unit) ||
        !std::isfinite(min_step_px))
        return {};
    const double wanted = min_step_px / pixels_per_unit; // smallest step in scene units
    const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
    // log10 rounding can leave `decade` a hair above or below the true power of ten; the
    // relative slack makes 1, 2, 5 x decade still count as >= wanted when equal up to rounding.
    constexpr double slack = 1e-9;
    for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
        const double step = mantissa * decade;
        if (step >= wanted * (1.0 - slack))
            return {step, mantissa == 5.0 ? 2.0 * step : 5.0 * step};
    }
    return {10.0 * decade, 50.0 * decade};
}

} // namespace mp
