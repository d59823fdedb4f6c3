# Helpers for the editor's end-to-end tests: start `motionpath` under the X display that
# `scripts/dev test` provides, drive it with xdotool, read pixels back with ImageMagick.
# Sourced by the *_e2e.sh scripts; they run with `set -euo pipefail`.

# ctest's SKIP_RETURN_CODE: no display, or a tool missing.
e2e_skip_code=77

e2e_require() {
    if [ -z "${DISPLAY:-}" ] || ! xdpyinfo >/dev/null 2>&1; then
        echo "SKIP: no X display (scripts/dev test starts Xvfb)"
        exit $e2e_skip_code
    fi
    local tool
    for tool in xdotool import convert python3; do
        command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed"; exit $e2e_skip_code; }
    done
}

# Timing: nothing here waits a fixed time for the editor. The editor runs with the test hook
# MOTIONPATH_TEST_REPORT (src/app/test_report.hpp): after every processed frame it appends a line
# "frame=N keys=K buttons=B mouse=X,Y revision=R ... status=TEXT ." to $E2E_REPORT. Every action
# below sends real X input with xdotool, then waits until the report shows the editor has received
# that input (the release counts, the pointer position) and has processed frames after it. The
# only clock is E2E_GUARD (seconds, default 60): the longest any one wait may take before the test
# fails as hung; on a loaded machine waits take longer, never fail sooner.
E2E_GUARD=${E2E_GUARD:-60}

# e2e_init: makes E2E_TMP, a scratch dir removed at exit (kept when E2E_KEEP is set; with
# E2E_KEEP=failed only when the test fails), with a
# private XDG state dir so no recovery copy or recent-files list of the user's is touched, and the
# report file of the test hook.
e2e_init() {
    E2E_TMP=$(mktemp -d)
    export XDG_STATE_HOME="$E2E_TMP/state"
    E2E_REPORT="$E2E_TMP/report.txt"
    export MOTIONPATH_TEST_REPORT="$E2E_REPORT"
    : >"$E2E_REPORT"
    trap e2e_cleanup EXIT
}

# e2e_line: the last complete report line (empty before the first frame).
e2e_line() { awk '/ \.$/ { l = $0 } END { print l }' "$E2E_REPORT" 2>/dev/null; }

# e2e_field NAME: NAME's value in the last complete report line.
e2e_field() {
    e2e_line | awk -v k="$1" '{
        for (i = 1; i <= NF; i++) if (index($i, k "=") == 1) { print substr($i, length(k) + 2); exit }
    }'
}

# e2e_status: the last status-bar message.
e2e_status() { e2e_line | sed -e 's/^.* status=//' -e 's/ \.$//'; }

# e2e_until DESCRIPTION COMMAND...: polls COMMAND until it succeeds; fails when the editor died
# or after E2E_GUARD seconds.
e2e_until() {
    local what=$1 start=$SECONDS
    shift
    until "$@"; do
        if [ -n "${E2E_PID:-}" ] && ! kill -0 "$E2E_PID" 2>/dev/null; then
            e2e_fail "the editor exited while waiting for $what"
        fi
        [ $((SECONDS - start)) -lt "$E2E_GUARD" ] || e2e_fail "no $what within $E2E_GUARD s"
        sleep 0.02
    done
}

# e2e_check NAME OP VALUE: the report's NAME compares with VALUE (numbers; OP is an awk operator).
e2e_check() {
    local v
    v=$(e2e_field "$1")
    [ -n "$v" ] && awk -v a="$v" -v b="$3" "BEGIN { exit !(a $2 b) }"
}

# e2e_wait NAME OP VALUE: waits until e2e_check NAME OP VALUE holds.
e2e_wait() { e2e_until "$1 $2 $3" e2e_check "$@"; }

# e2e_frames N: waits until the editor has processed N more frames (idle, it draws at least ten
# a second).
e2e_frames() {
    local f
    f=$(e2e_field frame)
    e2e_wait frame '>=' $((${f:-0} + $1))
}

# e2e_xdo ARGS...: xdotool; when it fails the test fails with the editor's log and the report (not
# with a bare X error from `set -e`).
e2e_xdo() {
    xdotool "$@" 2>"$E2E_TMP/xdotool.err" && return 0
    local why
    why=$(head -c 300 "$E2E_TMP/xdotool.err" | tr '\n' ' ')
    if [ -n "${E2E_PID:-}" ] && ! kill -0 "$E2E_PID" 2>/dev/null; then
        e2e_fail "the editor exited (xdotool $*: $why)"
    fi
    e2e_fail "xdotool $* failed: $why"
}

e2e_mouse_at() { [ "$(e2e_field mouse)" = "$1,$2" ]; }

xdpyinfo_quiet() { xdpyinfo >/dev/null 2>&1; }

e2e_started_or_exited() {
    ! kill -0 "$E2E_PID" 2>/dev/null || [ -n "$(e2e_line)" ]
}

e2e_find_window() {
    E2E_WIN=$(xdotool search --onlyvisible --pid "$E2E_PID" --name motionpath 2>/dev/null |
        head -n 1) || true
    [ -n "$E2E_WIN" ]
}

e2e_window_geometry() {
    local g
    g=$(xdotool getwindowgeometry --shell "$E2E_WIN" 2>/dev/null) || return 1
    eval "$g"
    [ -n "${WIDTH:-}" ]
}

# e2e_start BINARY ARGS...: starts the editor, waits for its window and its first frames, and sets
# E2E_PID, E2E_WIN, E2E_W, E2E_H (window size).
e2e_start() {
    local attempt
    for attempt in 1 2 3; do
        : >"$E2E_REPORT"
        "$@" >"$E2E_TMP/editor.log" 2>&1 &
        E2E_PID=$!
        # An X server starved of CPU may refuse a connection; that is the machine, not the
        # editor: wait until the display answers again and start over (at most three times).
        e2e_until "the editor's first frame or its exit" e2e_started_or_exited
        kill -0 "$E2E_PID" 2>/dev/null && break
        grep -q "Failed to open display" "$E2E_TMP/editor.log" || break
        echo "note: the X display refused the editor (attempt $attempt); starting again" >&2
        e2e_until "the X display" xdpyinfo_quiet
    done
    # Polled rather than `search --sync`: xdotool aborts the whole search with BadWindow when any
    # window on the display vanishes while it looks (GLFW's short-lived helper windows do).
    E2E_WIN=
    e2e_until "the editor window" e2e_find_window
    e2e_until "the window geometry" e2e_window_geometry
    E2E_W=$WIDTH
    E2E_H=$HEIGHT
    E2E_X=$X
    E2E_Y=$Y
    xdotool windowfocus "$E2E_WIN" 2>/dev/null || true
    e2e_wait frame '>=' 3 # fonts, shaders, layout, the first fit of the view
}

e2e_cleanup() {
    if [ -n "${E2E_PID:-}" ] && kill -0 "$E2E_PID" 2>/dev/null; then kill "$E2E_PID" 2>/dev/null || true; fi
    local keep=${E2E_KEEP:-}
    [ "$keep" = failed ] && { [ -n "${E2E_FAILED:-}" ] || keep=; }
    [ -n "${E2E_TMP:-}" ] && [ -z "$keep" ] && rm -rf "$E2E_TMP"
    return 0
}

e2e_fail() {
    echo "FAIL: $*" >&2
    E2E_FAILED=1
    if [ -n "${E2E_W:-}" ] && [ -n "${E2E_TMP:-}" ]; then
        timeout 20 import -window root -crop "${E2E_W}x${E2E_H}+${E2E_X}+${E2E_Y}" +repage \
            "$E2E_TMP/failure.png" 2>/dev/null || true
    fi
    [ -n "${E2E_KEEP:-}" ] && [ -n "${E2E_TMP:-}" ] && echo "kept: $E2E_TMP" >&2
    if [ -n "${E2E_REPORT:-}" ] && [ -f "$E2E_REPORT" ]; then
        echo "last report line: $(e2e_line)" >&2
    fi
    [ -n "${E2E_TMP:-}" ] && [ -f "$E2E_TMP/editor.log" ] && sed 's/^/editor: /' "$E2E_TMP/editor.log" >&2
    exit 1
}

# Window-relative pixel from fractions of the window: e2e_at 0.3 0.5 -> "384 400".
e2e_at() { python3 -c "print(round($1 * $E2E_W), round($2 * $E2E_H))"; }

# e2e_move X Y: the pointer to window pixel (X, Y), once the editor has processed a frame with it
# there (the report's position is the one GLFW gave before that frame's ImGui::NewFrame).
# Screen coordinates, not `--window`: under load xdotool has reported BadWindow for the editor's
# live window, so no action depends on the window id after start-up.
e2e_move() {
    e2e_xdo mousemove $((E2E_X + $1)) $((E2E_Y + $2))
    e2e_until "the pointer at $1,$2" e2e_mouse_at "$1" "$2"
}

e2e_click() { # x y (window pixels)
    local b
    e2e_move "$1" "$2"
    b=$(e2e_field buttons)
    e2e_xdo click 1
    e2e_wait buttons '>=' $((b + 1))
    # A fast click arrives within one event poll: ImGui sees the button down in the frame that
    # counted the release, and up (the click's end) in the next one.
    e2e_frames 1
}

e2e_drag() { # x0 y0 x1 y1 (window pixels), in small steps like a hand
    local i b steps=8
    e2e_move "$1" "$2"
    b=$(e2e_field buttons)
    e2e_xdo mousedown 1
    e2e_wait dragging '==' 1 # the press started a gesture (a drag of a point or the pen)
    for i in $(seq 1 $steps); do
        e2e_move $(($1 + ($3 - $1) * i / steps)) $(($2 + ($4 - $2) * i / steps))
    done
    e2e_xdo mouseup 1
    e2e_wait buttons '>=' $((b + 1))
    e2e_wait dragging '==' 0
}

# e2e_send_keys KEYS...: sends the keys and waits until the editor has received every release
# and finished the frame that did.
e2e_send_keys() {
    local k n=0 arg
    for arg in "$@"; do
        n=$((n + $(printf '%s' "$arg" | tr -cd '+' | wc -c) + 1))
    done
    k=$(e2e_field keys)
    e2e_xdo key --clearmodifiers "$@"
    e2e_wait keys '>=' $((k + n))
}

# e2e_key KEYS...: xdotool key names or chords ("ctrl+s"); waits until every key of them has been
# released in the editor and one more frame has passed (the key latch holds a tap down for the
# frame that received it; what the shortcut opens appears in the next).
e2e_key() {
    e2e_send_keys "$@"
    e2e_frames 1
}

# e2e_shot PNG: the window as the editor last drew it (a frame is finished before the shot).
# The editor's rectangle of the root window: `import -window ID` falls back to asking for a mouse
# click (and waits forever) when it cannot use the window id.
e2e_shot() {
    e2e_frames 1
    timeout 60 import -window root -crop "${E2E_W}x${E2E_H}+${E2E_X}+${E2E_Y}" +repage "$1" \
        2>"$E2E_TMP/import.err" || e2e_fail "import failed: $(head -c 300 "$E2E_TMP/import.err")"
}

# e2e_count PNG X Y W H COLOUR: pixels within 8% of COLOUR (#rrggbb) in the rectangle.
e2e_count() {
    convert "$1" -crop "$4x$5+$2+$3" +repage -alpha off -fuzz 8% -fill black +opaque "$6" \
        -fill white -opaque "$6" -colorspace gray -format '%[fx:round(mean*w*h)]' info:
}

# e2e_graph_handles PNG HEIGHT_PERCENT: the timing handles on the graphs as "x y" window-pixel
# lines, left to right: blobs (>= 20 px) of the handle colour (#5ae6aa, velocity_plot.hpp) in the
# right-hand panel (the graphs, from 55% of the width), top HEIGHT_PERCENT of the window.
e2e_graph_handles() {
    local x0=$((E2E_W * 55 / 100)) w=$((E2E_W * 45 / 100)) h=$((E2E_H * $2 / 100))
    convert "$1" -crop "${w}x${h}+${x0}+0" +repage -alpha off -fuzz 4% \
        -fill black +opaque '#5ae6aa' -fill white -opaque '#5ae6aa' \
        -define connected-components:verbose=true -define connected-components:area-threshold=20 \
        -connected-components 8 null: 2>/dev/null | python3 -c '
import sys
x0 = int(sys.argv[1])
blobs = []
for line in sys.stdin.read().splitlines()[1:]:
    f = line.split()
    if len(f) >= 5 and f[-1] == "srgb(255,255,255)":
        x, y = map(float, f[2].split(","))
        blobs.append((round(x) + x0, round(y)))
for x, y in sorted(blobs):
    print(x, y)
' "$x0"
}

e2e_file_written() { [ -s "$1" ]; }

# e2e_wait_file PATH: the file exists and is not empty.
e2e_wait_file() { e2e_until "$1 written" e2e_file_written "$1"; }

# e2e_quit_with KEYS...: sends keys that end the editor (Ctrl+Q on a saved scene) and waits for
# its clean exit (it may quit before the keys' releases arrive, so those are not awaited).
e2e_quit_with() {
    xdotool key --clearmodifiers "$@"
    e2e_wait_exit
}

# e2e_wait_exit: the editor process ends with status 0.
e2e_wait_exit() {
    local pid=$E2E_PID
    E2E_PID= # its exit is what is awaited here, not a failure
    local start=$SECONDS
    while kill -0 "$pid" 2>/dev/null; do
        [ $((SECONDS - start)) -lt "$E2E_GUARD" ] || { E2E_PID=$pid; e2e_fail "the editor did not quit"; }
        sleep 0.02
    done
    wait "$pid" || e2e_fail "the editor exited with status $?"
}
