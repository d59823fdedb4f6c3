#include "command_args.hpp"

#include "cli.hpp"
#include "core/format_number.hpp"
#include "core/scene.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

namespace mp::cli {

bool ParsedArgs::has(std::string_view name) const {
    return value(name).has_value();
}

std::optional<std::string_view> ParsedArgs::value(std::string_view name) const {
    for (const auto& [n, v] : options)
        if (n == name) return v;
    return std::nullopt;
}

namespace {

std::string option_list(std::span<const OptionSpec> options) {
    std::string out;
    for (const OptionSpec& o : options) {
        if (!out.empty()) out += ", ";
        out += o.name;
    }
    return out;
}

Error usage(std::string_view field, std::string message) {
    return Error{"", std::string(field), std::move(message)};
}

// "'<text>' <what> (expected <lo> to <hi>)". Built with appends: GCC 12 warns (-Wrestrict, a
// known false positive) on chains of operator+ that start from a one-character literal.
std::string bad_value(std::string_view text, bool quoted, std::string_view what,
                      const std::string& lo, const std::string& hi) {
    std::string out;
    if (quoted) out += '\'';
    out += text;
    if (quoted) out += '\'';
    out += ' ';
    out += what;
    out += " (expected ";
    out += lo;
    out += " to ";
    out += hi;
    out += ')';
    return out;
}

} // namespace

Expected<ParsedArgs> parse_args(std::span<const std::string_view> args,
                                std::span<const OptionSpec> options) {
    ParsedArgs out;
    bool options_ended = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (options_ended || arg.size() < 2 || arg[0] != '-') {
            out.positional.push_back(arg);
            continue;
        }
        if (arg == "--") {
            options_ended = true;
            continue;
        }
        const std::size_t equals = arg.find('=');
        const std::string_view name = arg.substr(0, equals);
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& o : options)
            if (o.name == name) spec = &o;
        if (!spec)
            return usage(name, "unknown option (expected " +
                                   (options.empty() ? std::string("none") : option_list(options)) +
                                   ")");
        if (out.has(name)) return usage(name, "given more than once");
        std::string_view value;
        if (equals != std::string_view::npos) {
            if (!spec->takes_value) return usage(name, "takes no value");
            value = arg.substr(equals + 1);
        } else if (spec->takes_value) {
            if (i + 1 >= args.size()) return usage(name, "needs a value");
            value = args[++i];
        }
        if (spec->takes_value && value.empty()) return usage(name, "needs a value");
        out.options.emplace_back(name, value);
    }
    return out;
}

Expected<long long> parse_integer(std::string_view option, std::string_view text, long long lo,
                                  long long hi) {
    const std::string low = std::to_string(lo), high = std::to_string(hi);
    long long value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && ptr == end && !text.empty() && (value < lo || value > hi)))
        return usage(option, bad_value(text, false, "is out of range", low, high));
    if (ec != std::errc() || ptr != end || text.empty())
        return usage(option, bad_value(text, true, "is not a whole number", low, high));
    return value;
}

Expected<double> parse_real(std::string_view option, std::string_view text, double lo, double hi) {
    const std::string low = format_number(lo), high = format_number(hi);
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && ptr == end && !text.empty() &&
         (!std::isfinite(value) || value < lo || value > hi)))
        return usage(option, bad_value(text, false, "is out of range", low, high));
    if (ec != std::errc() || ptr != end || text.empty())
        return usage(option, bad_value(text, true, "is not a number", low, high));
    return value;
}

Expected<PixelSize> parse_size(std::string_view option, std::string_view text, int max) {
    const std::size_t x = text.find_first_of("xX");
    long long w = 0, h = 0;
    auto whole = [](std::string_view part, long long& out) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
        return ec == std::errc() && end == part.data() + part.size() && !part.empty();
    };
    if (x == std::string_view::npos || !whole(text.substr(0, x), w) ||
        !whole(text.substr(x + 1), h))
        return usage(option, "expected WIDTHxHEIGHT in pixels (e.g. 800x600), got '" +
                                 std::string(text) + "'");
    if (w < 1 || h < 1 || w > max || h > max)
        return usage(option, "width and height must be between 1 and " + std::to_string(max) +
                                 " pixels, got " + std::to_string(w) + "x" + std::to_string(h));
    return PixelSize{static_cast<int>(w), static_cast<int>(h)};
}

int usage_error(std::ostream& err, std::string_view command, const Error& error,
                std::string_view usage_text) {
    // The synopsis only; the full text is one --help away.
    const std::string_view synopsis = usage_text.substr(0, usage_text.find('\n'));
    err << "motionpath " << command << ": " << error.describe() << "\n"
        << synopsis << "\n(motionpath " << command << " --help explains the options)\n";
    return exit_bad_input;
}

Expected<std::string_view> scene_argument(const ParsedArgs& args) {
    if (args.positional.empty()) return usage("", "missing the SCENE file");
    if (args.positional.size() > 1) {
        std::string message = "too many arguments: '";
        message += args.positional[1];
        message += "'";
        return usage("", std::move(message));
    }
    return args.positional[0];
}

ArcLengthOptions ArcLengthOverrides::applied_to(ArcLengthOptions options) const {
    if (method) options.method = *method;
    if (resolution) options.resolution = *resolution;
    return options;
}

Expected<ArcLengthOverrides> parse_arc_length_overrides(const ParsedArgs& args) {
    ArcLengthOverrides overrides;
    if (const auto text = args.value("--method")) {
        overrides.method = arc_length_method_from_string(*text);
        if (!overrides.method) {
            std::string message = "unknown method '";
            message += *text;
            message += "' (expected exact or table)";
            return usage("--method", std::move(message));
        }
    }
    if (const auto text = args.value("--resolution")) {
        const Expected<double> r =
            parse_real("--resolution", *text, min_resolution, max_resolution);
        if (!r) return r.error();
        overrides.resolution = *r;
    }
    return overrides;
}

} // namespace mp::cli
