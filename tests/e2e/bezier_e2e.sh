#!/usr/bin/env bash
# End to end: the Bezier pen. Plain clicks place control points in order, a click-drag places a
# smooth anchor with mirrored handles; the saved file has the C1 joint. Then Quit with unsaved
# changes must ask instead of quitting.
#   usage: bezier_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/pen.json"
e2e_start "$bin" "$scene" --window-size 1280x800

read -r ax ay < <(e2e_at 0.30 0.72)
read -r bx by < <(e2e_at 0.45 0.35)
read -r hx hy < <(e2e_at 0.52 0.25)
read -r cx cy < <(e2e_at 0.60 0.50)
read -r dx dy < <(e2e_at 0.66 0.72)

e2e_key 3                         # Bezier
e2e_click "$ax" "$ay"             # anchor 0 (a corner)
e2e_drag "$bx" "$by" "$hx" "$hy"  # smooth anchor 3: handles 2 and 4 mirrored (1 is filled in)
e2e_click "$cx" "$cy"             # in handle 5
e2e_click "$dx" "$dy"             # anchor 6: the second segment is complete
e2e_wait points '==' 7
e2e_shot "$E2E_TMP/pen.png"
e2e_key ctrl+s
e2e_wait dirty '==' 0
e2e_wait_file "$scene"

python3 - "$scene" <<'PY' || e2e_fail "saved Bezier is not what the pen drew"
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
assert c["kind"] == "bezier", c["kind"]
p = c["points"]
assert len(p) == 7, len(p)
mirror = [2 * p[3][0] - p[4][0], 2 * p[3][1] - p[4][1]]
assert abs(mirror[0] - p[2][0]) < 1e-9 and abs(mirror[1] - p[2][1]) < 1e-9, (p[2], mirror)
print("saved: 7 points, handles 2 and 4 mirrored about anchor 3")
PY

# Handles are drawn in their own colour on the canvas.
handles=$(e2e_count "$E2E_TMP/pen.png" $((E2E_W * 24 / 100)) 40 $((E2E_W * 44 / 100)) \
    $((E2E_H - 80)) '#f2b340')
[ "$handles" -ge 30 ] || e2e_fail "no Bezier handles drawn ($handles pixels)"

# One more point makes the scene dirty; Ctrl+Q must ask, not quit.
read -r ex ey < <(e2e_at 0.40 0.60)
e2e_click "$ex" "$ey"
e2e_wait dirty '==' 1
e2e_key ctrl+q
e2e_wait asking '==' 1 # the question is on screen (e2e_until fails if the editor quit instead)
e2e_key Escape # Cancel
e2e_wait asking '==' 0
e2e_frames 3
kill -0 "$E2E_PID" 2>/dev/null || e2e_fail "cancelling the question quit anyway"
echo "PASS: pen, mirrored handles, $handles handle pixels, quit asks"
