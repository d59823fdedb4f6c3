// Per-frame timing for the --frames N --report-frame-time mode. Each frame is split into phases
// by mark() calls; for each phase the main thread's CPU time is recorded (our code plus the GL
// driver's work on that thread), and for the whole frame also the process CPU time (llvmpipe
// rasterizes on worker threads, so this is the machine's real cost of a frame) and wall time.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace mp::app {

class FrameTimer {
public:
    void begin();
    // Ends the phase that started at begin() or the previous mark(). Call the same marks, in the
    // same order, every frame.
    void mark(const char* phase);
    void end();
    // Prints mean, p95 and max of each measure in ms per frame, leaving out the first `warm_up`
    // frames (shader compilation, font upload, the first fit).
    void report(std::ostream& out, int warm_up) const;

private:
    struct Frame {
        std::vector<double> phase_ms;
        double thread_ms = 0.0, process_ms = 0.0, wall_ms = 0.0;
    };
    std::vector<std::string> m_phase_names;
    std::vector<Frame> m_frames;
    Frame m_current;
    double m_thread0 = 0.0, m_last = 0.0, m_process0 = 0.0, m_wall0 = 0.0;
};

} // namespace mp::app
