// A small argument parser shared by the headless commands (sample, info, render).
//
//   static constexpr OptionSpec options[] = {{"--steps"}, {"--method"}, {"--help", false}};
//   Expected<ParsedArgs> args = parse_args(argv_without_command, options);
//   if (!args) return usage_error(err, "sample", args.error(), sample_usage);
//   Expected<long long> steps = parse_integer("--steps", args->value("--steps").value_or("100"),
//                                             1, 10'000'000);
//
// Options are "--name value" or "--name=value"; flags (takes_value = false) stand alone. Anything
// else is positional; "--" ends the options. Unknown options, a missing value, a value given to a
// flag and a repeated option are errors whose field is the option ("--steps: needs a value").
#pragma once

#include "core/arc_length.hpp"
#include "core/expected.hpp"

#include <iosfwd>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace mp::cli {

struct OptionSpec {
    std::string_view name;   // with the dashes: "--steps"
    bool takes_value = true; // false: a flag such as "--help"
};

struct ParsedArgs {
    std::vector<std::string_view> positional;
    // In command-line order; flags have an empty value. Each name appears at most once.
    std::vector<std::pair<std::string_view, std::string_view>> options;

    bool has(std::string_view name) const;
    std::optional<std::string_view> value(std::string_view name) const;
};

Expected<ParsedArgs> parse_args(std::span<const std::string_view> args,
                                std::span<const OptionSpec> options);

// Whole decimal number in [lo, hi]; the error names the option, the text and the range:
//   "--steps: 'ten' is not a whole number (expected 1 to 10000000)".
Expected<long long> parse_integer(std::string_view option, std::string_view text, long long lo,
                                  long long hi);
// Finite decimal number in [lo, hi], the whole text (no trailing characters).
Expected<double> parse_real(std::string_view option, std::string_view text, double lo, double hi);

// "WIDTHxHEIGHT" in pixels, each in [1, max]: `--size 800x600` of render and export. Errors name
// the option: "--size: expected WIDTHxHEIGHT in pixels (e.g. 800x600), got 'big'",
// "--size: width and height must be between 1 and 8192 pixels, got 0x600".
struct PixelSize {
    int width = 0, height = 0;
};
Expected<PixelSize> parse_size(std::string_view option, std::string_view text, int max);

// The one SCENE argument of sample and info: an error when there is none or more than one.
Expected<std::string_view> scene_argument(const ParsedArgs& args);

// `--method exact|table` and `--resolution R` (R in [min_resolution, max_resolution]), parsed
// before the scene is read so that usage errors come first, applied over the scene's options.
struct ArcLengthOverrides {
    std::optional<ArcLengthMethod> method;
    std::optional<double> resolution;
    ArcLengthOptions applied_to(ArcLengthOptions options) const;
};
Expected<ArcLengthOverrides> parse_arc_length_overrides(const ParsedArgs& args);

// Prints "motionpath <command>: <error>", the first line of `usage` (the synopsis) and a pointer
// to --help on `err`; returns exit_bad_input.
int usage_error(std::ostream& err, std::string_view command, const Error& error,
                std::string_view usage);

} // namespace mp::cli
