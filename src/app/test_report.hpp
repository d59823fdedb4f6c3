// The editor's test hook (issue 12): with MOTIONPATH_TEST_REPORT=FILE in the environment, the
// editor appends one line to FILE after every processed frame, so an end-to-end test can send real
// input and then wait until the editor has processed a frame after it, instead of sleeping:
//
//   frame=42 keys=3 buttons=4 mouse=512,300 revision=7 dirty=1 points=3 selected=2 dragging=0
//   playing=0 t=0.250000 modal=0 asking=0 motion_keys=2 dots=0 ghosts=0 shown_frame=0
//   map=300.000000,640.000000,1.250000000 chart=1,0,20.000,260.000,905.000 ball=310.5,200
//   view=300,200,1.25 canvas=280,20,900,600 status=Added point 2 .
//
// keys and buttons count the key and mouse-button RELEASES GLFW has delivered (a release is the
// end of a tap or a click); mouse is the pointer in window coordinates as GLFW last reported it;
// dragging is 1 while a canvas gesture, a timeline drag or a graph drag is under way; motion_keys
// is the motion's key count; dots and ghosts count what the spacing display and the onion skin
// drew, shown_frame is the frame they are around, map=ox,oy,k maps scene to window pixels (x_w = ox
// + k x, y_w = oy - k y), chart=shown,span,x0,x1,y is where the spacing chart was drawn (a place l
// within the span at x0 + l (x1 - x0)); dragging counts a chart drag too; ball (scene units), view
// (centre, pixels per unit) and canvas (origin and size in window pixels) place the canvas's
// pixels; the rest is read through the Editor's public accessors; status is the last status-bar
// message (printable, without newlines), and the line ends with " ." so a reader can tell a
// complete line from one still being written. Off (no file, no callbacks) when the variable is
// unset.
#pragma once

#include <cstdio>
#include <string>

struct GLFWwindow;

namespace mp {
class Editor;
}

namespace mp::app {

class TestReport {
public:
    // Reads MOTIONPATH_TEST_REPORT; inactive when it is unset or empty, or the file cannot be
    // opened (then a message goes to stderr: a test asked for the hook and must not wait blind).
    TestReport();
    ~TestReport();
    TestReport(const TestReport&) = delete;
    TestReport& operator=(const TestReport&) = delete;

    bool active() const { return m_file != nullptr; }
    // Installs counting key, mouse-button and cursor callbacks that chain to the ones already
    // installed. Call after KeyLatch::install and BEFORE ImGui_ImplGlfw_InitForOpenGL, which
    // chains to these in turn.
    void install(GLFWwindow* window);
    // Appends the line for `frame` (flushed at once).
    void after_frame(int frame, Editor& editor);

private:
    std::FILE* m_file = nullptr;
};

} // namespace mp::app
