// `motionpath sample` through the real binary: the CSV layout and shortest round-trip numbers,
// agreement with the library bit for bit, the options, and the exit codes and messages of bad input
// and usage.
#include "process_support.hpp"

#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace mp {
namespace {

using test::run_motionpath;
using test::source_path;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');)
        out.push_back(f);
    return out;
}

// The field must read back as exactly `x` and be no longer than the shortest %.<p>g text that
// does (the shortest round-trip form; fixed and exponent notation may differ in length by a few
// characters, so the bound is the %g text's length, which is at most that of the exponent form).
void expect_shortest_round_trip(const std::string& field, double x, int row) {
    EXPECT_EQ(std::strtod(field.c_str(), nullptr), x) << "row " << row << ": " << field;
    char buffer[40];
    int p = 1;
    for (; p < 17; ++p) {
        std::snprintf(buffer, sizeof buffer, "%.*g", p, x);
        if (std::strtod(buffer, nullptr) == x) break;
    }
    std::snprintf(buffer, sizeof buffer, "%.*g", p, x);
    // Significant digits of the field: its digits without leading zeros (and the exponent).
    std::string mantissa = field.substr(0, field.find('e'));
    std::size_t digits = 0;
    bool leading = true;
    for (char c : mantissa) {
        if (c < '0' || c > '9') continue;
        if (leading && c == '0') continue;
        leading = false;
        ++digits;
    }
    // Trailing zeros of an integer written in full ("1000") are not significant either.
    if (mantissa.find('.') == std::string::npos)
        while (digits > 1 && mantissa.size() > 1 && mantissa.back() == '0') {
            mantissa.pop_back();
            --digits;
        }
    EXPECT_LE(digits, static_cast<std::size_t>(p))
        << "row " << row << ": " << field << " vs " << buffer;
}

// Every row against the library's own motion, number by number: the text must read back as the
// library's double bitwise, in the shortest form that does.
void expect_rows_match(const std::string& csv, const Motion& motion, int steps) {
    const std::vector<std::string> rows = lines(csv);
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(steps) + 2);
    EXPECT_EQ(rows[0], "t,s,u,x,y,v");
    MotionStepper stepper(motion, steps);
    for (int i = 0; i <= steps; ++i) {
        const MotionSample m = stepper.next();
        const std::vector<std::string> f = fields(rows[static_cast<std::size_t>(i) + 1]);
        ASSERT_EQ(f.size(), 6u) << rows[static_cast<std::size_t>(i) + 1];
        expect_shortest_round_trip(f[0], m.t, i);
        expect_shortest_round_trip(f[1], m.s, i);
        expect_shortest_round_trip(f[2], m.param.global(), i);
        expect_shortest_round_trip(f[3], m.position.x, i);
        expect_shortest_round_trip(f[4], m.position.y, i);
        expect_shortest_round_trip(f[5], m.v, i);
    }
}

TEST(SampleCommand, DefaultIsAHundredStepsOfTheScene) {
    const std::string scene = source_path("assets/scenes/demo.json");
    const test::ProcessResult r = run_motionpath({"sample", scene});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const Motion motion(read_scene_file(scene).value());
    expect_rows_match(r.out, motion, 100);
    const std::vector<std::string> rows = lines(r.out);
    EXPECT_EQ(rows[1], "0,0,0,90,110,0");
    EXPECT_EQ(rows.back(), "1,1,5,730,470,0"); // the last point, exactly, at rest
}

TEST(SampleCommand, EveryCurveKindAndProfileAgreesWithTheLibrary) {
    for (const char* name : {"linear", "catmull-rom", "bezier", "hermite"}) {
        const std::string scene = source_path(std::string("assets/scenes/") + name + ".json");
        const test::ProcessResult r = run_motionpath({"sample", scene, "--steps", "37"});
        ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
        SCOPED_TRACE(name);
        expect_rows_match(r.out, Motion(read_scene_file(scene).value()), 37);
    }
}

TEST(SampleCommand, MethodAndResolutionOverrideTheScene) {
    const std::string scene = source_path("assets/scenes/bezier.json");
    const test::ProcessResult table =
        run_motionpath({"sample", scene, "--steps=20", "--method", "table", "--resolution=0.25"});
    ASSERT_EQ(table.exit_code, 0) << table.err;
    Scene s = read_scene_file(scene).value();
    s.motion.arc_length = {ArcLengthMethod::table, 0.25};
    expect_rows_match(table.out, Motion(s), 20);

    const test::ProcessResult exact = run_motionpath({"sample", scene, "--steps", "20"});
    ASSERT_EQ(exact.exit_code, 0);
    EXPECT_NE(table.out, exact.out) << "a coarse table moves the ball differently";
}

TEST(SampleCommand, OneStepIsTheTwoEnds) {
    const test::ProcessResult r =
        run_motionpath({"sample", source_path("assets/scenes/linear.json"), "--steps", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "t,s,u,x,y,v\n0,0,0,80,120,0\n1,1,4,720,220,0\n");
}

TEST(SampleCommand, HelpGoesToStdout) {
    const test::ProcessResult r = run_motionpath({"sample", "--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("usage: motionpath sample SCENE"), std::string::npos);
    EXPECT_EQ(r.err, "");
}

struct UsageCase {
    std::vector<std::string> args;
    std::string message; // expected on stderr after "motionpath sample: "
};

TEST(SampleCommand, UsageErrorsExitTwoWithAClearMessage) {
    const std::string scene = source_path("assets/scenes/demo.json");
    const std::vector<UsageCase> cases{
        {{}, "missing the SCENE file"},
        {{scene, scene}, "too many arguments: '" + scene + "'"},
        {{scene, "--steps"}, "--steps: needs a value"},
        {{scene, "--steps="}, "--steps: needs a value"},
        {{scene, "--steps", "abc"},
         "--steps: 'abc' is not a whole number (expected 1 to 10000000)"},
        {{scene, "--steps", "1.5"}, "--steps: '1.5' is not a whole number"},
        {{scene, "--steps", "0"}, "--steps: 0 is out of range (expected 1 to 10000000)"},
        {{scene, "--steps", "-3"}, "--steps: -3 is out of range"},
        {{scene, "--steps", "10000001"}, "--steps: 10000001 is out of range"},
        {{scene, "--steps", "99999999999999999999"},
         "--steps: 99999999999999999999 is out of range"},
        {{scene, "--steps", "5", "--steps", "6"}, "--steps: given more than once"},
        {{scene, "--method", "simpson"},
         "--method: unknown method 'simpson' (expected exact or table)"},
        {{scene, "--resolution", "0"}, "--resolution: 0 is out of range (expected 0.0001 to 1)"},
        {{scene, "--resolution", "fine"}, "--resolution: 'fine' is not a number"},
        {{scene, "--resolution", "nan"}, "--resolution: nan is out of range"},
        {{scene, "--verbose"},
         "--verbose: unknown option (expected --steps, --fps, --method, --resolution, --help)"},
        {{scene, "--help=yes"}, "--help: takes no value"},
    };
    for (const UsageCase& c : cases) {
        std::vector<std::string> args{"sample"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const test::ProcessResult r = run_motionpath(args);
        SCOPED_TRACE(c.message);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.out, "") << "nothing on stdout for a usage error";
        EXPECT_EQ(r.err.rfind("motionpath sample: " + c.message, 0), 0u) << r.err;
        EXPECT_NE(r.err.find("usage: motionpath sample SCENE"), std::string::npos) << r.err;
    }
}

TEST(SampleCommand, BadScenesExitTwoNamingFileFieldAndProblem) {
    const std::string bad = source_path("tests/data/bad_scenes/k1_greater_than_k2.json");
    const test::ProcessResult r = run_motionpath({"sample", bad});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "motionpath sample: " + bad +
                         ": /motion/k1: must be <= k2 (0.3), got 0.9; valid k1 is in [0, 0.3]\n");

    const std::string json = source_path("tests/data/bad_scenes/not_json.json");
    const test::ProcessResult j = run_motionpath({"sample", json});
    EXPECT_EQ(j.exit_code, 2);
    EXPECT_NE(j.err.find(json + ": not valid JSON: parse error at line 1, column 50"),
              std::string::npos)
        << j.err;

    const test::ProcessResult missing = run_motionpath({"sample", "/nonexistent/scene.json"});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_EQ(missing.err, "motionpath sample: /nonexistent/scene.json: cannot open: No such file "
                           "or directory\n");
}

} // namespace
} // namespace mp
