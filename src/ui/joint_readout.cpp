#include "joint_readout.hpp"

namespace mp {

int joint_point(const CurveSpec& spec, int joint) {
    return spec.kind == CurveKind::bezier ? 3 * (joint + 1) : joint + 1;
}

std::string speed_jump_readout(const CurveSpec& spec, std::span<const Continuity> joints,
                               int listed) {
    // Two lists, corners first: at a C0 joint the ball's direction (its velocity) turns at once;
    // at a G1 joint only dP/du jumps, which the exact arc-length motion re-times away (a table's
    // lookup, or anything moving by u, shows it as a speed jump).
    std::string text;
    int shown = 0, more = 0;
    for (const Continuity wanted : {Continuity::C0, Continuity::G1}) {
        bool first = true;
        for (std::size_t j = 0; j < joints.size(); ++j) {
            if (joints[j] != wanted) continue;
            if (shown == listed) {
                ++more;
                continue;
            }
            if (first) {
                if (!text.empty()) text += "; ";
                text += wanted == Continuity::C0 ? "Corners (C0) at " : "Only G1 at ";
            } else {
                text += ", ";
            }
            text += (spec.kind == CurveKind::bezier ? "anchor " : "point ") +
                    std::to_string(joint_point(spec, static_cast<int>(j)));
            first = false;
            ++shown;
        }
    }
    if (more > 0) text += " and " + std::to_string(more) + " more";
    return text;
}

} // namespace mp
