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

# e2e_init: makes E2E_TMP, a scratch dir removed at exit (kept when E2E_KEEP is set), with a
# private XDG state dir so no recovery copy or recent-files list of the user's is touched.
e2e_init() {
    E2E_TMP=$(mktemp -d)
    export XDG_STATE_HOME="$E2E_TMP/state"
    trap e2e_cleanup EXIT
}

# e2e_start BINARY ARGS...: starts the editor, waits for its window and sets E2E_PID, E2E_WIN,
# E2E_W, E2E_H (window size).
e2e_start() {
    "$@" >"$E2E_TMP/editor.log" 2>&1 &
    E2E_PID=$!
    E2E_WIN=$(timeout 20 xdotool search --sync --onlyvisible --pid "$E2E_PID" --name motionpath |
        head -n 1)
    [ -n "$E2E_WIN" ] || e2e_fail "the editor window did not appear"
    eval "$(xdotool getwindowgeometry --shell "$E2E_WIN")"
    E2E_W=$WIDTH
    E2E_H=$HEIGHT
    E2E_X=$X
    E2E_Y=$Y
    xdotool windowfocus "$E2E_WIN" 2>/dev/null || true
    sleep 0.8 # the first frames: fonts, shaders, layout
}

e2e_cleanup() {
    if [ -n "${E2E_PID:-}" ] && kill -0 "$E2E_PID" 2>/dev/null; then kill "$E2E_PID" 2>/dev/null || true; fi
    [ -n "${E2E_TMP:-}" ] && [ -z "${E2E_KEEP:-}" ] && rm -rf "$E2E_TMP"
    return 0
}

e2e_fail() {
    echo "FAIL: $*" >&2
    if [ -n "${E2E_WIN:-}" ] && [ -n "${E2E_TMP:-}" ]; then
        import -window "$E2E_WIN" "$E2E_TMP/failure.png" 2>/dev/null || true
        [ -n "${E2E_KEEP:-}" ] && echo "kept: $E2E_TMP" >&2
    fi
    [ -n "${E2E_TMP:-}" ] && [ -f "$E2E_TMP/editor.log" ] && sed 's/^/editor: /' "$E2E_TMP/editor.log" >&2
    exit 1
}

# Window-relative pixel from fractions of the window: e2e_at 0.3 0.5 -> "384 400".
e2e_at() { python3 -c "print(round($1 * $E2E_W), round($2 * $E2E_H))"; }

e2e_click() { # x y (window pixels)
    xdotool mousemove --window "$E2E_WIN" "$1" "$2"
    sleep 0.15
    xdotool click 1
    sleep 0.25
}

e2e_drag() { # x0 y0 x1 y1 (window pixels), in small steps like a hand
    local i steps=8
    xdotool mousemove --window "$E2E_WIN" "$1" "$2"
    sleep 0.15
    xdotool mousedown 1
    sleep 0.1
    for i in $(seq 1 $steps); do
        xdotool mousemove --window "$E2E_WIN" $(($1 + ($3 - $1) * i / steps)) $(($2 + ($4 - $2) * i / steps))
        sleep 0.05
    done
    sleep 0.1
    xdotool mouseup 1
    sleep 0.25
}

e2e_key() { xdotool key --clearmodifiers "$@"; sleep 0.3; }

e2e_shot() { import -window "$E2E_WIN" "$1"; }

# e2e_count PNG X Y W H COLOUR: pixels within 8% of COLOUR (#rrggbb) in the rectangle.
e2e_count() {
    convert "$1" -crop "$4x$5+$2+$3" +repage -alpha off -fuzz 8% -fill black +opaque "$6" \
        -fill white -opaque "$6" -colorspace gray -format '%[fx:round(mean*w*h)]' info:
}

# e2e_wait_file PATH SECONDS
e2e_wait_file() {
    local i
    for i in $(seq 1 $(($2 * 10))); do
        [ -s "$1" ] && return 0
        sleep 0.1
    done
    e2e_fail "$1 was not written within $2 s"
}

# e2e_wait_exit SECONDS: the editor process ends with status 0.
e2e_wait_exit() {
    local i
    for i in $(seq 1 $(($1 * 10))); do
        if ! kill -0 "$E2E_PID" 2>/dev/null; then
            wait "$E2E_PID" || e2e_fail "the editor exited with status $?"
            E2E_PID=
            return 0
        fi
        sleep 0.1
    done
    e2e_fail "the editor did not quit within $1 s"
}
