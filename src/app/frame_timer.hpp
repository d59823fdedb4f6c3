// Per-frame timing for the --frames N --report-frame-time mode: CPU time of the main thread
// (our code plus the GL driver's work on it), CPU time of the whole process (llvmpipe rasterizes
// on worker threads, so this is the machine's real cost of a frame) and wall time.
#pragma once

#include <iosfwd>
#include <vector>

namespace mp::app {

class FrameTimer {
public:
    void begin();
    // Ends a frame; `ui_done` marks when the editor's UI and motion work ended (the rest is
    // rendering), as a thread-CPU reading taken by mark_ui_done().
    void mark_ui_done();
    void end();
    // Prints count, mean and p95 of each measure, in ms per frame. The first `warm_up` frames
    // (shader compilation, font upload, first fit) are left out.
    void report(std::ostream& out, int warm_up) const;

private:
    struct Sample {
        double thread_ms = 0.0, ui_ms = 0.0, process_ms = 0.0, wall_ms = 0.0;
    };
    std::vector<Sample> m_samples;
    double m_thread0 = 0.0, m_ui = 0.0, m_process0 = 0.0, m_wall0 = 0.0;
};

} // namespace mp::app
