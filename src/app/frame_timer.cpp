#include "frame_timer.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <ostream>

namespace mp::app {

namespace {

double now_ms(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Stats {
    double mean = 0.0, p95 = 0.0, max = 0.0;
};

Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    for (double x : v) s.mean += x;
    s.mean /= static_cast<double>(v.size());
    std::sort(v.begin(), v.end());
    s.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
    s.max = v.back();
    return s;
}

} // namespace

void FrameTimer::begin() {
    m_thread0 = now_ms(CLOCK_THREAD_CPUTIME_ID);
    m_process0 = now_ms(CLOCK_PROCESS_CPUTIME_ID);
    m_wall0 = now_ms(CLOCK_MONOTONIC);
    m_ui = m_thread0;
}

void FrameTimer::mark_ui_done() { m_ui = now_ms(CLOCK_THREAD_CPUTIME_ID); }

void FrameTimer::end() {
    Sample s;
    s.thread_ms = now_ms(CLOCK_THREAD_CPUTIME_ID) - m_thread0;
    s.ui_ms = m_ui - m_thread0;
    s.process_ms = now_ms(CLOCK_PROCESS_CPUTIME_ID) - m_process0;
    s.wall_ms = now_ms(CLOCK_MONOTONIC) - m_wall0;
    m_samples.push_back(s);
}

void FrameTimer::report(std::ostream& out, int warm_up) const {
    const std::size_t skip =
        std::min(m_samples.size(), static_cast<std::size_t>(std::max(warm_up, 0)));
    std::vector<double> thread, ui, process, wall;
    for (std::size_t i = skip; i < m_samples.size(); ++i) {
        thread.push_back(m_samples[i].thread_ms);
        ui.push_back(m_samples[i].ui_ms);
        process.push_back(m_samples[i].process_ms);
        wall.push_back(m_samples[i].wall_ms);
    }
    char line[160];
    std::snprintf(line, sizeof line, "frames measured: %zu (after %zu warm-up)\n", thread.size(),
                  skip);
    out << line;
    out << "measure (ms/frame)            mean      p95      max\n";
    const struct {
        const char* name;
        Stats s;
    } rows[] = {{"ui + motion (main thread CPU)", stats(ui)},
                {"frame (main thread CPU)", stats(thread)},
                {"frame (process CPU)", stats(process)},
                {"frame (wall)", stats(wall)}};
    for (const auto& r : rows) {
        std::snprintf(line, sizeof line, "%-29s %8.3f %8.3f %8.3f\n", r.name, r.s.mean, r.s.p95,
                      r.s.max);
        out << line;
    }
}

} // namespace mp::app
