#include "joint_readout.hpp"

namespace mp {

int joint_point(const CurveSpec& spec, int joint) {
    return spec.kind == CurveKind::bezier ? 3 * (joint + 1) : joint + 1;
}

std::string speed_jump_readout(const CurveSpec& spec, std::span<const Continuity> joints,
                               int listed) {
    std::string text;
    int shown = 0, more = 0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Continuity c = joints[j];
        if (c != Continuity::C0 && c != Continuity::G1) continue;
        if (shown == listed) {
            ++more;
            continue;
        }
        text += shown == 0 ? "Speed jumps at " : ", ";
        text += (spec.kind == CurveKind::bezier ? "anchor " : "point ") +
                std::to_string(joint_point(spec, static_cast<int>(j))) + " (" +
                std::string(to_string(c)) + ")";
        ++shown;
    }
    if (more > 0) text += " and " + std::to_string(more) + " more";
    return text;
}

} // namespace mp
