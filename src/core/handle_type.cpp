#include "handle_type.hpp"

namespace mp {

std::string_view to_string(HandleType type) {
    switch (type) {
    case HandleType::free:
        return "free";
    case HandleType::aligned:
        return "aligned";
    case HandleType::mirrored:
        return "mirrored";
    case HandleType::automatic:
        return "auto";
    case HandleType::vector:
        return "vector";
    }
    return "unknown";
}

std::optional<HandleType> handle_type_from_string(std::string_view name) {
    for (HandleType type : all_handle_types)
        if (name == to_string(type)) return type;
    return std::nullopt;
}

const char* handle_type_label(HandleType type) {
    switch (type) {
    case HandleType::free:
        return "Free";
    case HandleType::aligned:
        return "Aligned";
    case HandleType::mirrored:
        return "Mirrored";
    case HandleType::automatic:
        return "Auto";
    case HandleType::vector:
        return "Vector";
    }
    return "";
}

} // namespace mp
