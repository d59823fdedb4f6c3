#include "curve.hpp"

#include <cassert>

namespace mp {

// Composite cubic Hermite: segment i from P_i to P_{i+1} with tangents T_i, T_{i+1} as dP/du
// (matrix M_H, section 1). Segment i leaves P_i with its out tangent and arrives at P_{i+1} with
// that point's in tangent; without separate in tangents (CurveSpec::tangents_in) consecutive
// segments share the tangent, so every joint is C1.
CubicSegment hermite_segment(const CurveSpec& spec, int i) {
    assert(spec.tangents.size() == spec.points.size() && "hermite needs one tangent per point");
    assert(i >= 0 && i + 1 < static_cast<int>(spec.points.size()) && "segment index in range");
    const auto k = static_cast<std::size_t>(i);
    // Release builds: a missing tangent reads as zero rather than out of bounds.
    return hermite_segment(spec.points[k], spec.points[k + 1], hermite_out_tangent(spec, i),
                           hermite_in_tangent(spec, i + 1));
}

} // namespace mp
