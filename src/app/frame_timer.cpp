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
    for (double x : v)
        s.mean += x;
    s.mean /= static_cast<double>(v.size());
    std::sort(v.begin(), v.end());
    s.p95 =
        v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
    s.max = v.back();
    return s;
}

} // namespace

void FrameTimer::begin() {
    m_current = {};
    m_thread0 = m_last = now_ms(CLOCK_THREAD_CPUTIME_ID);
    m_process0 = now_ms(CLOCK_PROCESS_CPUTIME_ID);
    m_wall0 = now_ms(CLOCK_MONOTONIC);
}

void FrameTimer::mark(const char* phase) {
    const double t = now_ms(CLOCK_THREAD_CPUTIME_ID);
    if (m_frames.empty() && m_current.phase_ms.size() == m_phase_names.size())
        m_phase_names.emplace_back(phase);
    m_current.phase_ms.push_back(t - m_last);
    m_last = t;
}

void FrameTimer::end() {
    m_current.thread_ms = now_ms(CLOCK_THREAD_CPUTIME_ID) - m_thread0;
    m_current.process_ms = now_ms(CLOCK_PROCESS_CPUTIME_ID) - m_process0;
    m_current.wall_ms = now_ms(CLOCK_MONOTONIC) - m_wall0;
    m_frames.push_back(std::move(m_current));
}

void FrameTimer::report(std::ostream& out, int warm_up) const {
    const std::size_t skip =
        std::min(m_frames.size(), static_cast<std::size_t>(std::max(warm_up, 0)));
    char line[160];
    std::snprintf(line, sizeof line, "frames measured: %zu (after %zu warm-up)\n",
                  m_frames.size() - skip, skip);
    out << line << "measure (ms/frame)                       mean      p95      max\n";
    auto row = [&](const std::string& name, auto get) {
        std::vector<double> v;
        for (std::size_t i = skip; i < m_frames.size(); ++i)
            v.push_back(get(m_frames[i]));
        const Stats s = stats(std::move(v));
        std::snprintf(line, sizeof line, "%-40s %8.3f %8.3f %8.3f\n", name.c_str(), s.mean, s.p95,
                      s.max);
        out << line;
    };
    for (std::size_t p = 0; p < m_phase_names.size(); ++p)
        row("  " + m_phase_names[p] + " (main thread CPU)",
            [p](const Frame& f) { return p < f.phase_ms.size() ? f.phase_ms[p] : 0.0; });
    row("frame (main thread CPU)", [](const Frame& f) { return f.thread_ms; });
    row("frame (process CPU, all threads)", [](const Frame& f) { return f.process_ms; });
    row("frame (wall)", [](const Frame& f) { return f.wall_ms; });
}

} // namespace mp::app
