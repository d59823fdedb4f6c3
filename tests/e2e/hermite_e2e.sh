#!/usr/bin/env bash
# End to end, as the issue asks: start motionpath on a fresh file, place Hermite points with
# clicks, drag out a tangent, press play, save with Ctrl+S; then check the saved file (point count,
# the tangent drawn) and a screenshot (the ball's colour on the canvas, the plot's lines).
#   usage: hermite_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/fresh.json"
e2e_start "$bin" "$scene" --window-size 1280x800

# The canvas fills the middle of the window between the button panel (left ~21%) and the plots
# (right ~28%); these fractions stay inside it for any sane font size.
read -r x0 y0 < <(e2e_at 0.32 0.70)
read -r x1 y1 < <(e2e_at 0.46 0.32)
read -r x2 y2 < <(e2e_at 0.63 0.62)

e2e_key 4 # Hermite
e2e_click "$x0" "$y0"
e2e_click "$x1" "$y1"
e2e_click "$x2" "$y2"
# Drag out of the middle point: the arrow's tip follows the pointer, 90 px right and 30 px up.
e2e_drag "$x1" "$y1" $((x1 + 90)) $((y1 - 30))

e2e_wait points '==' 3
e2e_key space # play
e2e_wait t '>=' 0.3 # the ball well on its way (the report's t is the ball's)
e2e_key space # pause mid-way
e2e_wait playing '==' 0
e2e_shot "$E2E_TMP/playing.png"
e2e_key ctrl+s
e2e_wait dirty '==' 0
e2e_wait_file "$scene"

# The saved file: three Hermite points, and the middle tangent is the drawn one. The pixel ->
# scene scale comes from the file itself (the distance between the outer points).
python3 - "$scene" "$x0" "$y0" "$x2" "$y2" <<'PY' || e2e_fail "saved scene is not what was drawn"
import json, math, sys
scene = json.load(open(sys.argv[1]))
x0, y0, x2, y2 = map(float, sys.argv[2:6])
c = scene["curve"]
assert c["kind"] == "hermite", c["kind"]
p, t = c["points"], c["tangents"]
assert len(p) == 3 and len(t) == 3, (len(p), len(t))
scale = math.dist(p[0], p[2]) / math.dist((x0, y0), (x2, y2))  # scene units per pixel
want = (3 * 90 * scale, 3 * 30 * scale)  # the arrow is a third of the tangent; y points up
got = t[1]
assert math.dist(got, want) < 6 * scale, ("tangent", got, "expected about", want)
chord = ((p[2][0] - p[0][0]) / 2, (p[2][1] - p[0][1]) / 2)
assert math.dist(got, chord) > 20 * scale, "the tangent is still the default"
print("saved:", len(p), "points, tangent", got, "expected about", want)
PY

# The screenshot: the ball (its colour) on the canvas, and the velocity plot's lines on the right.
ball='#fa4073'
profile='#4dbff2'
canvas_x=$((E2E_W * 24 / 100))
canvas_w=$((E2E_W * 44 / 100))
ball_px=$(e2e_count "$E2E_TMP/playing.png" "$canvas_x" 40 "$canvas_w" $((E2E_H - 80)) "$ball")
[ "$ball_px" -ge 60 ] || e2e_fail "no ball on the canvas ($ball_px pixels of $ball)"
plot_x=$((E2E_W * 74 / 100))
plot_w=$((E2E_W - plot_x - 10))
profile_px=$(e2e_count "$E2E_TMP/playing.png" "$plot_x" 40 "$plot_w" $((E2E_H / 2)) "$profile")
[ "$profile_px" -ge 150 ] || e2e_fail "no velocity profile in the plot ($profile_px pixels)"
cursor_px=$(e2e_count "$E2E_TMP/playing.png" "$plot_x" 40 "$plot_w" $((E2E_H / 2)) "$ball")
[ "$cursor_px" -ge 60 ] || e2e_fail "no time cursor in the plot ($cursor_px pixels)"

# Home rewinds: the paused ball sits on the first point.
e2e_key Home
e2e_wait t '==' 0
e2e_shot "$E2E_TMP/rewound.png"
at_start=$(e2e_count "$E2E_TMP/rewound.png" $((x0 - 6)) $((y0 - 6)) 13 13 "$ball")
[ "$at_start" -ge 40 ] || e2e_fail "the rewound ball is not on the first point ($at_start pixels)"

# Saved, so Ctrl+Q quits without asking.
e2e_quit_with ctrl+q
echo "PASS: ball $ball_px px, profile $profile_px px, cursor $cursor_px px, at start $at_start px"
