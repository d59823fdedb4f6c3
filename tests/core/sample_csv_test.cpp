// The shared CSV writer and the char-buffer number formatter: the same text as format_number,
// rows that read back bitwise, the same output for any thread count, and writes to the stream
// in bounded blocks (memory that does not grow with the row count).
#include "core/format_number.hpp"
#include "core/motion.hpp"
#include "core/sample_csv.hpp"
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace mp {
namespace {

TEST(FormatNumberTo, MatchesTheDocumentedForms) {
    const auto text = [](double x) {
        char buffer[format_number_max_chars];
        return std::string(buffer, format_number_to(buffer, x));
    };
    EXPECT_EQ(text(0.3), "0.3");
    EXPECT_EQ(text(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(text(1e12), "1000000000000");
    EXPECT_EQ(text(0.0001), "0.0001");
    EXPECT_EQ(text(1e-300), "1e-300");
    EXPECT_EQ(text(-0.0), "-0");
    EXPECT_EQ(text(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(text(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(text(std::numeric_limits<double>::quiet_NaN()), "nan");
    // The longest forms fit the documented bound.
    EXPECT_EQ(text(-DBL_MIN), "-2.2250738585072014e-308");
    EXPECT_EQ(text(-DBL_MAX), "-1.7976931348623157e+308");
    EXPECT_LE(text(-DBL_MIN).size(), format_number_max_chars);
}

TEST(FormatNumberTo, AgreesWithFormatNumberAndRoundTrips) {
    std::vector<double> values{5e-324,
                               1.5e-7,
                               1.2345678901234567e-7,
                               123456789012345678.0,
                               12345678901234567890.0,
                               1e21,
                               266.76949439872135};
    for (int k = -30; k <= 30; ++k)
        values.push_back(std::ldexp(0.7391, k) * (k % 2 == 0 ? 1.0 : -1.0));
    for (double x : values) {
        char buffer[format_number_max_chars];
        const std::string text(buffer, format_number_to(buffer, x));
        EXPECT_EQ(text, format_number(x));
        EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
    }
}

// Records the size of every write the writer makes.
class RecordingBuffer : public std::streambuf {
public:
    std::string text;
    std::size_t largest_write = 0;

protected:
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        text.append(s, static_cast<std::size_t>(n));
        largest_write = std::max(largest_write, static_cast<std::size_t>(n));
        return n;
    }
    int_type overflow(int_type c) override {
        text.push_back(static_cast<char>(c));
        return traits_type::not_eof(c);
    }
};

TEST(CsvWriter, RowsReadBackBitwiseAndLeaveInBoundedBlocks) {
    RecordingBuffer sink;
    std::ostream out(&sink);
    const int rows = 50000; // about 2 MB of text
    {
        CsvWriter csv(out);
        csv.line("a,b,c");
        for (int i = 0; i < rows; ++i) {
            const double values[3] = {i / 7.0, -std::sqrt(i + 0.5), 1e-300 * i};
            csv.row(values);
        }
        csv.row({});
    }
    EXPECT_GT(sink.text.size(), std::size_t{1} << 20);
    // Nothing near the whole text is ever held: blocks of 64 KiB plus at most one row.
    EXPECT_LE(sink.largest_write, (std::size_t{1} << 16) + CsvWriter::max_columns * 25);
    std::istringstream in(sink.text);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "a,b,c");
    for (int i = 0; i < rows; ++i) {
        ASSERT_TRUE(std::getline(in, line));
        char* p = line.data();
        EXPECT_EQ(std::strtod(p, &p), i / 7.0) << line;
        ASSERT_EQ(*p++, ',');
        EXPECT_EQ(std::strtod(p, &p), -std::sqrt(i + 0.5)) << line;
        ASSERT_EQ(*p++, ',');
        EXPECT_EQ(std::strtod(p, &p), 1e-300 * i) << line;
        EXPECT_EQ(*p, '\0');
    }
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "") << "an empty row is an empty line";
    EXPECT_FALSE(std::getline(in, line));
}

Scene demo_scene() {
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    scene.curve.points = {{90, 110}, {300, 500}, {500, 100}, {730, 470}};
    return scene;
}

TEST(SampleCsv, RowsAreTheStepperSamplesForAnyThreadCount) {
    const Motion motion(demo_scene());
    const int steps = 20000; // several blocks of rows
    std::ostringstream one;
    write_sample_csv(motion, steps, one, 1);
    std::istringstream in(one.str());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "t,s,u,x,y,v");
    MotionStepper stepper(motion, steps);
    int count = 0;
    while (std::getline(in, line)) {
        ASSERT_FALSE(stepper.done());
        const MotionSample m = stepper.next();
        char* p = line.data();
        for (double expected : {m.t, m.s, m.param.global(), m.position.x, m.position.y, m.v}) {
            EXPECT_EQ(std::strtod(p, &p), expected) << "row " << count << ": " << line;
            ++p; // ',' or the end
        }
        ++count;
    }
    EXPECT_EQ(count, steps + 1);
    for (int threads : {2, 3, 8}) {
        std::ostringstream many;
        write_sample_csv(motion, steps, many, threads);
        EXPECT_EQ(many.str(), one.str()) << threads << " threads";
    }
}

// A stream that fails after `limit` bytes, like a pipe whose reader went away.
class FailingBuffer : public std::streambuf {
public:
    explicit FailingBuffer(std::size_t limit) : m_limit(limit) {}
    std::size_t written = 0;

protected:
    std::streamsize xsputn(const char*, std::streamsize n) override {
        if (written + static_cast<std::size_t>(n) > m_limit) return 0;
        written += static_cast<std::size_t>(n);
        return n;
    }
    int_type overflow(int_type c) override {
        if (written + 1 > m_limit) return traits_type::eof();
        ++written;
        return traits_type::not_eof(c);
    }

private:
    std::size_t m_limit;
};

TEST(SampleCsv, StopsWhenTheStreamFails) {
    const Motion motion(demo_scene());
    for (int threads : {1, 2}) {
        FailingBuffer sink(100000);
        std::ostream out(&sink);
        write_sample_csv(motion, 1000000, out, threads); // returns: no worker waits forever
        EXPECT_FALSE(out) << threads << " threads";
        EXPECT_LE(sink.written, 100000u);
    }
}

TEST(SampleCsv, OneStepIsTheTwoEnds) {
    const Motion motion(demo_scene());
    std::ostringstream out;
    write_sample_csv(motion, 1, out, 4);
    EXPECT_EQ(out.str(), "t,s,u,x,y,v\n0,0,0,90,110,0\n1,1,3,730,470,0\n");
}

} // namespace
} // namespace mp
