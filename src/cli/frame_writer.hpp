// Encodes and writes PNG frames on background threads, so the render thread only renders and
// reads pixels back: PNG encoding is off its critical path. A bounded queue keeps memory flat
// (the render thread waits when the encoders fall behind) and pixel buffers are recycled.
#pragma once

#include <core/expected.hpp>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace mp::cli {

class FrameWriter {
public:
    // threads: encoder threads (clamped to >= 1). max_queued: frames waiting to be encoded before
    // submit() blocks (clamped to >= 1).
    FrameWriter(int threads, int max_queued);
    // Waits for queued frames (as finish()) and joins the threads.
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // A pixel buffer to fill (recycled from encoded frames when one is free; empty otherwise).
    std::vector<std::uint8_t> take_buffer();

    // Queues an RGBA8 top-row-first frame to be written to `path` with write_png_atomically.
    // Blocks while max_queued frames wait. After a failure, frames are dropped unwritten.
    // Precondition: rgba.size() == width * height * 4.
    void submit(std::filesystem::path path, int width, int height, std::vector<std::uint8_t> rgba);

    // True once any frame failed (the render loop can stop early).
    bool failed() const;

    // Waits until every frame submitted so far is written or dropped; returns the first error
    // (it stays reported: a writer that failed keeps dropping frames until destroyed).
    Status finish();

    // Frames written successfully so far, in completion order (for clean-up after a failure).
    std::vector<std::filesystem::path> written() const;

private:
    struct Job {
        std::filesystem::path path;
        int width = 0, height = 0;
        std::vector<std::uint8_t> rgba;
    };
    void work();

    mutable std::mutex m_mutex;
    std::condition_variable m_job_ready; // workers wait for jobs or the stop flag
    std::condition_variable m_job_taken; // submit() waits for queue room, finish() for idle
    std::deque<Job> m_queue;
    std::vector<std::vector<std::uint8_t>> m_free_buffers;
    std::vector<std::filesystem::path> m_written;
    std::optional<Error> m_error;
    std::size_t m_max_queued;
    int m_busy = 0;
    bool m_stopping = false;
    std::vector<std::thread> m_threads;
};

} // namespace mp::cli
