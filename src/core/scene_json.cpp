// Scene text: JSON (docs/scene-format.md) <-> Scene. nlohmann-json stays inside this file; its
// exceptions are caught here and become Errors naming the file, the field path and the problem.
// No file I/O here: reading and writing files is src/io (scene_file.hpp).
#include "scene_json.hpp"

#include "format_number.hpp"
#include "handle_type_rules.hpp"

#include <nlohmann/json.hpp>

#include "message_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <unordered_set>
#include <utility>

namespace mp {

namespace {

using Json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// The text in chunks: every pass reads the source from its first byte through a fixed buffer, so
// a 64 MiB file is never held whole (docs/reliability.md: the reader's memory).

class ChunkReader {
public:
    explicit ChunkReader(SceneTextSource& source) : m_source(source) {}
    // Starts a pass at byte 0.
    void restart() {
        m_offset = 0;
        m_pos = m_len = 0;
        m_at_end = false;
    }
    // The next byte, or -1 at the end of the text (or after a read error, then in error()).
    int next() {
        if (m_pos == m_len && !fill()) return -1;
        return static_cast<unsigned char>(m_buffer[m_pos++]);
    }
    // Bytes handed out in this pass.
    std::size_t offset() const { return m_offset - (m_len - m_pos); }
    const std::optional<Error>& error() const { return m_error; }

private:
    static constexpr std::size_t chunk_bytes = std::size_t{1} << 16;
    SceneTextSource& m_source;
    std::array<char, chunk_bytes> m_buffer{};
    std::size_t m_offset = 0; // of the end of the buffered bytes
    std::size_t m_pos = 0, m_len = 0;
    bool m_at_end = false;
    std::optional<Error> m_error;

    bool fill() {
        if (m_at_end) return false;
        const Expected<std::size_t> n = m_source.read_at(m_offset, m_buffer.data(), chunk_bytes);
        if (!n)
            m_error = n.error();
        else if (m_offset + *n > max_scene_file_bytes)
            // The text grew past the limit while it was read.
            m_error = Error{"", "",
                            "is larger than the limit of " + std::to_string(max_scene_file_bytes) +
                                " bytes"};
        if (!n || *n == 0 || m_error) {
            m_at_end = true;
            return false;
        }
        m_offset += *n;
        m_pos = 0;
        m_len = *n;
        return true;
    }
};

// An input iterator over a ChunkReader's pass, for nlohmann's parsers (which read one character
// at a time from an iterator pair). A default-constructed one is the end.
class ChunkIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    ChunkIterator() = default;
    explicit ChunkIterator(ChunkReader& reader) : m_reader(&reader) { advance(); }
    reference operator*() const { return m_char; }
    ChunkIterator& operator++() {
        advance();
        return *this;
    }
    ChunkIterator operator++(int) {
        ChunkIterator before = *this;
        advance();
        return before;
    }
    // Only comparisons with the end are meaningful (as for any input iterator).
    bool operator==(const ChunkIterator& other) const {
        return (m_reader == nullptr) == (other.m_reader == nullptr);
    }
    bool operator!=(const ChunkIterator& other) const { return !(*this == other); }

private:
    ChunkReader* m_reader = nullptr;
    char m_char = 0;
    void advance() {
        const int c = m_reader->next();
        if (c < 0)
            m_reader = nullptr;
        else
            m_char = static_cast<char>(c);
    }
};

// A pass from byte 0 as nlohmann's iterator pair.
std::pair<ChunkIterator, ChunkIterator> pass(ChunkReader& reader) {
    reader.restart();
    return {ChunkIterator(reader), ChunkIterator()};
}

// Text in memory as a source (parse_scene of a string).
class MemorySource : public SceneTextSource {
public:
    explicit MemorySource(std::string_view text) : m_text(text) {}
    Expected<std::size_t> read_at(std::uint64_t offset, char* buffer,
                                  std::size_t capacity) override {
        if (offset >= m_text.size()) return std::size_t{0};
        const std::size_t n = std::min<std::size_t>(capacity, m_text.size() - offset);
        std::copy_n(m_text.data() + offset, n, buffer);
        return n;
    }

private:
    std::string_view m_text;
};

// ---------------------------------------------------------------------------------------------
// Reading

std::string num(double x) {
    return format_number(x);
}

// "the string \"abc\"", "an object", ...: what was found instead, for "must be a number, got ...".
// Containers are named, never dumped: dump() recurses, and a hostile file nests a million deep.
std::string describe(const Json& j) {
    switch (j.type()) {
    case Json::value_t::null:
        return "null";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    default:
        break;
    }
    std::string text = j.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return j.is_string() ? "the string " + text : text;
}

Error at(std::string field, std::string message) {
    return Error{"", std::move(field), std::move(message)};
}

std::string join_keys(std::initializer_list<std::string_view> keys) {
    std::string out;
    for (std::string_view k : keys) {
        if (!out.empty()) out += ", ";
        out += k;
    }
    return out;
}

// Objects: the value must be an object and hold only the listed keys.
Status check_object(const Json& j, const std::string& path,
                    std::initializer_list<std::string_view> keys) {
    if (!j.is_object())
        return at(path.empty() ? "" : path, "must be an object, got " + describe(j));
    for (const auto& [key, value] : j.items()) {
        if (std::find(keys.begin(), keys.end(), key) == keys.end())
            return at(path + "/" + key, "unknown field (expected one of " + join_keys(keys) + ")");
    }
    return Status::ok();
}

const Json* member(const Json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

Expected<double> read_number(const Json& j, const std::string& path) {
    if (!j.is_number()) return at(path, "must be a number, got " + describe(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) return at(path, "must be a finite number, got " + num(x));
    return x;
}

Expected<std::string> read_string(const Json& j, const std::string& path) {
    if (!j.is_string()) return at(path, "must be a string, got " + describe(j));
    return j.get<std::string>();
}

// An optional member `key` of the object at `path`: read into `out` when present (its field is
// path/key), left as it is when absent.
Status read_optional_number(const Json& object, const std::string& path, const char* key,
                            double& out) {
    if (const Json* m = member(object, key)) {
        Expected<double> x = read_number(*m, path + "/" + key);
        if (!x) return x.error();
        out = *x;
    }
    return Status::ok();
}
Status read_optional_string(const Json& object, const std::string& path, const char* key,
                            std::string& out) {
    if (const Json* m = member(object, key)) {
        Expected<std::string> x = read_string(*m, path + "/" + key);
        if (!x) return x.error();
        out = std::move(x).value();
    }
    return Status::ok();
}

Expected<std::vector<glm::dvec2>> read_vectors(const Json& j, const std::string& path,
                                               const char* what) {
    if (!j.is_array())
        return at(path, "must be an array of [x, y] " + std::string(what) + ", got " + describe(j));
    if (j.size() > max_control_points)
        return at(path, "has " + std::to_string(j.size()) + " " + what +
                            ", more than the limit of " + std::to_string(max_control_points));
    std::vector<glm::dvec2> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
        const Json& e = j[i];
        const std::string element = path + "/" + std::to_string(i);
        if (!e.is_array() || e.size() != 2)
            return at(element, "must be an array [x, y] of two numbers, got " + describe(e) +
                                   (e.is_array() ? " of " + std::to_string(e.size()) : ""));
        glm::dvec2 v;
        for (int axis = 0; axis < 2; ++axis) {
            Expected<double> x = read_number(e[axis], element + "/" + std::to_string(axis));
            if (!x) return x.error();
            v[axis] = *x;
        }
        out.push_back(v);
    }
    return out;
}

Status read_curve(const Json& j, CurveSpec& curve) {
    if (Status s = check_object(
            j, "/curve", {"kind", "points", "tangents", "tangents_in", "handle_types", "alpha"});
        !s)
        return s;
    const Json* kind = member(j, "kind");
    if (!kind) return at("/curve/kind", "missing (linear, catmull-rom, bezier or hermite)");
    Expected<std::string> kind_name = read_string(*kind, "/curve/kind");
    if (!kind_name) return kind_name.error();
    const std::optional<CurveKind> k = curve_kind_from_string(*kind_name);
    if (!k)
        return at("/curve/kind", "unknown kind \"" + *kind_name +
                                     "\" (expected linear, catmull-rom, bezier or hermite)");
    curve.kind = *k;

    const Json* points = member(j, "points");
    if (!points) return at("/curve/points", "missing (an array of [x, y] points)");
    Expected<std::vector<glm::dvec2>> p = read_vectors(*points, "/curve/points", "points");
    if (!p) return p.error();
    curve.points = std::move(p).value();

    if (const Json* tangents = member(j, "tangents")) {
        Expected<std::vector<glm::dvec2>> t =
            read_vectors(*tangents, "/curve/tangents", "tangents");
        if (!t) return t.error();
        curve.tangents = std::move(t).value();
    } else if (curve.kind == CurveKind::hermite) {
        return at("/curve/tangents",
                  "missing; a hermite curve needs one tangent [dx/du, dy/du] per point");
    }

    // Optional (format 1 files before it existed have none: in tangents equal the tangents).
    if (const Json* tangents_in = member(j, "tangents_in")) {
        Expected<std::vector<glm::dvec2>> t =
            read_vectors(*tangents_in, "/curve/tangents_in", "in tangents");
        if (!t) return t.error();
        curve.tangents_in = std::move(t).value();
    }

    // Optional (files before it existed have none: each point has the type its geometry shows,
    // core/handle_type_rules.hpp, so they keep their shape and edit as before).
    if (const Json* types = member(j, "handle_types")) {
        if (!types->is_array())
            return at("/curve/handle_types",
                      "must be an array of handle types (free, aligned, mirrored, auto, vector), "
                      "got " +
                          describe(*types));
        if (types->size() != curve.points.size())
            return at(
                "/curve/handle_types",
                "when given, one handle type per point: " + std::to_string(curve.points.size()) +
                    " points but " + std::to_string(types->size()) + " handle types");
        curve.handle_types.reserve(types->size());
        for (std::size_t i = 0; i < types->size(); ++i) {
            const std::string path = "/curve/handle_types/" + std::to_string(i);
            Expected<std::string> name = read_string((*types)[i], path);
            if (!name) return name.error();
            const std::optional<HandleType> type = handle_type_from_string(*name);
            if (!type)
                return at(path, "unknown handle type \"" + *name +
                                    "\" (expected free, aligned, mirrored, auto or vector)");
            curve.handle_types.push_back(*type);
        }
        // Types that are all the inferred ones read as none: the writer omits them, so every
        // scene read round-trips exactly.
        if (handle_types_are_inferred(curve)) curve.handle_types.clear();
    }

    return read_optional_number(j, "/curve", "alpha", curve.alpha);
}

// The profile of one span (version 2: /motion/spans/i/) or of the whole motion (version 1:
// /motion/): `prefix` ends with a slash and names where the fields are.
Status read_trapezoid(const Json& j, const std::string& prefix, bool active,
                      TimingFunction& timing) {
    constexpr std::array<const char*, 3> names{"t1", "t2", "v"};
    std::array<std::optional<double>, 3> given;
    int count = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (const Json* m = member(j, names[i])) {
            Expected<double> x = read_number(*m, prefix + names[i]);
            if (!x) return x.error();
            given[i] = *x;
            ++count;
        }
    }
    std::optional<TrapezoidParameter> derived_field;
    if (const Json* d = member(j, "derived")) {
        Expected<std::string> name = read_string(*d, prefix + "derived");
        if (!name) return name.error();
        derived_field = trapezoid_parameter_from_string(*name);
        if (!derived_field)
            return at(prefix + "derived",
                      "unknown parameter \"" + *name + "\" (expected t1, t2 or v)");
    }

    auto prefixed = [&](Error e) {
        e.field = prefix + e.field;
        return e;
    };
    const TrapezoidProfile defaults;
    if (count == 3) {
        timing.trapezoid = {*given[0], *given[1], *given[2]};
        timing.derived = derived_field.value_or(TrapezoidParameter::v);
        // validate(Scene) checks eq. 14 with the derived parameter named in its message.
        return Status::ok();
    }
    if (count == 2) {
        const std::size_t missing = !given[0] ? 0 : !given[1] ? 1 : 2;
        const auto unknown = static_cast<TrapezoidParameter>(missing);
        if (derived_field && *derived_field != unknown)
            return at(prefix + "derived",
                      "is \"" + std::string(to_string(*derived_field)) + "\" but " +
                          names[missing] +
                          " is the parameter missing; give all three or leave out the derived one");
        Expected<TrapezoidProfile> solved = solve_trapezoid(
            given[0].value_or(0.0), given[1].value_or(0.0), given[2].value_or(0.0), unknown);
        if (!solved) return prefixed(solved.error());
        timing.trapezoid = *solved;
        timing.derived = unknown;
        return Status::ok();
    }
    if (count == 0 && !active) {
        timing.trapezoid = defaults;
        timing.derived = derived_field.value_or(TrapezoidParameter::v);
        return Status::ok();
    }
    const std::size_t first_missing = !given[0] ? 0 : 1;
    return at(prefix + names[first_missing],
              std::string("missing; a trapezoid needs at least two of t1, t2 and v (the third is "
                          "derived by eq. 15-17)") +
                  (active ? "" : ", or none of them when another profile is used"));
}

constexpr std::string_view profile_list =
    "linear, sine, sine-constant, trapezoid, hold, cubic-bezier, min-jerk or preset";

Status read_profile(const Json& j, const std::string& prefix, TimingFunction& timing) {
    const Json* profile = member(j, "profile");
    if (!profile) return at(prefix + "profile", "missing (" + std::string(profile_list) + ")");
    Expected<std::string> profile_name = read_string(*profile, prefix + "profile");
    if (!profile_name) return profile_name.error();
    const std::optional<ProfileKind> kind = profile_kind_from_string(*profile_name);
    if (!kind)
        return at(prefix + "profile", "unknown profile \"" + *profile_name + "\" (expected " +
                                          std::string(profile_list) + ")");
    timing.kind = *kind;

    const bool sine_constant = *kind == ProfileKind::sine_constant;
    for (const char* name : {"k1", "k2"}) {
        const std::string path = prefix + name;
        double& target = name[1] == '1' ? timing.sine_constant.k1 : timing.sine_constant.k2;
        if (const Json* m = member(j, name)) {
            Expected<double> x = read_number(*m, path);
            if (!x) return x.error();
            target = *x;
        } else if (sine_constant) {
            return at(path, "missing; the sine-constant profile needs k1 and k2 "
                            "(0 <= k1 <= k2 <= 1)");
        }
    }
    if (Status s = read_trapezoid(j, prefix, *kind == ProfileKind::trapezoid, timing); !s) return s;

    // cubic-bezier: all four handle coordinates; other profiles may carry them (the writer keeps
    // them so that switching the profile loses nothing).
    const bool bezier = *kind == ProfileKind::cubic_bezier;
    CubicBezierProfile& b = timing.cubic_bezier;
    for (auto [name, target] : {std::pair<const char*, double*>{"x1", &b.x1},
                                {"y1", &b.y1},
                                {"x2", &b.x2},
                                {"y2", &b.y2}}) {
        if (const Json* m = member(j, name)) {
            Expected<double> x = read_number(*m, prefix + name);
            if (!x) return x.error();
            *target = *x;
        } else if (bezier) {
            return at(prefix + name, "missing; the cubic-bezier profile needs x1, y1, x2 and y2 "
                                     "(x1, x2 in [0, 1])");
        }
    }
    if (const Json* n = member(j, "name")) {
        Expected<std::string> name = read_string(*n, prefix + "name");
        if (!name) return name.error();
        const std::optional<Preset> preset = preset_from_string(*name);
        if (!preset)
            return at(prefix + "name", "unknown preset \"" + *name + "\" (expected one of " +
                                           std::string(preset_names()) + ")");
        timing.preset = *preset;
    } else if (*kind == ProfileKind::preset) {
        return at(prefix + "name", "missing; the preset profile needs a name (one of " +
                                       std::string(preset_names()) + ")");
    }
    return Status::ok();
}

Status read_arc_length(const Json& j, MotionSpec& motion) {
    const Json* arc = member(j, "arc_length");
    if (!arc) return Status::ok();
    if (Status s = check_object(*arc, "/motion/arc_length", {"method", "resolution"}); !s) return s;
    if (const Json* m = member(*arc, "method")) {
        Expected<std::string> name = read_string(*m, "/motion/arc_length/method");
        if (!name) return name.error();
        const std::optional<ArcLengthMethod> method = arc_length_method_from_string(*name);
        if (!method)
            return at("/motion/arc_length/method",
                      "unknown method \"" + *name + "\" (expected exact or table)");
        motion.arc_length.method = *method;
    }
    return read_optional_number(*arc, "/motion/arc_length", "resolution",
                                motion.arc_length.resolution);
}

// Version 1: one profile over the whole path, read as one span from place 0 at time 0 to place 1
// at the duration (which samples exactly as version 1 did: KeyedTiming evaluates a single span at
// t itself).
Status read_motion_v1(const Json& j, MotionSpec& motion) {
    if (Status s = check_object(
            j, "/motion",
            {"profile", "k1", "k2", "t1", "t2", "v", "derived", "duration", "arc_length"});
        !s)
        return s;
    TimingFunction timing;
    if (Status s = read_profile(j, "/motion/", timing); !s) return s;
    // Checked here so that the error names the field of this file (/motion/k1), not the span
    // it becomes (/motion/spans/0/k1).
    if (Status s = validate(timing); !s) {
        Error e = s.error();
        e.field = "/motion/" + e.field;
        return e;
    }
    double duration = MotionSpec{}.duration();
    if (Status s = read_optional_number(j, "/motion", "duration", duration); !s) return s;
    if (!(duration >= min_duration) || duration > max_duration)
        return at("/motion/duration", "must be at least " + num(min_duration) + " and at most " +
                                          num(max_duration) + " seconds, got " + num(duration));
    motion.keys = MotionSpec::two_keys(duration);
    motion.spans = {timing};
    return read_arc_length(j, motion);
}

Status read_key(const Json& j, const std::string& path, Key& key) {
    if (Status s = check_object(j, path, {"time", "at", "smooth"}); !s) return s;
    const Json* time = member(j, "time");
    if (!time) return at(path + "/time", "missing (seconds from the start)");
    Expected<double> t = read_number(*time, path + "/time");
    if (!t) return t.error();
    key.time = *t;
    const Json* place = member(j, "at");
    if (!place)
        return at(path + "/at",
                  "missing (a fraction of the path length in [0, 1], or {\"point\": index})");
    if (place->is_number()) {
        Expected<double> f = read_number(*place, path + "/at");
        if (!f) return f.error();
        key.place = KeyPlace::at_fraction(*f);
    } else if (place->is_object()) {
        if (Status s = check_object(*place, path + "/at", {"point"}); !s) return s;
        const Json* point = member(*place, "point");
        if (!point) return at(path + "/at", "has no \"point\" (the index of a control point)");
        Expected<double> p = read_number(*point, path + "/at/point");
        if (!p) return p.error();
        if (*p < 0.0 || *p != std::floor(*p) || *p > static_cast<double>(max_control_points))
            return at(path + "/at/point",
                      "must be a control point index (a whole number from 0), got " + num(*p));
        key.place = KeyPlace::at_point(static_cast<int>(*p));
    } else {
        return at(path + "/at",
                  "must be a fraction of the path length or {\"point\": index}, got " +
                      describe(*place));
    }
    if (const Json* smooth = member(j, "smooth")) {
        if (!smooth->is_boolean())
            return at(path + "/smooth", "must be true or false, got " + describe(*smooth));
        key.smooth = smooth->get<bool>();
    }
    return Status::ok();
}

// Version 2: fps, keys and spans (docs/scene-format.md).
// /motion/keys or /motion/spans: present, an array, within the point limit (what the array holds
// is read by the caller). `missing` says what belongs there when it is absent.
Expected<const Json*> motion_array(const Json& j, const char* name, const char* missing) {
    const std::string path = std::string("/motion/") + name;
    const Json* a = member(j, name);
    if (!a) return at(path, missing);
    if (!a->is_array())
        return at(path, "must be an array of " + std::string(name) + ", got " + describe(*a));
    if (a->size() > max_control_points)
        return at(path, "has " + std::to_string(a->size()) + " " + name +
                            ", more than the limit of " + std::to_string(max_control_points));
    return a;
}

Status read_motion_v2(const Json& j, MotionSpec& motion) {
    if (Status s = check_object(j, "/motion", {"fps", "keys", "spans", "duration", "arc_length"});
        !s)
        return s;
    if (Status s = read_optional_number(j, "/motion", "fps", motion.fps); !s) return s;
    Expected<const Json*> keys_member =
        motion_array(j, "keys", "missing (an array of at least 2 keys {\"time\", \"at\"})");
    if (!keys_member) return keys_member.error();
    const Json& keys = **keys_member;
    motion.keys.assign(keys.size(), Key{});
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (Status s = read_key(keys[i], "/motion/keys/" + std::to_string(i), motion.keys[i]); !s)
            return s;
    Expected<const Json*> spans_member =
        motion_array(j, "spans", "missing (an array with one profile per gap between keys)");
    if (!spans_member) return spans_member.error();
    const Json& spans = **spans_member;
    motion.spans.assign(spans.size(), TimingFunction{});
    for (std::size_t i = 0; i < spans.size(); ++i) {
        const std::string path = "/motion/spans/" + std::to_string(i);
        if (Status s = check_object(spans[i], path,
                                    {"profile", "k1", "k2", "t1", "t2", "v", "derived", "x1", "y1",
                                     "x2", "y2", "name"});
            !s)
            return s;
        if (Status s = read_profile(spans[i], path + "/", motion.spans[i]); !s) return s;
    }
    if (const Json* duration = member(j, "duration")) {
        Expected<double> d = read_number(*duration, "/motion/duration");
        if (!d) return d.error();
        const double last = motion.duration();
        if (!motion.keys.empty() && *d != last)
            return at("/motion/duration", "must equal the last key's time " + num(last) +
                                              " (or be left out), got " + num(*d));
    }
    return read_arc_length(j, motion);
}

// "/object" (optional; absent means the ball with the defaults of moving_object.hpp).
Status read_object(const Json& j, MovingObject& object) {
    if (Status s = check_object(j, "/object",
                                {"shape", "sprite", "angle_offset_deg", "corner_turn_frames"});
        !s)
        return s;
    if (const Json* shape = member(j, "shape")) {
        Expected<std::string> name = read_string(*shape, "/object/shape");
        if (!name) return name.error();
        const std::optional<ObjectShape> parsed = object_shape_from_string(*name);
        if (!parsed)
            return at("/object/shape",
                      "unknown shape \"" + *name + "\" (expected ball, arrow or sprite)");
        object.shape = *parsed;
    }
    if (Status s = read_optional_string(j, "/object", "sprite", object.sprite); !s) return s;
    if (Status s = read_optional_number(j, "/object", "angle_offset_deg", object.angle_offset_deg);
        !s)
        return s;
    if (const Json* f = member(j, "corner_turn_frames")) {
        Expected<double> x = read_number(*f, "/object/corner_turn_frames");
        if (!x) return x.error();
        if (*x != std::floor(*x) || *x < 0.0 || *x > max_corner_turn_frames)
            return at("/object/corner_turn_frames", "must be a whole number of frames from 0 to " +
                                                        std::to_string(max_corner_turn_frames) +
                                                        ", got " + num(*x));
        object.corner_turn_frames = static_cast<int>(*x);
    }
    return Status::ok();
}

// "/reference_image" (optional): path is required, the rest default (reference_image_spec.hpp).
Status read_reference_image(const Json& j, std::optional<ReferenceImageSpec>& out) {
    if (Status s = check_object(j, "/reference_image", {"path", "opacity", "origin", "width"}); !s)
        return s;
    ReferenceImageSpec image;
    const Json* path = member(j, "path");
    if (!path) return at("/reference_image/path", "missing (the image file, PNG or JPEG)");
    Expected<std::string> text = read_string(*path, "/reference_image/path");
    if (!text) return text.error();
    image.path = *text;
    if (Status s = read_optional_number(j, "/reference_image", "opacity", image.opacity); !s)
        return s;
    if (const Json* o = member(j, "origin")) {
        if (!o->is_array() || o->size() != 2)
            return at("/reference_image/origin",
                      "must be an array [x, y] of two numbers, got " + describe(*o));
        for (int axis = 0; axis < 2; ++axis) {
            Expected<double> x =
                read_number((*o)[axis], "/reference_image/origin/" + std::to_string(axis));
            if (!x) return x.error();
            image.origin[axis] = *x;
        }
    }
    if (Status s = read_optional_number(j, "/reference_image", "width", image.width); !s) return s;
    out = image;
    return Status::ok();
}

Status read_document(const Json& j, Scene& scene, SceneReadOptions options) {
    if (!j.is_object()) return at("", "a scene must be a JSON object, got " + describe(j));
    // The version first: a newer file may have fields this reader does not know.
    const Json* version = member(j, "version");
    if (!version) return at("/version", "missing (this build reads versions 1 and 2)");
    Expected<double> v = read_number(*version, "/version");
    if (!v) return v.error();
    if (*v != 1.0 && *v != 2.0)
        return at("/version",
                  "unsupported version " + num(*v) + " (this build reads versions 1 and 2)");
    if (Status s = check_object(j, "", {"version", "curve", "motion", "object", "reference_image"});
        !s)
        return s;

    const Json* curve = member(j, "curve");
    if (!curve) return at("/curve", "missing (an object with kind and points)");
    if (Status s = read_curve(*curve, scene.curve); !s) return s;
    const Json* motion = member(j, "motion");
    if (!motion)
        return at("/motion", *v == 1.0 ? "missing (an object with at least a profile)"
                                       : "missing (an object with keys and spans)");
    if (Status s = *v == 1.0 ? read_motion_v1(*motion, scene.motion)
                             : read_motion_v2(*motion, scene.motion);
        !s)
        return s;
    if (const Json* object = member(j, "object"))
        if (Status s = read_object(*object, scene.object); !s) return s;
    if (const Json* image = member(j, "reference_image"))
        if (Status s = read_reference_image(*image, scene.reference_image); !s) return s;

    if (Status s = validate(scene); !s) return s;
    if (options.require_complete_curve)
        if (Status s = check_curve_complete(scene.curve); !s) return s;
    return Status::ok();
}

// "[json.exception.parse_error.101] parse error at line 1, column 9: ..." -> "parse error at ...",
// capped: the "last read" part quotes the input.
std::string strip_exception_id(const char* what) {
    std::string text = what;
    if (!text.empty() && text.front() == '[') {
        const std::size_t close = text.find("] ");
        if (close != std::string::npos) text.erase(0, close + 2);
    }
    constexpr std::size_t max_chars = 240;
    if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
    return printable_text(text);
}

// A number too large for a double (1e999 would be infinite), at the JSON pointer `path`.
Error overflow_error(std::string path, const std::string& token) {
    return at(std::move(path), "the number " +
                                   (token.size() <= max_quoted_chars ? token : quoted_text(token)) +
                                   " is too large for a double (it would be infinite; JSON "
                                   "has no infinity or NaN)");
}

// A key as a JSON pointer token: ~ -> ~0, / -> ~1.
std::string pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// The front end: limits checked before any JSON tree is built, so that every file under
// max_scene_file_bytes costs one pass over its bytes and a bounded tree (docs/reliability.md).

// Where a byte is: "line 3, column 7 (byte 41)".
struct TextPosition {
    std::size_t line = 1, column = 1, byte = 0;
    std::string text() const {
        return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " +
               std::to_string(byte) + ")";
    }
};

// A token too long for the front end's limits, quoted as quoted_text() quotes: its first bytes
// and, when longer, an ellipsis and its length (counted to its end without keeping it).
std::string quoted_token(const std::string& head, std::size_t length) {
    if (length <= max_quoted_chars) return quoted_text(head);
    const std::string q = quoted_text(head); // head holds more than max_quoted_chars bytes
    return q.substr(0, q.rfind(" (")) + " (" + std::to_string(length) + " bytes)";
}

// One pass over the raw bytes: NUL bytes, over-long numbers (bare tokens) and strings, each with
// its position. Also says whether the text is only white space.
Status check_raw_text(ChunkReader& text, bool& blank) {
    constexpr std::string_view number_bytes = "0123456789+-.eE";
    text.restart();
    blank = true;
    bool in_string = false;
    bool escaped = false;
    TextPosition here, token_start;
    std::string head;             // the first bytes of the token being read, for a message
    std::size_t token_length = 0; // of the number or the string body being read
    std::size_t blank_run = 0;    // white space in a row outside strings
    TextPosition blank_start;
    for (int ch = text.next(); ch >= 0; ch = text.next()) {
        const char c = static_cast<char>(ch);
        const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
        if (blank && !space) blank = false;
        if (space && !in_string) {
            if (blank_run++ == 0) blank_start = here;
            if (blank_run > max_scene_blank_run)
                return at("", "has more than " + std::to_string(max_scene_blank_run) +
                                  " bytes of white space in a row from " + blank_start.text() +
                                  " (a scene's indentation needs far less)");
        } else {
            blank_run = 0;
        }
        if (c == '\0')
            return at("", "has a NUL byte at " + here.text() +
                              " (a scene is JSON text; nothing may follow it but white space)");
        if (!in_string) {
            const bool bare = number_bytes.find(c) != std::string_view::npos;
            if (bare) {
                if (token_length == 0) {
                    token_start = here;
                    head.clear();
                }
                ++token_length;
                if (head.size() <= max_quoted_chars) head += c;
            } else {
                token_length = 0;
            }
            if (token_length > max_scene_number_chars) {
                // The rest of the number, counted.
                int more = text.next();
                while (more >= 0 &&
                       number_bytes.find(static_cast<char>(more)) != std::string_view::npos) {
                    ++token_length;
                    more = text.next();
                }
                return at("", "the number at " + token_start.text() + ", " +
                                  quoted_token(head, token_length) +
                                  ", is longer than the limit of " +
                                  std::to_string(max_scene_number_chars) + " characters");
            }
            if (c == '"') {
                in_string = true;
                token_start = here;
                head.clear();
                token_length = 0;
            }
        } else if (escaped) {
            escaped = false;
        } else if (c == '\\') {
            escaped = true;
        } else if (c == '"') {
            in_string = false;
            token_length = 0;
        }
        if (in_string && here.byte != token_start.byte) {
            ++token_length;
            if (head.size() <= max_quoted_chars) head += c;
            if (token_length > max_scene_string_bytes) {
                // The rest of the string, counted to its closing quote.
                for (int more = text.next(); more >= 0; more = text.next()) {
                    if (escaped) {
                        escaped = false;
                    } else if (more == '\\') {
                        escaped = true;
                    } else if (more == '"') {
                        break;
                    }
                    ++token_length;
                }
                return at("", "the string at " + token_start.text() + ", " +
                                  quoted_token(head, token_length) +
                                  ", is longer than the limit of " +
                                  std::to_string(max_scene_string_bytes) + " bytes");
            }
        }
        ++here.byte;
        if (c == '\n') {
            ++here.line;
            here.column = 1;
        } else {
            ++here.column;
        }
    }
    return Status::ok();
}

// A syntax error ends the pass silently: the parse that follows reports it with its position.
// A number overflow is reported here: nlohmann's exception for it carries no position, and this
// pass stands at the value with its path in hand.
class StructureCheck : public nlohmann::json_sax<Json> {
public:
    std::optional<Error> error;

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool start_array(std::size_t) override { return open(true); }
    bool key(string_t& k) override {
        Frame& f = m_stack.back();
        if (!f.keys.insert(k).second) {
            error = at(path(m_stack.size() - 1) + "/" + k,
                       "appears twice in the same object (a duplicate key: "
                       "which one was meant is unknown)");
            return false;
        }
        f.key = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string& last_token,
                     const nlohmann::detail::exception& e) override {
        if (e.id == 406) error = overflow_error(path(all_frames, true), last_token);
        return false;
    }

private:
    struct Frame {
        bool array;
        std::size_t index = 0;
        std::string key;
        std::unordered_set<std::string> keys;
    };
    std::vector<Frame> m_stack;
    std::size_t m_values = 0;

    static constexpr std::size_t all_frames = static_cast<std::size_t>(-1);
    // The path through the first `frames` open containers (all of them by default); with
    // `escaped` keys as JSON pointer tokens (pointer_token), else as they are.
    std::string path(std::size_t frames = all_frames, bool escaped = false) const {
        std::string out;
        for (std::size_t i = 0; i < m_stack.size() && i < frames; ++i) {
            const Frame& f = m_stack[i];
            out += '/';
            out += f.array ? std::to_string(f.index) : escaped ? pointer_token(f.key) : f.key;
        }
        return out;
    }
    bool count() {
        if (++m_values <= max_scene_json_values) return true;
        error = at(path(), "the file has more than " + std::to_string(max_scene_json_values) +
                               " JSON values, more than any scene within the limits holds");
        return false;
    }
    bool value() {
        if (!count()) return false;
        if (!m_stack.empty() && m_stack.back().array) ++m_stack.back().index;
        return true;
    }
    bool open(bool array) {
        if (m_stack.size() >= max_scene_json_depth) {
            error = at(path(), "nested deeper than " + std::to_string(max_scene_json_depth) +
                                   " levels (a scene nests 4)");
            return false;
        }
        if (!count()) return false;
        m_stack.push_back(Frame{array, 0, {}, {}});
        return true;
    }
    bool close() {
        m_stack.pop_back();
        if (!m_stack.empty() && m_stack.back().array) ++m_stack.back().index;
        return true;
    }
};

Status check_structure(ChunkReader& text) {
    StructureCheck check;
    auto [first, last] = pass(text);
    Json::sax_parse(first, last, &check);
    if (check.error) return *check.error;
    return Status::ok();
}

// ---------------------------------------------------------------------------------------------
// Writing: a fixed, readable layout (one point per line); numbers by nlohmann, which prints the
// shortest text that reads back as the same double.

std::string number_text(double x) {
    return Json(x).dump();
}
std::string string_text(std::string_view s) {
    return Json(std::string(s)).dump();
}

void write_vectors(std::string& out, const char* name, const std::vector<glm::dvec2>& values) {
    out += "    \"";
    out += name;
    out += "\": [";
    for (std::size_t i = 0; i < values.size(); ++i) {
        out += i == 0 ? "\n      [" : ",\n      [";
        out += number_text(values[i].x) + ", " + number_text(values[i].y) + "]";
    }
    out += values.empty() ? "]" : "\n    ]";
}

// "/object" and "/reference_image", each only when it is not the default, so a scene without
// them writes byte for byte as before.
void write_object_and_reference(std::string& out, const Scene& scene) {
    const MovingObject& o = scene.object;
    if (o != MovingObject{}) {
        out += ",\n  \"object\": {\"shape\": " + string_text(to_string(o.shape));
        if (!o.sprite.empty()) out += ", \"sprite\": " + string_text(o.sprite);
        out += ", \"angle_offset_deg\": " + number_text(o.angle_offset_deg);
        out += ", \"corner_turn_frames\": " + std::to_string(o.corner_turn_frames) + "}";
    }
    if (const auto& r = scene.reference_image) {
        out += ",\n  \"reference_image\": {\"path\": " + string_text(r->path);
        out += ", \"opacity\": " + number_text(r->opacity);
        out += ", \"origin\": [" + number_text(r->origin.x) + ", " + number_text(r->origin.y) + "]";
        out += ", \"width\": " + number_text(r->width) + "}";
    }
}

} // namespace

// ---------------------------------------------------------------------------------------------

Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name) {
    return parse_scene(json_text, file_name, SceneReadOptions{});
}

Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name,
                            SceneReadOptions options) {
    if (json_text.size() > max_scene_file_bytes) {
        Error e =
            at("", "is " + std::to_string(json_text.size()) + " bytes, more than the limit of " +
                       std::to_string(max_scene_file_bytes));
        e.file = std::string(file_name);
        return e;
    }
    MemorySource source(json_text);
    return parse_scene(source, file_name, options);
}

Expected<Scene> parse_scene(SceneTextSource& source, std::string_view file_name,
                            SceneReadOptions options) {
    // Every message leaves here printable: a key with a newline or a terminal escape sequence
    // is shown escaped, never raw.
    auto with_file = [&](Error e) {
        if (e.file.empty()) e.file = std::string(file_name);
        e.field = printable_text(e.field);
        e.message = printable_text(e.message);
        return e;
    };
    ChunkReader text(source);
    // A read error in any pass is the answer, whatever the parser made of the truncated text.
    auto read_failed = [&]() -> std::optional<Error> {
        if (text.error()) return with_file(*text.error());
        return std::nullopt;
    };
    try {
        bool blank = true;
        const Status raw = check_raw_text(text, blank);
        if (auto e = read_failed()) return *e;
        if (!raw) return with_file(raw.error());
        if (blank) return with_file(at("", "is empty (expected a JSON scene object)"));
        const Status structure = check_structure(text);
        if (auto e = read_failed()) return *e;
        if (!structure) return with_file(structure.error());
        auto [first, last] = pass(text);
        const Json j = Json::parse(first, last);
        if (auto e = read_failed()) return *e;
        Scene scene;
        if (Status s = read_document(j, scene, options); !s) return with_file(s.error());
        return scene;
    } catch (const Json::parse_error& e) {
        if (auto r = read_failed()) return *r;
        return with_file(at("", "not valid JSON: " + strip_exception_id(e.what())));
    } catch (const Json::out_of_range& e) {
        if (auto r = read_failed()) return *r;
        return with_file(at("", "not valid JSON: " + strip_exception_id(e.what())));
    } catch (const std::exception& e) {
        return with_file(at("", std::string("cannot be read: ") + e.what()));
    }
}

std::string scene_to_json(const Scene& scene) {
    const CurveSpec& curve = scene.curve;
    const MotionSpec& motion = scene.motion;
    std::string out;
    out += "{\n  \"version\": " + std::to_string(scene_format_version) + ",\n";
    out += "  \"curve\": {\n";
    out += "    \"kind\": " + string_text(to_string(curve.kind)) + ",\n";
    write_vectors(out, "points", curve.points);
    out += ",\n";
    if (!curve.tangents.empty() || curve.kind == CurveKind::hermite) {
        write_vectors(out, "tangents", curve.tangents);
        out += ",\n";
    }
    // Written only when the curve has them, so a curve without broken tangents saves as before.
    if (!curve.tangents_in.empty()) {
        write_vectors(out, "tangents_in", curve.tangents_in);
        out += ",\n";
    }
    // Written only when some point's type is not the one its geometry shows (reading the file
    // without them infers exactly those), so curves without chosen types save as before.
    if (!handle_types_are_inferred(curve)) {
        out += "    \"handle_types\": [";
        for (std::size_t i = 0; i < curve.handle_types.size(); ++i) {
            if (i > 0) out += ", ";
            out += string_text(to_string(curve.handle_types[i]));
        }
        out += "],\n";
    }
    out += "    \"alpha\": " + number_text(curve.alpha) + "\n  },\n";
    out += "  \"motion\": {\n";
    out += "    \"fps\": " + number_text(motion.fps) + ",\n";
    out += "    \"keys\": [";
    for (std::size_t i = 0; i < motion.keys.size(); ++i) {
        const Key& k = motion.keys[i];
        out += i == 0 ? "\n      " : ",\n      ";
        out += "{\"time\": " + number_text(k.time) + ", \"at\": ";
        out += k.place.point ? "{\"point\": " + std::to_string(*k.place.point) + "}"
                             : number_text(k.place.fraction);
        if (k.smooth) out += ", \"smooth\": true";
        out += "}";
    }
    out += motion.keys.empty() ? "],\n" : "\n    ],\n";
    out += "    \"spans\": [";
    for (std::size_t i = 0; i < motion.spans.size(); ++i) {
        // Every parameter of every profile, so switching a span's profile loses nothing.
        const TimingFunction& timing = motion.spans[i];
        out += i == 0 ? "\n      " : ",\n      ";
        out += "{\"profile\": " + string_text(to_string(timing.kind));
        if (timing.kind == ProfileKind::preset || timing.preset != Preset::ease)
            out += ", \"name\": " + string_text(to_string(timing.preset));
        out += ", \"k1\": " + number_text(timing.sine_constant.k1);
        out += ", \"k2\": " + number_text(timing.sine_constant.k2);
        out += ", \"t1\": " + number_text(timing.trapezoid.t1);
        out += ", \"t2\": " + number_text(timing.trapezoid.t2);
        out += ", \"v\": " + number_text(timing.trapezoid.v);
        out += ", \"derived\": " + string_text(to_string(timing.derived));
        out += ", \"x1\": " + number_text(timing.cubic_bezier.x1);
        out += ", \"y1\": " + number_text(timing.cubic_bezier.y1);
        out += ", \"x2\": " + number_text(timing.cubic_bezier.x2);
        out += ", \"y2\": " + number_text(timing.cubic_bezier.y2) + "}";
    }
    out += motion.spans.empty() ? "],\n" : "\n    ],\n";
    out += "    \"arc_length\": { \"method\": " + string_text(to_string(motion.arc_length.method)) +
           ", \"resolution\": " + number_text(motion.arc_length.resolution) + " }\n";
    out += "  }";
    write_object_and_reference(out, scene);
    out += "\n}\n";
    return out;
}

} // namespace mp
