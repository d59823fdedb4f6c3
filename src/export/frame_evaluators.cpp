// Readers of the per-frame formats: After Effects keyframe data (tab-separated rows after the
// "Frame\tX pixels\tY pixels" header of the Position block) and the CSV.
#include "format_evaluators.hpp"

#include <charconv>
#include <optional>
#include <string>

namespace mp::exporting {

namespace {

std::vector<std::string_view> split(std::string_view line, char sep) {
    std::vector<std::string_view> out;
    std::size_t at = 0;
    for (;;) {
        const std::size_t end = line.find(sep, at);
        out.push_back(line.substr(at, end == std::string_view::npos ? end : end - at));
        if (end == std::string_view::npos) break;
        at = end + 1;
    }
    return out;
}

std::optional<double> number(std::string_view s) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return {};
    return v;
}

std::vector<std::string_view> lines(std::string_view text) {
    std::vector<std::string_view> out = split(text, '\n');
    for (auto& l : out)
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return out;
}

} // namespace

Expected<Positions> evaluate_ae_keys(std::string_view text) {
    const auto all = lines(text);
    if (all.empty() || all[0] != "Adobe After Effects 8.0 Keyframe Data")
        return Error{"", "line 1", "ae-keys: expected \"Adobe After Effects 8.0 Keyframe Data\""};
    Positions out;
    bool in_position = false, header = false;
    for (std::size_t i = 1; i < all.size(); ++i) {
        const std::string_view l = all[i];
        if (l == "Transform\tPosition") {
            in_position = true;
            continue;
        }
        if (!in_position) continue;
        if (l.empty() || l == "End of Keyframe Data") {
            if (header && !out.empty()) break;
            continue;
        }
        const auto cells = split(l, '\t');
        if (cells.size() >= 4 && cells[1] == "Frame") {
            header = true;
            continue;
        }
        const auto x = cells.size() >= 4 ? number(cells[2]) : std::nullopt;
        const auto y = cells.size() >= 4 ? number(cells[3]) : std::nullopt;
        const auto f = cells.size() >= 4 ? number(cells[1]) : std::nullopt;
        if (!x || !y || !f || *f != static_cast<double>(out.size()))
            return Error{"", "line " + std::to_string(i + 1),
                         "ae-keys: expected a row \"\\tFRAME\\tX\\tY\\tZ\" for frame " +
                             std::to_string(out.size())};
        out.push_back({*x, *y});
    }
    if (out.empty()) return Error{"", "Transform\tPosition", "ae-keys: no position keys"};
    return out;
}

Expected<Positions> evaluate_frame_csv(std::string_view text) {
    const auto all = lines(text);
    if (all.empty() || all[0] != "frame,seconds,x,y")
        return Error{"", "line 1", "csv: expected the header frame,seconds,x,y"};
    Positions out;
    for (std::size_t i = 1; i < all.size(); ++i) {
        if (all[i].empty()) continue;
        const auto cells = split(all[i], ',');
        const auto x = cells.size() == 4 ? number(cells[2]) : std::nullopt;
        const auto y = cells.size() == 4 ? number(cells[3]) : std::nullopt;
        if (!x || !y)
            return Error{"", "line " + std::to_string(i + 1), "csv: expected frame,seconds,x,y"};
        out.push_back({*x, *y});
    }
    return out;
}

} // namespace mp::exporting
