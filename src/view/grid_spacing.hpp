// The canvas grid's steps for a zoom, shared by the renderer (which draws the grid) and the editor
// (which snaps placed points to it). GL-free.
#pragma once

namespace mp {

// Grid steps in scene units for a zoom: `minor` is the smallest of 1, 2, 5 x 10^k with
// minor * pixels_per_unit >= min_step_px; `major` is 5 minor, or 2 minor when minor's mantissa is
// 5, so majors always fall on 5 x 10^k or 10^k. Non-positive or non-finite arguments give the
// defaults {1, 5}.
struct GridSpacing {
    double minor = 1.0;
    double major = 5.0;
};
GridSpacing grid_spacing(double pixels_per_unit, double min_step_px = 24.0);

} // namespace mp
