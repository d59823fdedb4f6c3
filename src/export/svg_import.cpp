#include "svg_import.hpp"

#include "svg_path.hpp"
#include "svg_viewport.hpp"
#include "xml_reader.hpp"

#include <fstream>
#include <sstream>

namespace mp::exporting {

namespace {

// Elements whose content is not drawn where it stands: a path inside them is not "the first
// path of the drawing" (it may still be chosen by id).
bool is_template(std::string_view name) {
    return name == "defs" || name == "symbol" || name == "clipPath" || name == "mask" ||
           name == "pattern" || name == "marker";
}

// <svg> or a prefixed <x:svg>.
bool is_svg(std::string_view name) {
    return name == "svg" ||
           (name.find(':') != std::string_view::npos && name.substr(name.find(':') + 1) == "svg");
}

std::string where(XmlPosition p) {
    return "line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
}

struct Found {
    const XmlElement* path = nullptr;
    std::vector<const XmlElement*> ancestors; // outermost first
};

bool find_path(const XmlElement& e, std::optional<std::string_view> id, bool in_template,
               std::vector<const XmlElement*>& stack, Found& out) {
    const bool templ = in_template || is_template(e.name);
    if (e.name == "path") {
        const XmlAttribute* a = e.attribute("id");
        const bool match = id ? (a && a->value == *id) : !templ;
        if (match) {
            out.path = &e;
            out.ancestors = stack;
            return true;
        }
    }
    stack.push_back(&e);
    for (const XmlElement& c : e.children)
        if (find_path(c, id, templ, stack, out)) return true;
    stack.pop_back();
    return false;
}

std::string element_label(const XmlElement& e) {
    const XmlAttribute* id = e.attribute("id");
    return "<" + e.name + (id ? " id=\"" + id->value + "\"" : std::string()) + "> (" +
           where(e.position) + ")";
}

} // namespace

Expected<Scene> import_svg_path(std::string_view text, std::string_view file_name,
                                std::optional<std::string_view> path_id) {
    const std::string file(file_name);
    const Expected<XmlElement> root = parse_xml(text, file_name);
    if (!root) return root.error();
    if (!is_svg(root->name))
        return Error{file, where(root->position),
                     "the root element is <" + root->name + ">, not <svg>"};
    Found found;
    std::vector<const XmlElement*> stack;
    if (!find_path(*root, path_id, false, stack, found))
        return Error{file, "",
                     path_id ? "no <path id=\"" + std::string(*path_id) + "\">"
                             : std::string("no <path> element outside <defs>")};
    const XmlElement& path = *found.path;
    const XmlAttribute* d = path.attribute("d");
    if (!d) return Error{file, where(path.position), element_label(path) + " has no d attribute"};

    std::size_t offset = 0;
    const auto subpaths = parse_path_data(d->value, &offset);
    if (!subpaths)
        return Error{file, describe_position(d->value_start, d->value, offset),
                     element_label(path) + " d: " + subpaths.error().message};
    std::vector<const SvgSubpath*> drawn;
    for (const SvgSubpath& s : *subpaths)
        if (!s.pieces.empty()) drawn.push_back(&s);
    if (drawn.empty())
        return Error{file, where(path.position), element_label(path) + " draws nothing"};
    if (drawn.size() > 1)
        return Error{
            file, describe_position(d->value_start, d->value, drawn[1]->offset),
            element_label(path) + " has " + std::to_string(drawn.size()) +
                " subpaths (a second moveto here); only a single subpath can become a "
                "curve: split it into one <path> per subpath and choose one with --path ID"};

    // The element's own transform applies first, then each ancestor's, innermost to outermost;
    // an <svg> ancestor (the root, or a nested one) maps its viewBox onto its viewport first.
    Affine m;
    auto apply = [&](const XmlElement& e) -> std::optional<Error> {
        if (is_svg(e.name)) {
            const auto viewport = svg_viewport_transform(e);
            if (!viewport) {
                const XmlAttribute* a = e.attribute(viewport.error().field);
                return Error{file, where(a ? a->value_start : e.position),
                             element_label(e) + " " + viewport.error().field + ": " +
                                 viewport.error().message};
            }
            m = m.then(*viewport);
        }
        const XmlAttribute* t = e.attribute("transform");
        if (!t) return {};
        const auto a = parse_transform(t->value);
        if (!a)
            return Error{file, where(t->value_start),
                         element_label(e) + " transform: " + a.error().message};
        m = m.then(*a);
        return {};
    };
    if (auto e = apply(path)) return *e;
    for (auto it = found.ancestors.rbegin(); it != found.ancestors.rend(); ++it)
        if (auto e = apply(**it)) return *e;

    Scene scene;
    scene.curve.kind = CurveKind::bezier;
    auto to_scene = [&](glm::dvec2 p) {
        const glm::dvec2 q = m.apply(p);
        return glm::dvec2(q.x, -q.y);
    };
    const auto& pieces = drawn[0]->pieces;
    scene.curve.points.push_back(to_scene(pieces.front().p0));
    for (const Bezier& b : pieces) {
        scene.curve.points.push_back(to_scene(b.p1));
        scene.curve.points.push_back(to_scene(b.p2));
        scene.curve.points.push_back(to_scene(b.p3));
    }
    if (Status s = validate(scene); !s) {
        Error e = s.error();
        e.file = file;
        e.message = element_label(path) + ": the imported curve is not a valid scene: " + e.field +
                    ": " + e.message;
        e.field = "";
        return e;
    }
    return scene;
}

Expected<Scene> import_svg_file(const std::filesystem::path& path,
                                std::optional<std::string_view> path_id) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return Error{path.string(), "", "cannot read: " + ec.message()};
    if (size > max_svg_file_bytes)
        return Error{path.string(), "",
                     "larger than " + std::to_string(max_svg_file_bytes >> 20) + " MiB"};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path.string(), "", "cannot open for reading"};
    std::ostringstream text;
    text << in.rdbuf();
    return import_svg_path(text.str(), path.string(), path_id);
}

} // namespace mp::exporting
