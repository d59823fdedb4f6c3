// The motion as CSV samples: the one writer behind `motionpath sample` and the editor's
// File > Export. Numbers in the shortest round-trip form (format_number.hpp), so every value reads
// back as the same double. Writes to the caller's stream; no file I/O here.
#pragma once

#include "format_number.hpp"

#include <iosfwd>
#include <span>
#include <string_view>
#include <vector>

namespace mp {

class Motion;

// Rows of numbers as CSV text, built in a reused buffer and handed to `out` in blocks of about
// 64 KiB: memory stays flat however many rows are written, and the stream sees few, large writes.
// Cost per number: one format_number_to (shortest round trip, shortest_decimal.hpp), no allocation.
class CsvWriter {
public:
    explicit CsvWriter(std::ostream& out);
    ~CsvWriter(); // flush()
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    // `text` followed by a newline, as given (a header such as "t,s,u,x,y,v").
    void line(std::string_view text);
    // The values separated by commas, then a newline. At most max_columns values (asserted).
    void row(std::span<const double> values);
    // Hands the buffered text to the stream (it is not flushed itself).
    void flush();

    static constexpr std::size_t max_columns = 64;

private:
    std::ostream* m_out;
    std::vector<char> m_buffer; // capacity fixed at construction
    std::size_t m_used = 0;
};

// The header "t,s,u,x,y,v" and steps + 1 rows at t = i / steps (the last exactly 1, the paper's
// steps 1-5 as MotionStepper takes them): t, s (normalized distance), U (the global curve
// parameter), x, y, v (normalized ds/dt). steps >= 1 (asserted). The caller checks `out` for
// errors.
//   Editor File > Export:  std::ostringstream csv; write_sample_csv(motion, 200, csv);
//                          write_file_atomically(path, csv.str());
// threads > 1 computes and formats blocks of rows on that many worker threads while the calling
// thread writes finished blocks in order (the text is the same for any thread count); memory is
// a fixed number of blocks per thread, whatever the row count. `motion` must not change meanwhile.
void write_sample_csv(const Motion& motion, int steps, std::ostream& out, int threads = 1);

// One row per frame: the header "frame,seconds,t,s,u,x,y,v", frame n at n / fps seconds
// (frame_time, computed from n, never accumulated), n = 0 .. floor(duration fps). fps > 0.
void write_frame_csv(const Motion& motion, double fps, std::ostream& out);

} // namespace mp
