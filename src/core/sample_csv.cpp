#include "sample_csv.hpp"

#include "motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace mp {

namespace {

constexpr std::size_t block_size = std::size_t{1} << 16;

// One CSV row at `p`: the values in the shortest round-trip form, separated by commas, then a
// newline. Needs values.size() * (format_number_max_chars + 1) + 1 characters of room.
char* put_row(char* p, std::span<const double> values) {
    for (const double v : values) {
        p = format_number_to(p, v);
        *p++ = ',';
    }
    if (values.empty()) ++p;
    p[-1] = '\n';
    return p;
}

} // namespace

CsvWriter::CsvWriter(std::ostream& out) : m_out(&out) {
    // Room for one more full row beyond a block, so a row never has to check for space mid-way.
    m_buffer.resize(block_size + max_columns * (format_number_max_chars + 1) + 1);
}

CsvWriter::~CsvWriter() {
    flush();
}

void CsvWriter::flush() {
    if (m_used > 0) m_out->write(m_buffer.data(), static_cast<std::streamsize>(m_used));
    m_used = 0;
}

void CsvWriter::line(std::string_view text) {
    flush();
    m_out->write(text.data(), static_cast<std::streamsize>(text.size()));
    m_out->put('\n');
}

void CsvWriter::row(std::span<const double> values) {
    assert(values.size() <= max_columns && "CsvWriter::row: too many columns");
    char* const p = put_row(m_buffer.data() + m_used, values);
    m_used = static_cast<std::size_t>(p - m_buffer.data());
    if (m_used >= block_size) flush();
}

namespace {

constexpr std::string_view sample_header = "t,s,u,x,y,v";

// The most characters one row of the sample table takes: six numbers, their commas and newline.
constexpr std::size_t sample_row_max_chars = 6 * (format_number_max_chars + 1);

// A block's text: formatted straight into a buffer sized once for a full block (never shrunk, so
// after the first blocks no thread allocates or zero-fills again), `used` bytes of it valid.
struct BlockText {
    std::vector<char> chars;
    std::size_t used = 0;
};

// Rows first .. last - 1 of the sample table, as the text of `text` (replacing what was there).
// Row i is at t = i / steps, the last exactly at 1 (MotionStepper's rule). Each number goes
// straight from format_number_to into the block: no per-row temporary, no copy.
void format_sample_rows(const Motion& motion, int steps, int first, int last, BlockText& text) {
    const std::size_t room = static_cast<std::size_t>(last - first) * sample_row_max_chars;
    if (text.chars.size() < room) text.chars.resize(room);
    char* const begin = text.chars.data();
    char* p = begin;
    for (int i = first; i < last; ++i) {
        const double t = i == steps ? 1.0 : static_cast<double>(i) / steps;
        const MotionSample m = motion.at(t);
        const double values[6] = {m.t, m.s, m.param.global(), m.position.x, m.position.y, m.v};
        p = put_row(p, values);
    }
    text.used = static_cast<std::size_t>(p - begin);
}

void write_block(std::ostream& out, const BlockText& text) {
    out.write(text.chars.data(), static_cast<std::streamsize>(text.used));
}

// Blocks of rows computed by `workers` threads, block b by worker b % workers, each into one of
// its own two buffers, and written in order by the caller's thread.
class ParallelSampleWriter {
public:
    static constexpr int rows_per_block = 4096;

    ParallelSampleWriter(const Motion& motion, int steps, int workers)
        : m_motion(motion), m_steps(steps), m_workers(workers),
          m_blocks((steps + 1 + rows_per_block - 1) / rows_per_block),
          m_slots(static_cast<std::size_t>(2 * workers)) {}

    void run(std::ostream& out) {
        std::vector<std::thread> threads;
        threads.reserve(static_cast<std::size_t>(m_workers));
        for (int w = 0; w < m_workers; ++w)
            threads.emplace_back([this, w] { work(w); });
        for (int b = 0; b < m_blocks; ++b) {
            Slot& slot = slot_of(b);
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return slot.ready_block == b; });
            lock.unlock();
            if (out) write_block(out, slot.text);
            lock.lock();
            slot.ready_block = -1;
            // Once the stream fails (a closed pipe, a full disk) the workers stop at their next
            // block; the caller sees the failure on the stream.
            if (!out) m_stopped = true;
            lock.unlock();
            m_changed.notify_all();
            if (!out) break;
        }
        for (std::thread& t : threads)
            t.join();
    }

private:
    struct Slot {
        BlockText text;
        int ready_block = -1; // the block whose rows `text` holds, -1 while free
    };
    Slot& slot_of(int block) { return m_slots[static_cast<std::size_t>(block % (2 * m_workers))]; }

    void work(int worker) {
        BlockText text;
        for (int b = worker; b < m_blocks; b += m_workers) {
            {
                std::lock_guard lock(m_mutex);
                if (m_stopped) return;
            }
            const int first = b * rows_per_block;
            const int last = std::min(first + rows_per_block, m_steps + 1);
            format_sample_rows(m_motion, m_steps, first, last, text);
            Slot& slot = slot_of(b);
            std::unique_lock lock(m_mutex);
            // Slot b % (2 workers) last held block b - 2 workers, which must be written first.
            m_changed.wait(lock, [&] { return slot.ready_block == -1 || m_stopped; });
            if (m_stopped) return;
            std::swap(slot.text, text); // the worker goes on in the slot's old buffer
            slot.ready_block = b;
            lock.unlock();
            m_changed.notify_all();
        }
    }

    const Motion& m_motion;
    int m_steps;
    int m_workers;
    int m_blocks;
    std::vector<Slot> m_slots;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_stopped = false;
};

} // namespace

void write_sample_csv(const Motion& motion, int steps, std::ostream& out, int threads) {
    assert(steps >= 1 && "write_sample_csv needs at least one step");
    out.write(sample_header.data(), static_cast<std::streamsize>(sample_header.size()));
    out.put('\n');
    if (threads > 1 && steps >= ParallelSampleWriter::rows_per_block) {
        ParallelSampleWriter(motion, steps, threads).run(out);
        return;
    }
    BlockText text;
    for (int first = 0; first <= steps && out; first += ParallelSampleWriter::rows_per_block) {
        format_sample_rows(motion, steps, first,
                           std::min(first + ParallelSampleWriter::rows_per_block, steps + 1), text);
        write_block(out, text);
    }
}

void write_frame_csv(const Motion& motion, double fps, std::ostream& out) {
    assert(fps > 0.0);
    CsvWriter csv(out);
    csv.line("frame,seconds,t,s,u,x,y,v");
    const double d = motion.duration();
    const long last = last_frame_of(d, fps);
    for (long n = 0; n <= last; ++n) {
        const double seconds = frame_time(n, fps);
        const MotionSample m = motion.at(std::min(seconds / d, 1.0));
        const double row[] = {static_cast<double>(n), seconds,      m.t,          m.s,
                              m.param.global(),       m.position.x, m.position.y, m.v};
        csv.row(row);
    }
}

} // namespace mp
