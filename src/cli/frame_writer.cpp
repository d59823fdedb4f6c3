#include "frame_writer.hpp"

#include "png_writer.hpp"

#include <algorithm>
#include <cassert>
#include <exception>
#include <string>

namespace mp::cli {

FrameWriter::FrameWriter(int threads, int max_queued)
    : m_max_queued(static_cast<std::size_t>(std::max(max_queued, 1))) {
    const int n = std::max(threads, 1);
    m_threads.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        m_threads.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    (void)finish();
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_job_ready.notify_all();
    for (std::thread& t : m_threads)
        t.join();
}

std::vector<std::uint8_t> FrameWriter::take_buffer() {
    std::lock_guard lock(m_mutex);
    if (m_free_buffers.empty()) return {};
    std::vector<std::uint8_t> b = std::move(m_free_buffers.back());
    m_free_buffers.pop_back();
    return b;
}

void FrameWriter::submit(std::filesystem::path path, int width, int height,
                         std::vector<std::uint8_t> rgba) {
    assert(rgba.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4 &&
           "FrameWriter::submit: buffer size does not match width * height * 4");
    std::unique_lock lock(m_mutex);
    assert(!m_stopping && "FrameWriter::submit after the writer stopped");
    m_job_taken.wait(lock, [this] { return m_queue.size() < m_max_queued || m_error; });
    if (m_error) {
        m_free_buffers.push_back(std::move(rgba));
        return;
    }
    m_queue.push_back(Job{std::move(path), width, height, std::move(rgba)});
    lock.unlock();
    m_job_ready.notify_one();
}

bool FrameWriter::failed() const {
    std::lock_guard lock(m_mutex);
    return m_error.has_value();
}

Status FrameWriter::finish() {
    std::unique_lock lock(m_mutex);
    m_job_taken.wait(lock, [this] { return m_queue.empty() && m_busy == 0; });
    if (m_error) return *m_error;
    return Status::ok();
}

std::vector<std::filesystem::path> FrameWriter::written() const {
    std::lock_guard lock(m_mutex);
    return m_written;
}

void FrameWriter::work() {
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_job_ready.wait(lock, [this] { return !m_queue.empty() || m_stopping; });
        if (m_queue.empty()) return; // stopping and nothing left
        Job job = std::move(m_queue.front());
        m_queue.pop_front();
        ++m_busy;
        const bool skip = m_error.has_value();
        lock.unlock();
        m_job_taken.notify_all();

        Status status = Status::ok();
        // An exception must not leave a worker thread (that would terminate the process); out
        // of memory while encoding becomes this frame's error instead.
        try {
            if (!skip)
                status = write_png_atomically(job.path, RgbaView{job.width, job.height, job.rgba});
        } catch (const std::exception& e) {
            status = Error{job.path.string(), "", std::string("encoding failed: ") + e.what()};
        }

        lock.lock();
        --m_busy;
        if (!skip && status)
            m_written.push_back(std::move(job.path));
        else if (!skip && !m_error)
            m_error = status.error();
        m_free_buffers.push_back(std::move(job.rgba));
        m_job_taken.notify_all();
    }
}

} // namespace mp::cli
