#!/usr/bin/env bash
# Makes the pictures of docs/user-guide.md from the real editor: starts motionpath under Xvfb
# (its own display unless DISPLAY works), builds each curve kind with xdotool clicks and drags as
# a user would, plays each motion profile, and writes cropped, palette-reduced PNGs (each well
# under 150 KB) to docs/images/.
#   usage: tests/e2e/screenshots.sh [MOTIONPATH_BINARY] [OUTPUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"

bin=${1:-$root/build/release/motionpath}
out=${2:-$root/docs/images}
[ -x "$bin" ] || { echo "no editor at $bin (build it first)" >&2; exit 2; }
mkdir -p "$out"

xvfb_pid=
if [ -z "${DISPLAY:-}" ] || ! xdpyinfo >/dev/null 2>&1; then
    for n in $(seq 140 160); do
        [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] && continue
        Xvfb ":$n" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
        xvfb_pid=$!
        export DISPLAY=":$n"
        for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
        break
    done
fi
e2e_require
work=$(mktemp -d)
finish() {
    e2e_cleanup
    rm -rf "$work"
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
    return 0
}
trap finish EXIT

# save NAME [CROP [EXTRA]]: the window (or a crop WxH+X+Y of it) as docs/images/NAME.png; EXTRA
# are more ImageMagick options (a resize).
save() {
    local name=$1 crop=${2:-} extra=${3:-}
    e2e_shot "$work/raw.png"
    local args=()
    [ -n "$crop" ] && args+=(-crop "$crop" +repage)
    # shellcheck disable=SC2206
    [ -n "$extra" ] && args+=($extra)
    convert "$work/raw.png" "${args[@]}" -strip +dither -colors 160 -define png:compression-level=9 \
        "$out/$name.png"
    echo "$out/$name.png: $(($(stat -c %s "$out/$name.png") / 1024)) KB"
}

# A scene variant of demo.json: scene NAME PYTHON-EXPRESSIONS-ON-s
scene() {
    python3 - "$root/assets/scenes/demo.json" "$work/$1.json" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
}

# Every run gets a fresh editor (and a fresh state dir, so no recovery question appears).
run() {
    e2e_cleanup
    e2e_init
    e2e_start "$bin" "$@" --window-size 1280x800
}
quit() { kill "$E2E_PID" 2>/dev/null || true; wait "$E2E_PID" 2>/dev/null || true; E2E_PID=; }

# The button panel and the drawing board (the plots are left out of the curve pictures).
board="925x600+0+22"
# Canvas points for the clicked curves, as fractions of the window.
pts=("0.28 0.70" "0.36 0.35" "0.47 0.58" "0.56 0.28" "0.66 0.62")

# 1. Overview: the demo scene playing.
run "$root/assets/scenes/demo.json"
e2e_key space
e2e_wait t '>=' 0.4 # the ball well on its way (the report's t is the ball's)
e2e_key space
save overview "" "-resize 90%"
quit

# 2. Linear, then Catmull-Rom through the same clicked points, then a point inserted on it.
run "$work/linear.json"
e2e_key 1
for p in "${pts[@]}"; do read -r x y < <(e2e_at $p); e2e_click "$x" "$y"; done
save curve-linear "$board"
e2e_key 2
save curve-catmull-rom "$board"
quit

# 3. Bezier with the pen: a corner, a smooth anchor (click-drag), two more clicks.
run "$work/bezier.json"
e2e_key 3
read -r x y < <(e2e_at 0.28 0.70); e2e_click "$x" "$y"
read -r x y < <(e2e_at 0.43 0.33); read -r x2 y2 < <(e2e_at 0.50 0.24); e2e_drag "$x" "$y" "$x2" "$y2"
read -r x y < <(e2e_at 0.60 0.40); e2e_click "$x" "$y"
read -r x y < <(e2e_at 0.67 0.68); e2e_click "$x" "$y"
read -r x y < <(e2e_at 0.55 0.74); e2e_click "$x" "$y" # a pending out handle
save curve-bezier "$board"
quit

# 4. Hermite: click the points, then drag a tangent out of the middle one (shot mid-drag).
run "$work/hermite.json"
e2e_key 4
for p in "0.30 0.66" "0.46 0.36" "0.64 0.62"; do read -r x y < <(e2e_at $p); e2e_click "$x" "$y"; done
read -r x y < <(e2e_at 0.46 0.36)
e2e_move "$x" "$y"
e2e_xdo mousedown 1
e2e_wait dragging '==' 1
for i in 1 2 3 4 5 6; do e2e_move $((x + 22 * i)) $((y + 6 * i)); done
save hermite-tangent "$board"
e2e_xdo mouseup 1
e2e_wait dragging '==' 0
quit

# 5. The motion profiles, each played to about the middle: controls and plots side by side.
profile_shot() { # name scene
    run "$work/$2.json"
    e2e_key space
    e2e_wait t '>=' 0.42
    e2e_key space
    e2e_shot "$work/raw.png"
    convert "$work/raw.png" \( -clone 0 -crop 272x560+0+22 +repage \) \
        \( -clone 0 -crop 355x560+925+22 +repage \) -delete 0 +append -strip +dither -colors 160 \
        "$out/$1.png"
    echo "$out/$1.png: $(($(stat -c %s "$out/$1.png") / 1024)) KB"
    quit
}
scene profile-sine "s['motion'] = {'profile': 'sine', 'duration': 4.0}"
scene profile-sine-constant "s['motion'].update(profile='sine-constant', k1=0.3, k2=0.6)"
scene profile-trapezoid "s['motion'] = {'profile': 'trapezoid', 't1': 0.25, 'v': 1.5, 'derived': 't2', 'duration': 4.0}"
profile_shot profile-sine profile-sine
profile_shot profile-sine-constant profile-sine-constant
profile_shot profile-trapezoid profile-trapezoid

# 6. Reading the velocity graph: the paper's coarse table against the exact arc length.
scene table-coarse "s['motion']['arc_length'] = {'method': 'table', 'resolution': 0.25}"
for which in table-coarse; do
    run "$work/$which.json"
    e2e_key space
    e2e_wait t '>=' 0.55
    e2e_key space
    save velocity-graph-table "355x770+925+22"
    quit
done
run "$root/assets/scenes/demo.json"
e2e_key space
e2e_wait t '>=' 0.55
e2e_key space
save velocity-graph-exact "355x770+925+22"
quit

# 7. A bad file: the status bar says why and the editor carries on.
printf '{"version": 1, "curve": {"kind": "linear", "points": [[0, 0], [1e999, 2]]}}' >"$work/broken.json"
run "$work/broken.json"
save status-bad-file "1280x44+0+756"
quit
# 8. Keyed timing: four keys (a hold on point 2), stepped to frame 30 with '.', key 1 selected by
# clicking its marker on the timeline (found by its colour, as keys_e2e.sh does).
scene keys "s['version'] = 2; m = s['motion']; [m.pop(k, None) for k in ('profile', 'k1', 'k2', 'duration')]; m.update(fps=24, keys=[{'time': 0.0, 'at': 0.0}, {'time': 1.5, 'at': {'point': 2}, 'smooth': True}, {'time': 2.0, 'at': {'point': 2}}, {'time': 4.0, 'at': 1.0}], spans=[{'profile': 'cubic-bezier', 'x1': 0.42, 'y1': 0.0, 'x2': 0.58, 'y2': 1.0}, {'profile': 'hold'}, {'profile': 'preset', 'name': 'in-out-cubic'}])"
run "$work/keys.json"
e2e_key Home
for _ in $(seq 1 30); do e2e_key period; done
e2e_shot "$work/raw.png"
read -r kx ky < <(convert "$work/raw.png" -alpha off txt:- | python3 -c '
import re, sys
px = {}
for line in sys.stdin:
    m = re.match(r"(\d+),(\d+): \((\d+),(\d+),(\d+)", line)
    if m:
        x, y, r, g, b = map(int, m.groups())
        px[(x, y)] = (r, g, b)
spans = {(45, 60, 82), (50, 100, 170)}
rows = {}
for (x, y), c in px.items():
    if c in spans:
        rows[y] = rows.get(y, 0) + 1
track = [y for y, n in rows.items() if n > 200]
y0, y1 = min(track), max(track)
xs = sorted({x for (x, y), c in px.items() if y0 <= y <= y1 and abs(c[0] - 255) < 13 and abs(c[1] - 211) < 13 and abs(c[2] - 74) < 13})
groups = []
for x in xs:
    if groups and x - groups[-1][-1] <= 12:
        groups[-1].append(x)
    else:
        groups.append([x])
g = groups[1]
print((g[0] + g[-1]) // 2, (y0 + y1) // 2)
')
e2e_click "$kx" "$ky"
save keys-timeline "" "-resize 90%"
quit

# 9. Editing timing on the graphs: three spans (sine-constant, trapezoid, cubic-bezier), the
# acceleration graph switched on, the trapezoid's t1 corner shot mid-drag with its readout. The
# handles are found by their colour (#5ae6aa, velocity_plot.hpp), left to right: k1, k2, t1, v,
# t2, then the bezier's two.
scene graphs "s['version'] = 2; m = s['motion']; [m.pop(k, None) for k in ('profile', 'k1', 'k2', 'duration')]; m.update(fps=24, keys=[{'time': 0.0, 'at': 0.0}, {'time': 1.2, 'at': 0.3}, {'time': 2.6, 'at': 0.7}, {'time': 4.0, 'at': 1.0}], spans=[{'profile': 'sine-constant', 'k1': 0.25, 'k2': 0.75}, {'profile': 'trapezoid', 't1': 0.2, 't2': 0.6, 'derived': 'v'}, {'profile': 'cubic-bezier', 'x1': 0.3, 'y1': 0.5, 'x2': 0.6, 'y2': 0.9}])"
run "$work/graphs.json"
e2e_click $((E2E_W * 944 / 1280)) $((E2E_H * 44 / 800)) # the Acceleration check box
e2e_shot "$work/raw.png"
mapfile -t handles < <(e2e_graph_handles "$work/raw.png" 45)
[ "${#handles[@]}" -ge 5 ] || { echo "graph handles not found: ${handles[*]}" >&2; exit 1; }
read -r hx hy < <(echo "${handles[2]}")
e2e_move "$hx" "$hy"
e2e_xdo mousedown 1
e2e_wait dragging '==' 1
for i in 1 2 3 4 5 6; do e2e_move $((hx + 2 * i)) "$hy"; done
save graph-edit "355x770+925+22"
e2e_xdo mouseup 1
e2e_wait dragging '==' 0
quit

# 10. Spacing at the frame rate: the demo stepped to frame 30, frame dots (J) and the onion skin
# (Shift+O) on, the SPACING panel beside them.
run "$root/assets/scenes/demo.json"
e2e_wait playing '==' 0
e2e_key Home
for _ in $(seq 1 30); do e2e_send_keys period; done
e2e_wait shown_frame '==' 30
e2e_key j
e2e_wait dots '>' 0
e2e_key shift+o
e2e_wait ghosts '>' 0
save spacing-onion "$board"
quit

# 11. Handle types: three Hermite clicks (Auto points: a smooth curve), the middle one selected
# and V pressed: the handle-type menu.
run "$work/hermite.json"
e2e_key 4
for p in "0.30 0.66" "0.46 0.36" "0.64 0.62"; do read -r x y < <(e2e_at $p); e2e_click "$x" "$y"; done
read -r x y < <(e2e_at 0.46 0.36)
e2e_click "$x" "$y"
e2e_wait selected '==' 1
e2e_key v
save handle-types "$board"
quit

# 12. Orientation and a reference image: the demo path with the sprite turning along it over a
# layout drawing (made here with ImageMagick), played to about the middle.
mkdir -p "$work/layout"
convert -size 640x400 xc:'#e8e0cc' -fill none -stroke '#8a7a5a' -strokewidth 3 \
    -draw "bezier 40,360 160,40 420,380 600,60" -stroke '#b0a080' -strokewidth 1 \
    -draw "line 0,200 640,200" -draw "line 320,0 320,400" "$work/layout/sketch.png"
cp "$root/assets/sprites/plane.png" "$work/plane.png"
scene look "s['object'] = {'shape': 'sprite', 'sprite': 'plane.png'}; s['reference_image'] = {'path': 'layout/sketch.png', 'opacity': 0.45, 'origin': [60, 40], 'width': 720}"
run "$work/look.json"
e2e_key space
e2e_wait t '>=' 0.45
e2e_key space
save orientation-reference "$board"
quit

echo "done: $out"
