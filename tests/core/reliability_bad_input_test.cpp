// Malformed scene files (issue 5): every case gives exactly one Error naming the file, the JSON
// path of the offending field and the problem, and nothing crashes. The inputs are built here in
// code: a valid scene is written by scene_to_json, read into a small JSON tree (numbers kept as
// their text so that they re-serialize exactly), and every field of it is then broken in turn:
// cut short at every byte, replaced by every wrong type, removed, or set to a value outside its
// domain. Table rows at the end cover what has no place in a valid tree (not JSON, too many
// points, deep nesting).
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <charconv>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

constexpr const char* file_name = "bad.json";

// ---------------------------------------------------------------------------------------------
// A JSON tree for the subset scene_to_json writes (no string escapes), kept in document order.

struct Node {
    enum class Type { null, boolean, number, string, array, object };
    Type type = Type::null;
    std::string text;              // boolean/number token, string contents
    std::vector<std::string> keys; // object keys, parallel to items
    std::vector<Node> items;
};

class TreeParser {
public:
    explicit TreeParser(std::string_view text) : m_text(text) {}
    Node parse() {
        Node n = value();
        skip_space();
        EXPECT_EQ(m_pos, m_text.size()) << "trailing text in the test's own parse";
        return n;
    }

private:
    std::string_view m_text;
    std::size_t m_pos = 0;

    void skip_space() {
        while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos])))
            ++m_pos;
    }
    char peek() {
        skip_space();
        return m_pos < m_text.size() ? m_text[m_pos] : '\0';
    }
    void expect(char c) {
        EXPECT_EQ(peek(), c) << "at byte " << m_pos;
        ++m_pos;
    }
    std::string string_body() {
        expect('"');
        const std::size_t end = m_text.find('"', m_pos);
        std::string s(m_text.substr(m_pos, end - m_pos));
        EXPECT_EQ(s.find('\\'), std::string::npos) << "escapes are not needed for scenes";
        m_pos = end + 1;
        return s;
    }
    Node value() {
        Node n;
        const char c = peek();
        if (c == '{') {
            n.type = Node::Type::object;
            ++m_pos;
            while (peek() != '}') {
                n.keys.push_back(string_body());
                expect(':');
                n.items.push_back(value());
                if (peek() == ',') ++m_pos;
            }
            ++m_pos;
        } else if (c == '[') {
            n.type = Node::Type::array;
            ++m_pos;
            while (peek() != ']') {
                n.items.push_back(value());
                if (peek() == ',') ++m_pos;
            }
            ++m_pos;
        } else if (c == '"') {
            n.type = Node::Type::string;
            n.text = string_body();
        } else {
            const std::size_t end =
                std::min(m_text.find_first_of(",]} \n\t\r", m_pos), m_text.size());
            n.text = std::string(m_text.substr(m_pos, end - m_pos));
            m_pos = end;
            n.type = n.text == "null"                        ? Node::Type::null
                     : n.text == "true" || n.text == "false" ? Node::Type::boolean
                                                             : Node::Type::number;
        }
        return n;
    }
};

std::string serialize(const Node& n) {
    switch (n.type) {
    case Node::Type::null:
    case Node::Type::boolean:
    case Node::Type::number:
        return n.text;
    case Node::Type::string:
        return '"' + n.text + '"';
    case Node::Type::array: {
        std::string out = "[";
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            if (i > 0) out += ',';
            out += serialize(n.items[i]);
        }
        return out + "]";
    }
    case Node::Type::object: {
        std::string out = "{";
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            if (i > 0) out += ',';
            out += '"';
            out += n.keys[i];
            out += "\":";
            out += serialize(n.items[i]);
        }
        return out + "}";
    }
    }
    return {};
}

// Every node below the root with its JSON pointer, parents before children.
void for_each_path(const Node& n, const std::string& path,
                   const std::function<void(const std::string&, const Node&)>& visit) {
    for (std::size_t i = 0; i < n.items.size(); ++i) {
        const std::string child =
            path + "/" + (n.type == Node::Type::object ? n.keys[i] : std::to_string(i));
        visit(child, n.items[i]);
        for_each_path(n.items[i], child, visit);
    }
}

Node* find(Node& root, const std::string& path) {
    Node* n = &root;
    std::size_t pos = 1;
    while (pos <= path.size() && !path.empty()) {
        const std::size_t end = std::min(path.find('/', pos), path.size());
        const std::string part = path.substr(pos, end - pos);
        Node* next = nullptr;
        for (std::size_t i = 0; i < n->items.size(); ++i) {
            if (n->type == Node::Type::object ? n->keys[i] == part : std::to_string(i) == part)
                next = &n->items[i];
        }
        if (!next) return nullptr;
        n = next;
        pos = end + 1;
    }
    return n;
}

Node with_value(Node root, const std::string& path, const std::string& json_token) {
    Node* n = find(root, path);
    EXPECT_NE(n, nullptr) << path;
    if (n) *n = TreeParser(json_token).parse();
    return root;
}

Node without(Node root, const std::string& path) {
    const std::size_t slash = path.rfind('/');
    Node* parent = find(root, path.substr(0, slash));
    const std::string key = path.substr(slash + 1);
    for (std::size_t i = 0; parent && i < parent->keys.size(); ++i) {
        if (parent->keys[i] == key) {
            parent->keys.erase(parent->keys.begin() + static_cast<std::ptrdiff_t>(i));
            parent->items.erase(parent->items.begin() + static_cast<std::ptrdiff_t>(i));
            return root;
        }
    }
    ADD_FAILURE() << "no field " << path;
    return root;
}

// ---------------------------------------------------------------------------------------------
// Valid scenes to break: together they have every field and every kind of value.

mp::Scene hermite_trapezoid() {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::hermite;
    s.curve.points = {{1.5, -2.0}, {4.0, 3.25}, {9.0, 2.0}};
    s.curve.tangents = {{3.0, 1.0}, {2.0, -4.0}, {-1.0, 2.5}};
    s.motion.spans.front().kind = mp::ProfileKind::trapezoid;
    s.motion.spans.front().trapezoid = {0.25, 0.75, 4.0 / 3.0};
    s.motion.spans.front().derived = mp::TrapezoidParameter::v;
    s.motion.set_duration(2.5);
    s.motion.arc_length = {mp::ArcLengthMethod::table, 0.1};
    return s;
}

mp::Scene bezier_sine_constant() {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::bezier;
    s.curve.points = {{1.5, -2.0}, {2.0, 4.0}, {6.0, 5.0}, {9.0, 2.0}};
    s.motion.spans.front().kind = mp::ProfileKind::sine_constant;
    s.motion.spans.front().sine_constant = {0.3, 0.6};
    return s;
}

mp::Scene catmull_rom_sine() {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::catmull_rom;
    s.curve.points = {{1.5, -2.0}, {4.0, 3.25}, {9.0, 2.0}, {7.5, -4.0}};
    // Not used by this kind, but kept (and written) so that switching to hermite loses nothing.
    s.curve.tangents = {{0.5, 0.25}, {-1.0, 2.0}, {0.0, -3.0}, {4.0, 1.0}};
    s.curve.alpha = 1.0;
    s.motion.spans.front().kind = mp::ProfileKind::sine;
    return s;
}

std::vector<mp::Scene> base_scenes() {
    return {hermite_trapezoid(), bezier_sine_constant(), catmull_rom_sine()};
}

// These rows break version 1 files (one profile over the whole path, the format whose paths
// /motion/k1, /motion/duration ... they name): the scene written as version 1, by hand, since the
// writer writes version 2 (whose keys and spans are covered by keyed_scene_json_test.cpp).
std::string version_1_text(const mp::Scene& scene) {
    const mp::TimingFunction& timing = scene.motion.spans.front();
    std::string text = mp::scene_to_json(scene);
    const std::size_t motion = text.find("  \"motion\"");
    auto num = [](double x) {
        char buffer[32];
        return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
    };
    text = text.substr(0, motion);
    text.replace(text.find("\"version\": 2"), 12, "\"version\": 1");
    text += "  \"motion\": {\n    \"profile\": \"" + std::string(mp::to_string(timing.kind)) +
            "\",\n    \"k1\": " + num(timing.sine_constant.k1) +
            ",\n    \"k2\": " + num(timing.sine_constant.k2) +
            ",\n    \"t1\": " + num(timing.trapezoid.t1) +
            ",\n    \"t2\": " + num(timing.trapezoid.t2) +
            ",\n    \"v\": " + num(timing.trapezoid.v) + ",\n    \"derived\": \"" +
            std::string(mp::to_string(timing.derived)) +
            "\",\n    \"duration\": " + num(scene.motion.duration()) +
            ",\n    \"arc_length\": { \"method\": \"" +
            std::string(mp::to_string(scene.motion.arc_length.method)) +
            "\", \"resolution\": " + num(scene.motion.arc_length.resolution) + " }\n  }\n}\n";
    return text;
}

Node tree_of(const mp::Scene& scene) {
    const std::string text = version_1_text(scene);
    const mp::Expected<mp::Scene> back = mp::parse_scene(text, file_name);
    EXPECT_TRUE(back.has_value()) << (back ? "" : back.error().describe());
    return TreeParser(text).parse();
}

// ---------------------------------------------------------------------------------------------
// The one property every row checks.

// Fails the test unless `text` is refused with one single-line message naming the file, the
// field `field` (nullptr: any field) and a problem.
::testing::AssertionResult refused(std::string_view text, const char* field) {
    const mp::Expected<mp::Scene> scene = mp::parse_scene(text, file_name);
    if (scene) return ::testing::AssertionFailure() << "accepted";
    const mp::Error& e = scene.error();
    if (e.file != file_name) return ::testing::AssertionFailure() << "file is \"" << e.file << "\"";
    if (field && e.field != field)
        return ::testing::AssertionFailure() << "field is \"" << e.field << "\", expected \""
                                             << field << "\" (" << e.message << ")";
    if (e.message.empty() || e.message.find('\n') != std::string::npos)
        return ::testing::AssertionFailure() << "message is not one line: \"" << e.message << "\"";
    const std::string expected_text =
        std::string(file_name) + ": " + (e.field.empty() ? "" : e.field + ": ") + e.message;
    if (e.describe() != expected_text)
        return ::testing::AssertionFailure() << "describe() gives \"" << e.describe() << "\"";
    return ::testing::AssertionSuccess() << e.describe();
}

::testing::AssertionResult refused(const Node& tree, const char* field) {
    return refused(serialize(tree), field);
}

::testing::AssertionResult refused_at_one_of(const Node& tree,
                                             std::initializer_list<const char*> fields) {
    const mp::Expected<mp::Scene> scene = mp::parse_scene(serialize(tree), file_name);
    if (scene) return ::testing::AssertionFailure() << "accepted";
    for (const char* f : fields)
        if (scene.error().field == f) return refused(tree, f);
    return ::testing::AssertionFailure()
           << "field is \"" << scene.error().field << "\" (" << scene.error().message << ")";
}

// ---------------------------------------------------------------------------------------------

TEST(ReliabilityBadInput, TheBaseScenesAreValid) {
    for (const mp::Scene& scene : base_scenes()) {
        const Node tree = tree_of(scene);
        const mp::Expected<mp::Scene> back = mp::parse_scene(serialize(tree), file_name);
        ASSERT_TRUE(back.has_value()) << back.error().describe();
        EXPECT_EQ(*back, scene);
    }
}

TEST(ReliabilityBadInput, TruncatedAtEveryByte) {
    int cases = 0;
    for (const mp::Scene& scene : base_scenes()) {
        for (const std::string& text : {version_1_text(scene), serialize(tree_of(scene))}) {
            const std::size_t closing = text.rfind('}');
            for (std::size_t length = 0; length <= closing; ++length) {
                ASSERT_TRUE(refused(std::string_view(text).substr(0, length), nullptr))
                    << "cut at byte " << length << ": \"" << text.substr(0, length) << "\"";
                ++cases;
            }
        }
    }
    EXPECT_GT(cases, 1000);
    RecordProperty("cases", cases);
}

TEST(ReliabilityBadInput, WrongTypeAtEveryField) {
    const std::vector<std::pair<Node::Type, std::string>> replacements = {
        {Node::Type::null, "null"},  {Node::Type::boolean, "true"},
        {Node::Type::number, "0.5"}, {Node::Type::string, "\"text\""},
        {Node::Type::array, "[]"},   {Node::Type::object, "{}"},
    };
    int cases = 0;
    for (const mp::Scene& scene : base_scenes()) {
        const Node tree = tree_of(scene);
        for_each_path(tree, "", [&](const std::string& path, const Node& node) {
            for (const auto& [type, token] : replacements) {
                if (type == node.type) continue;
                EXPECT_TRUE(refused(with_value(tree, path, token), path.c_str()))
                    << path << " = " << token;
                ++cases;
            }
        });
    }
    EXPECT_GT(cases, 200);
    RecordProperty("cases", cases);
}

TEST(ReliabilityBadInput, UnknownFieldAtEveryLevel) {
    const Node tree = tree_of(hermite_trapezoid());
    for (const char* parent : {"", "/curve", "/motion", "/motion/arc_length"}) {
        Node broken = tree;
        Node* object = find(broken, parent);
        ASSERT_NE(object, nullptr);
        object->keys.push_back("colour");
        object->items.push_back(TreeParser("1").parse());
        const std::string path = std::string(parent) + "/colour";
        EXPECT_TRUE(refused(broken, path.c_str()));
    }
}

// Removing a required field names it; removing an optional one gives its documented default.
TEST(ReliabilityBadInput, MissingFields) {
    const Node hermite = tree_of(hermite_trapezoid());
    const Node bezier = tree_of(bezier_sine_constant());
    const Node catmull = tree_of(catmull_rom_sine());
    for (const char* path :
         {"/version", "/curve", "/curve/kind", "/curve/points", "/motion", "/motion/profile"}) {
        EXPECT_TRUE(refused(without(hermite, path), path)) << path;
        EXPECT_TRUE(refused(without(catmull, path), path)) << path;
    }
    EXPECT_TRUE(refused(without(hermite, "/curve/tangents"), "/curve/tangents"));
    EXPECT_TRUE(refused(without(bezier, "/motion/k1"), "/motion/k1"));
    EXPECT_TRUE(refused(without(bezier, "/motion/k2"), "/motion/k2"));

    // Optional: what the reader fills in.
    const mp::Scene defaults;
    auto read = [](const Node& tree) { return mp::parse_scene(serialize(tree), file_name); };
    auto alpha = read(without(catmull, "/curve/alpha"));
    ASSERT_TRUE(alpha.has_value()) << alpha.error().describe();
    EXPECT_EQ(alpha->curve.alpha, defaults.curve.alpha);
    auto duration = read(without(catmull, "/motion/duration"));
    ASSERT_TRUE(duration.has_value()) << duration.error().describe();
    EXPECT_EQ(duration->motion.duration(), defaults.motion.duration());
    auto arc = read(without(hermite, "/motion/arc_length"));
    ASSERT_TRUE(arc.has_value()) << arc.error().describe();
    EXPECT_EQ(arc->motion.arc_length, defaults.motion.arc_length);
    auto tangents = read(without(catmull, "/curve/tangents"));
    ASSERT_TRUE(tangents.has_value()) << tangents.error().describe();
    EXPECT_TRUE(tangents->curve.tangents.empty());
    // The trapezoid parameters of a sine-constant scene are not used: all may go at once.
    auto unused =
        read(without(without(without(without(bezier, "/motion/t1"), "/motion/t2"), "/motion/v"),
                     "/motion/derived"));
    ASSERT_TRUE(unused.has_value()) << unused.error().describe();
}

// A trapezoid needs two of t1, t2, v (eq. 15-17 derive the third) or all three (eq. 14).
TEST(ReliabilityBadInput, TrapezoidParametersTwoOfThree) {
    Node tree = without(tree_of(hermite_trapezoid()), "/motion/derived");
    for (const char* path : {"/motion/t1", "/motion/t2", "/motion/v"}) {
        const mp::Expected<mp::Scene> scene = mp::parse_scene(serialize(without(tree, path)));
        ASSERT_TRUE(scene.has_value()) << path << ": " << scene.error().describe();
        const mp::TrapezoidProfile& p = scene->motion.spans.front().trapezoid;
        EXPECT_NEAR(p.t1, 0.25, 1e-15) << path;
        EXPECT_NEAR(p.t2, 0.75, 1e-15) << path;
        EXPECT_NEAR(p.v, 4.0 / 3.0, 1e-15) << path;
        EXPECT_EQ(mp::to_string(scene->motion.spans.front().derived), std::string(path).substr(8));
    }
    const Node only_t1 = without(without(tree, "/motion/t2"), "/motion/v");
    EXPECT_TRUE(refused(only_t1, "/motion/t2"));
    EXPECT_TRUE(refused(without(only_t1, "/motion/t1"), "/motion/t1"));
}

struct DomainCase {
    const char* path;
    const char* token;
    bool valid; // the edge of the domain, which must still be accepted
};

// Every numeric field at and beyond the edges of its domain.
TEST(ReliabilityBadInput, NumbersOutsideTheirDomain) {
    const std::vector<DomainCase> cases = {
        {"/version", "3", false},
        {"/version", "0", false},
        {"/version", "-1", false},
        {"/version", "1.5", false},
        {"/version", "1e308", false},
        {"/version", "1e999", false},
        {"/curve/points/1/0", "1e308", false},
        {"/curve/points/1/0", "-1e308", false},
        {"/curve/points/1/1", "1e999", false},
        {"/curve/points/1/1", "-1e999", false},
        {"/curve/points/2/0", "1000000000000", true},
        {"/curve/points/2/0", "-1e12", true},
        {"/curve/points/2/0", "1.0000000000001e12", false},
        {"/curve/points/2/1", "-0.0", true},
        {"/curve/tangents/0/1", "1e308", false},
        {"/curve/tangents/2/0", "1e999", false},
        {"/curve/alpha", "-0.1", false},
        {"/curve/alpha", "1.0000001", false},
        {"/curve/alpha", "1e999", false},
        {"/curve/alpha", "0", true},
        {"/curve/alpha", "1", true},
        {"/motion/duration", "0", false},
        {"/motion/duration", "-0.0", false},
        {"/motion/duration", "-2", false},
        {"/motion/duration", "1000001", false},
        {"/motion/duration", "1e308", false},
        {"/motion/duration", "1e999", false},
        {"/motion/duration", "1e6", true},
        {"/motion/duration", "1e-300", false}, // below min_duration: speeds would overflow
        {"/motion/duration", "5e-324", false},
        {"/motion/duration", "0.000001", true},
        {"/motion/arc_length/resolution", "0", false},
        {"/motion/arc_length/resolution", "-0.05", false},
        {"/motion/arc_length/resolution", "0.00009", false},
        {"/motion/arc_length/resolution", "1.5", false},
        {"/motion/arc_length/resolution", "1e999", false},
        {"/motion/arc_length/resolution", "0.0001", true},
        {"/motion/arc_length/resolution", "1", true},
        {"/motion/k1", "-0.1", false},
        {"/motion/k1", "1e308", false},
        {"/motion/k2", "1.1", false},
        {"/motion/k2", "-1e999", false},
    };
    for (const mp::Scene& scene : base_scenes()) {
        Node tree = tree_of(scene);
        for (const DomainCase& c : cases) {
            if (!find(tree, c.path)) continue; // e.g. tangents of a scene that has none
            const Node changed = with_value(tree, c.path, c.token);
            if (c.valid) {
                const mp::Expected<mp::Scene> ok = mp::parse_scene(serialize(changed), file_name);
                EXPECT_TRUE(ok.has_value())
                    << c.path << " = " << c.token << ": " << (ok ? "" : ok.error().describe());
            } else {
                EXPECT_TRUE(refused(changed, c.path)) << c.path << " = " << c.token;
            }
        }
    }
}

TEST(ReliabilityBadInput, NegativeZeroIsKeptExactly) {
    const Node tree = with_value(tree_of(catmull_rom_sine()), "/curve/points/2/1", "-0.0");
    const mp::Expected<mp::Scene> scene = mp::parse_scene(serialize(tree), file_name);
    ASSERT_TRUE(scene.has_value()) << scene.error().describe();
    EXPECT_TRUE(std::signbit(scene->curve.points[2].y));
    const mp::Expected<mp::Scene> again = mp::parse_scene(mp::scene_to_json(*scene), file_name);
    ASSERT_TRUE(again.has_value());
    EXPECT_TRUE(std::signbit(again->curve.points[2].y)) << "-0.0 lost in the round trip";
}

// Constraints between fields: k1 <= k2 (eq. 4-12), eq. 14 and the ranges of eq. 15-17.
TEST(ReliabilityBadInput, MotionConstraintsBetweenFields) {
    const Node bezier = tree_of(bezier_sine_constant());
    EXPECT_TRUE(
        refused_at_one_of(with_value(with_value(bezier, "/motion/k1", "0.7"), "/motion/k2", "0.4"),
                          {"/motion/k1", "/motion/k2"}));

    const Node trapezoid = tree_of(hermite_trapezoid());
    // All three given but eq. 14 fails: v (1 + t2 - t1) / 2 = 1.5 * 1.5 / 2 != 1.
    EXPECT_TRUE(refused_at_one_of(with_value(trapezoid, "/motion/v", "1.5"),
                                  {"/motion/v", "/motion/t1", "/motion/t2"}));
    // t1 > t2, eq. 14 satisfied (v = 2 / (1 + 0.4 - 0.6)).
    EXPECT_TRUE(refused_at_one_of(
        with_value(with_value(with_value(trapezoid, "/motion/t1", "0.6"), "/motion/t2", "0.4"),
                   "/motion/v", "2.5"),
        {"/motion/v", "/motion/t1", "/motion/t2"}));
    // Peak speed outside [1, 2].
    EXPECT_TRUE(refused_at_one_of(
        with_value(with_value(with_value(trapezoid, "/motion/t1", "0"), "/motion/t2", "1"),
                   "/motion/v", "0.5"),
        {"/motion/v", "/motion/t1", "/motion/t2"}));

    // Two given, the derived third out of range.
    const Node two = without(trapezoid, "/motion/derived");
    struct Pair {
        const char* dropped;
        const char* a_path;
        const char* a;
        const char* b_path;
        const char* b;
    };
    for (const Pair& p : std::vector<Pair>{
             {"/motion/t2", "/motion/t1", "0.1", "/motion/v", "1"},   // eq. 16: t2 = 1.1
             {"/motion/t1", "/motion/t2", "0.1", "/motion/v", "1.2"}, // eq. 15: t1 < 0
             {"/motion/v", "/motion/t1", "0.5", "/motion/t2", "0.2"}, // eq. 17 with t1 > t2
             {"/motion/t1", "/motion/t2", "0.5", "/motion/v", "2.5"}, // v > 2
         }) {
        const Node broken =
            with_value(with_value(without(two, p.dropped), p.a_path, p.a), p.b_path, p.b);
        EXPECT_TRUE(refused_at_one_of(broken, {"/motion/v", "/motion/t1", "/motion/t2"}))
            << "without " << p.dropped << ", " << p.a_path << " = " << p.a << ", " << p.b_path
            << " = " << p.b;
    }
}

TEST(ReliabilityBadInput, NamesAndCounts) {
    const Node hermite = tree_of(hermite_trapezoid());
    EXPECT_TRUE(refused(with_value(hermite, "/curve/kind", "\"spline\""), "/curve/kind"));
    EXPECT_TRUE(refused(with_value(hermite, "/curve/kind", "\"\""), "/curve/kind"));
    EXPECT_TRUE(refused(with_value(hermite, "/motion/profile", "\"ease\""), "/motion/profile"));
    EXPECT_TRUE(refused(with_value(hermite, "/motion/arc_length/method", "\"fast\""),
                        "/motion/arc_length/method"));
    EXPECT_TRUE(refused(with_value(hermite, "/motion/derived", "\"k1\""), "/motion/derived"));
    // Tangents mismatched, both ways.
    EXPECT_TRUE(
        refused(with_value(hermite, "/curve/tangents", "[[1,0],[0,1]]"), "/curve/tangents"));
    EXPECT_TRUE(refused(with_value(hermite, "/curve/tangents", "[[1,0],[0,1],[1,1],[2,2]]"),
                        "/curve/tangents"));
    // A point of the wrong size.
    EXPECT_TRUE(refused(with_value(hermite, "/curve/points/1", "[1,2,3]"), "/curve/points/1"));
    EXPECT_TRUE(refused(with_value(hermite, "/curve/points/1", "[1]"), "/curve/points/1"));
    EXPECT_TRUE(refused(with_value(hermite, "/curve/points/1", "[]"), "/curve/points/1"));
    EXPECT_TRUE(refused(with_value(hermite, "/curve/points/0/0", "\"1\""), "/curve/points/0/0"));
    // Too few points for a file (the editor may hold them; a file must have a segment).
    const Node bezier = tree_of(bezier_sine_constant());
    EXPECT_TRUE(
        refused(with_value(bezier, "/curve/points", "[[0,0],[1,1],[2,0]]"), "/curve/points"));
    EXPECT_TRUE(refused(with_value(tree_of(catmull_rom_sine()), "/curve/points", "[[0,0]]"),
                        "/curve/points"));
    EXPECT_TRUE(
        refused(with_value(tree_of(catmull_rom_sine()), "/curve/points", "[]"), "/curve/points"));
}

std::string many_points(std::size_t count) {
    std::string out = "[";
    for (std::size_t i = 0; i < count; ++i)
        out += (i ? ",[" : "[") + std::to_string(i % 97) + ",1]";
    return out + "]";
}

TEST(ReliabilityBadInput, MoreThanMaxControlPoints) {
    const Node catmull = tree_of(catmull_rom_sine());
    const std::string over = many_points(mp::max_control_points + 1);
    EXPECT_TRUE(refused(with_value(catmull, "/curve/points", over), "/curve/points"));
    const Node hermite = tree_of(hermite_trapezoid());
    EXPECT_TRUE(refused(with_value(hermite, "/curve/tangents", over), "/curve/tangents"));
    // The limit itself is allowed.
    const std::string at_limit = many_points(mp::max_control_points);
    const mp::Expected<mp::Scene> ok =
        mp::parse_scene(serialize(with_value(catmull, "/curve/points", at_limit)), file_name);
    EXPECT_TRUE(ok.has_value()) << ok.error().describe();
}

TEST(ReliabilityBadInput, NotJson) {
    const std::vector<std::string> texts = {
        "",
        "   \n\t",
        "not json",
        "{",
        "}",
        "{\"version\": 1,}",
        "{'version': 1}",
        "{\"version\": NaN}",
        "{\"version\": Infinity}",
        "{\"version\": 1} trailing",
        "{\"version\": 1}{\"version\": 1}",
        "/* comment */ {\"version\": 1}",
        std::string("{\"version\": 1\0}", 15),
        "{\"version\": 1, \"curve\": {\"kind\": \"bez\xff\"}}",
        "{\"version\": 0x1}",
        "{\"version\": 01}",
        "{\"version\": .5}",
        "{\"version\": 1.}",
        "{\"version\": -}",
        "{\"version\": \"\\u12\"}",
    };
    for (const std::string& text : texts)
        EXPECT_TRUE(refused(text, "")) << "\"" << text << "\"";
    // Valid JSON that is not an object.
    for (const char* text : {"null", "42", "\"scene\"", "[]", "[{\"version\": 1}]", "true"})
        EXPECT_TRUE(refused(text, "")) << text;
}

// Nesting deep enough that recursive code exhausts the 8 MiB stack (serializing 100 000 nested
// arrays recursively did, at about 75 000 frames), well within the size limit. The front end
// refuses it at max_scene_json_depth, naming the path down to there (within the field given).
::testing::AssertionResult refused_as_too_deep(std::string_view text, std::string_view within) {
    const mp::Expected<mp::Scene> scene = mp::parse_scene(text, file_name);
    if (scene) return ::testing::AssertionFailure() << "accepted";
    const mp::Error& e = scene.error();
    if (e.field.compare(0, within.size(), within) != 0)
        return ::testing::AssertionFailure() << "field " << e.field << " not within " << within;
    if (e.message.find("nested deeper than 32 levels") == std::string::npos)
        return ::testing::AssertionFailure() << "message " << e.message;
    // The path is bounded by the limit, not by the input's depth.
    if (e.field.size() > within.size() + 4 * mp::max_scene_json_depth)
        return ::testing::AssertionFailure() << "a field of " << e.field.size() << " characters";
    return refused(text, nullptr);
}

TEST(ReliabilityBadInput, DeeplyNestedJson) {
    for (std::size_t depth : {1000u, 250000u}) {
        const std::string arrays = std::string(depth, '[') + std::string(depth, ']');
        EXPECT_TRUE(refused_as_too_deep(arrays, "")) << depth << " nested arrays";
        std::string objects;
        for (std::size_t i = 0; i < depth; ++i)
            objects += "{\"a\":";
        objects += '1';
        objects.append(depth, '}');
        EXPECT_TRUE(refused_as_too_deep(objects, "/a/a/a")) << depth << " nested objects";
        const std::string in_field = "{\"version\": 1, \"curve\": " + arrays + "}";
        EXPECT_TRUE(refused_as_too_deep(in_field, "/curve")) << depth << " nested arrays in /curve";
        const std::string in_point =
            "{\"version\": 1, \"curve\": {\"kind\": \"linear\", \"points\": [" + arrays + "]}}";
        EXPECT_TRUE(refused_as_too_deep(in_point, "/curve/points/0"))
            << depth << " nested arrays in a point";
    }
    // At the limit itself nesting is only a shape error of the reader.
    const std::string at_limit =
        std::string(mp::max_scene_json_depth, '[') + std::string(mp::max_scene_json_depth, ']');
    EXPECT_TRUE(refused(at_limit, ""));
}

TEST(ReliabilityBadInput, FilesNameTheirPath) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("motionpath-bad-input-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path missing = dir / "missing.json";
    const mp::Expected<mp::Scene> none = mp::read_scene_file(missing);
    ASSERT_FALSE(none.has_value());
    EXPECT_EQ(none.error().file, missing.string());
    EXPECT_FALSE(none.error().message.empty());

    const mp::Expected<mp::Scene> directory = mp::read_scene_file(dir);
    ASSERT_FALSE(directory.has_value());
    EXPECT_EQ(directory.error().file, dir.string());

    const fs::path bad = dir / "bad scene.json";
    std::ofstream(bad) << "{\"version\": 1, \"curve\": {\"kind\": \"linear\", \"points\": "
                          "[[0, 0], [1, 1e999]]}, \"motion\": {\"profile\": \"sine\"}}";
    const mp::Expected<mp::Scene> overflow = mp::read_scene_file(bad);
    ASSERT_FALSE(overflow.has_value());
    EXPECT_EQ(overflow.error().file, bad.string());
    EXPECT_EQ(overflow.error().field, "/curve/points/1/1");
    fs::remove_all(dir);
}

} // namespace
