// `motionpath import SVGFILE --out SCENE.json [--path ID]`: the first (or the named) <path> of an
// SVG file as a Bezier curve scene (src/export/svg_import.hpp), written atomically.
#include "cli.hpp"
#include "command_args.hpp"

#include <core/scene_json.hpp>
#include <export/svg_import.hpp>
#include <io/scene_file.hpp>

#include <array>
#include <ostream>
#include <string>

namespace mp::cli {

namespace {

constexpr std::string_view usage =
    R"(usage: motionpath import SVGFILE --out SCENE.json [--path ID]
  The first <path> outside <defs> (or the one with id ID) becomes a cubic Bezier curve: lines and
  quadratic Beziers exactly, arcs as cubics within 1e-7 of their size, transforms applied, y
  flipped (SVG y points down, the scene's up). A path of several subpaths is refused.
  --out SCENE.json  the scene to write (atomically), with the default motion
  --path ID         the id of the <path> to import
)";

} // namespace

int import_command(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    static constexpr std::array<OptionSpec, 3> options{{{"--out"}, {"--path"}, {"--help", false}}};
    const Expected<ParsedArgs> parsed = parse_args(args, options);
    if (!parsed) return usage_error(err, "import", parsed.error(), usage);
    if (parsed->has("--help")) {
        out << usage;
        return exit_ok;
    }
    if (parsed->positional.size() != 1)
        return usage_error(
            err, "import",
            Error{"", "",
                  parsed->positional.empty() ? "missing SVGFILE" : "only one SVGFILE is read"},
            usage);
    const auto out_path = parsed->value("--out");
    if (!out_path) return usage_error(err, "import", Error{"", "--out", "missing"}, usage);
    const Expected<Scene> scene =
        exporting::import_svg_file(std::string(parsed->positional[0]), parsed->value("--path"));
    if (!scene) {
        err << "motionpath import: " << scene.error().describe() << "\n";
        return exit_bad_input;
    }
    if (Status s = write_scene_file(std::string(*out_path), *scene); !s) {
        err << "motionpath import: " << s.error().describe() << "\n";
        return exit_bad_input;
    }
    err << "import: " << (scene->curve.points.size() - 1) / 3 << " Bezier segments from "
        << parsed->positional[0] << " to " << *out_path << "\n";
    return exit_ok;
}

} // namespace mp::cli
