// The scene reader's front end (issue 12): what a hostile text can make the reader do before any
// JSON tree exists. Trailing NUL + garbage and duplicate keys are refused with their position;
// huge or deep structures are refused at a fixed limit instead of becoming a gigabyte tree;
// messages quote at most 80 characters of the input and never carry a raw control character.
#include "core/message_text.hpp"
#include "core/scene_json.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

constexpr const char* valid_scene = R"({"version": 1,
 "curve": {"kind": "linear", "points": [[0, 0], [1, 1]]},
 "motion": {"profile": "sine"}})";

mp::Error refusal(std::string_view text) {
    const mp::Expected<mp::Scene> s = mp::parse_scene(text, "hostile.json");
    EXPECT_FALSE(s.has_value()) << "accepted";
    return s ? mp::Error{} : s.error();
}

bool printable(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f) return false;
    return true;
}

TEST(SceneFrontEnd, TheBaseSceneParses) {
    EXPECT_TRUE(mp::parse_scene(valid_scene, "ok.json"));
    // Trailing white space stays allowed.
    EXPECT_TRUE(mp::parse_scene(std::string(valid_scene) + " \n\t\r\n", "ok.json"));
}

TEST(SceneFrontEnd, NulByteAndGarbageAfterTheSceneAreRefusedWithThePosition) {
    std::string text = valid_scene; // 3 lines; the NUL goes right after the closing brace
    const std::size_t offset = text.size();
    text += '\0';
    text += "garbage{]";
    const mp::Error e = refusal(text);
    EXPECT_NE(e.message.find("NUL byte"), std::string::npos) << e.message;
    const std::size_t last_line = std::string(valid_scene).rfind('\n');
    const std::string column = std::to_string(offset - last_line);
    EXPECT_NE(e.message.find("line 3, column " + column + " (byte " + std::to_string(offset)),
              std::string::npos)
        << e.message;
    // A NUL alone at the end, too: nothing may follow the scene but white space.
    EXPECT_NE(refusal(std::string(valid_scene) + '\0').message.find("NUL byte"), std::string::npos);
}

TEST(SceneFrontEnd, DuplicateKeysAreRefusedWithTheirPath) {
    const mp::Error top = refusal(R"({"version": 1, "version": 1, "curve": {}, "motion": {}})");
    EXPECT_EQ(top.field, "/version");
    EXPECT_NE(top.message.find("twice"), std::string::npos) << top.message;
    const mp::Error inner = refusal(R"({"version": 1,
 "curve": {"kind": "linear", "points": [[0, 0], [1, 1]], "kind": "bezier"},
 "motion": {"profile": "sine"}})");
    EXPECT_EQ(inner.field, "/curve/kind");
    const mp::Error deep = refusal(R"({"version": 1,
 "curve": {"kind": "linear", "points": [[0, 0], [1, 1]]},
 "motion": {"profile": "sine", "arc_length": {"method": "exact", "method": "table"}}})");
    EXPECT_EQ(deep.field, "/motion/arc_length/method");
    // The same key in two different objects is fine.
    EXPECT_TRUE(mp::parse_scene(R"({"version": 1,
 "curve": {"kind": "linear", "points": [[0, 0], [1, 1]]},
 "motion": {"profile": "sine", "arc_length": {"method": "exact"}}})"));
}

TEST(SceneFrontEnd, MillionsOfEmptyArraysStopAtTheValueLimit) {
    // {"version":1,"x":[[],[],...]}: refused at the limit, not after building the tree.
    std::string text = "{\"version\": 1, \"x\": [";
    const std::size_t n = mp::max_scene_json_values + 10;
    text.reserve(text.size() + 3 * n);
    for (std::size_t i = 0; i < n; ++i)
        text += i == 0 ? "[]" : ",[]";
    text += "]}";
    const mp::Error e = refusal(text);
    EXPECT_NE(e.message.find("more than " + std::to_string(mp::max_scene_json_values)),
              std::string::npos)
        << e.message;
    EXPECT_EQ(e.field.rfind("/x/", 0), 0u) << e.field;
}

TEST(SceneFrontEnd, LargestValidSceneIsWithinTheValueLimit) {
    // 100 000 Hermite points and tangents: 6 values each, plus the rest of the scene.
    std::string points, tangents;
    for (std::size_t i = 0; i < mp::max_control_points; ++i) {
        if (i > 0) points += ',';
        points += '[';
        points += std::to_string(i);
        points += ", ";
        points += std::to_string(i % 13);
        points += ']';
        tangents += i > 0 ? ",[1, 0]" : "[1, 0]";
    }
    const std::string text = R"({"version": 1, "curve": {"kind": "hermite", "points": [)" + points +
                             R"(], "tangents": [)" + tangents +
                             R"(]}, "motion": {"profile": "sine"}})";
    const mp::Expected<mp::Scene> s = mp::parse_scene(text, "largest.json");
    ASSERT_TRUE(s) << s.error().describe();
    EXPECT_EQ(s->curve.points.size(), mp::max_control_points);
}

TEST(SceneFrontEnd, HugeStringsAreQuotedShortWithTheirLength) {
    const std::string kind(20'000'000, 'k');
    const mp::Error e = refusal(R"({"version": 1, "curve": {"kind": ")" + kind + R"("}})");
    EXPECT_LT(e.describe().size(), 400u) << e.describe().substr(0, 400);
    EXPECT_NE(e.message.find("...\" (20000000 bytes)"), std::string::npos)
        << e.message.substr(0, 300);
    EXPECT_NE(e.message.find("longer than the limit of 1024 bytes"), std::string::npos);
    // A 10 MB unknown key: the same.
    const std::string key(10'000'000, 'q');
    const mp::Error k = refusal(R"({"version": 1, ")" + key + R"(": 1})");
    EXPECT_LT(k.describe().size(), 400u);
    // An unterminated one as well.
    const mp::Error open = refusal(R"({"version": 1, "curve": {"kind": ")" + kind);
    EXPECT_LT(open.describe().size(), 400u);
    // A 20 MB number: refused by its length before strtod() reads it (three passes of 20 MB of
    // digits took 3.5 s), quoted short.
    const mp::Error number = refusal(R"({"version": )" + std::string(20'000'000, '9') + "}");
    EXPECT_LT(number.describe().size(), 400u) << number.describe().substr(0, 400);
    EXPECT_NE(number.message.find("longer than the limit of 100 characters"), std::string::npos)
        << number.message.substr(0, 300);
    // 100 characters are still a number (1e99, an unsupported version).
    const mp::Error hundred = refusal(R"({"version": 1)" + std::string(99, '0') + "}");
    EXPECT_NE(hundred.message.find("unsupported version 1e+99"), std::string::npos)
        << hundred.message;
}

TEST(SceneFrontEnd, ControlCharactersInKeysAndValuesAreEscaped) {
    // "ki\u001b[31mnd" colours a terminal when printed raw.
    const mp::Error key = refusal(R"({"version": 1, "ki\u001b[31mnd": 1})");
    EXPECT_TRUE(printable(key.describe())) << key.describe();
    EXPECT_NE(key.field.find("ki\\u001b[31mnd"), std::string::npos) << key.field;
    const mp::Error newline = refusal(R"({"version": 1,
 "curve": {"kind": "line\nar", "points": [[0, 0], [1, 1]]}, "motion": {"profile": "sine"}})");
    EXPECT_TRUE(printable(newline.describe())) << newline.describe();
    EXPECT_NE(newline.message.find("line\\nar"), std::string::npos) << newline.message;
}

TEST(MessageText, QuotesAtMostEightyCharactersAndEscapes) {
    EXPECT_EQ(mp::quoted_text("abc"), "\"abc\"");
    EXPECT_EQ(mp::quoted_text(std::string(80, 'x')), "\"" + std::string(80, 'x') + "\"");
    EXPECT_EQ(mp::quoted_text(std::string(81, 'x')),
              "\"" + std::string(80, 'x') + "...\" (81 bytes)");
    EXPECT_EQ(mp::printable_text("a\x1b[0m\tb\n"), "a\\u001b[0m\\tb\\n");
    EXPECT_EQ(mp::printable_text("caf\xc3\xa9 \xff\xfe"), "caf\xc3\xa9 \\xff\\xfe");
    // An overlong encoding and a lone surrogate are not UTF-8.
    EXPECT_EQ(mp::printable_text("\xc0\xaf"), "\\xc0\\xaf");
    EXPECT_EQ(mp::printable_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");
    // A two-byte character is not cut in half at the limit.
    EXPECT_EQ(mp::quoted_text("\xc3\xa9\xc3\xa9", 3), "\"\xc3\xa9...\" (4 bytes)");
}

} // namespace
