#!/usr/bin/env bash
# End to end: editing timing on the velocity graph. A trapezoid motion (t1 = 0.2, t2 = 0.8, v
# derived); its corner handles are found on screen by their colour (#5ae6aa, velocity_plot.hpp),
# the t1 corner is dragged right: the report shows the drag and a new revision, the saved file has
# the new t1 with t2 kept and v = 2 / (1 + t2 - t1) (eq. 17, so eq. 14 holds), one Ctrl+Z returns
# to the revision before the drag (one undo step), and a drag past t2 is clamped with the reason
# in the status bar.
#   usage: graph_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/graph.json"
cat >"$scene" <<'JSON'
{
  "version": 1,
  "curve": { "kind": "linear", "points": [[100.0, 300.0], [700.0, 300.0]] },
  "motion": { "profile": "trapezoid", "t1": 0.2, "t2": 0.8, "derived": "v", "duration": 4.0,
              "arc_length": { "method": "exact", "resolution": 0.05 } }
}
JSON
e2e_start "$bin" "$scene" --window-size 1280x800
# Paused, so the time cursor cannot cross a handle between two screenshots.
if e2e_check playing '==' 1; then e2e_key space; fi
e2e_wait playing '==' 0

e2e_shot "$E2E_TMP/before.png"
# The handles in the upper 55% of the window: the velocity graph.
mapfile -t found < <(e2e_graph_handles "$E2E_TMP/before.png" 55)
[ "${#found[@]}" -eq 3 ] || e2e_fail "expected 3 trapezoid handles (t1, v, t2), found ${#found[@]}: ${found[*]}"
read -r ax ay < <(echo "${found[0]}")
read -r bx by < <(echo "${found[2]}")
[ "$ay" = "$by" ] || e2e_fail "the corners are not on one plateau: ${found[*]}"
rev0=$(e2e_field revision)

# t1 from 0.2 to 0.35: the corners are 0.6 of the span apart on screen.
target=$(python3 -c "print(round($ax + ($bx - $ax) * 0.15 / 0.6))")
e2e_drag "$ax" "$ay" "$target" "$ay"
e2e_wait revision '!=' "$rev0"
e2e_key ctrl+s
e2e_wait dirty '==' 0
e2e_wait_file "$scene"
python3 - "$scene" "$ax" "$bx" "$target" <<'PY' || e2e_fail "the saved trapezoid is not what the drag made"
import json, sys
m = json.load(open(sys.argv[1]))["motion"]
span = m["spans"][0] if "spans" in m else m
ax, bx, target = map(float, sys.argv[2:5])
want = 0.2 + (target - ax) / (bx - ax) * 0.6
t1, t2, v = span["t1"], span["t2"], span["v"]
assert abs(t1 - want) < 0.01, (t1, want)
assert t2 == 0.8, t2
assert abs(v - 2 / (1 + t2 - t1)) < 1e-12, (v, t1, t2)
assert abs(v * (1 + t2 - t1) / 2 - 1) < 1e-12
print("saved: t1 =", t1, "t2 =", t2, "v =", v)
PY

# One drag, one undo step: a single Ctrl+Z is the scene before the drag.
e2e_key ctrl+z
e2e_wait revision '==' "$rev0"

# Past t2: the corner stops there and the status bar says why.
e2e_shot "$E2E_TMP/undone.png"
mapfile -t again < <(e2e_graph_handles "$E2E_TMP/undone.png" 55)
[ "${#again[@]}" -eq 3 ] || e2e_fail "after undo: expected 3 handles, found ${#again[@]}"
read -r ux uy < <(echo "${again[0]}")
[ "$ux" = "$ax" ] || e2e_fail "after undo the t1 corner is at x $ux, not back at $ax"
far=$(python3 -c "print(round($bx + ($bx - $ax) * 0.2 / 0.6))")
e2e_drag "$ux" "$uy" "$far" "$uy"
status=$(e2e_status)
case "$status" in
*"Clamped: t1 stays in"*) ;;
*) e2e_fail "no clamping reason in the status bar: '$status'" ;;
esac
echo "PASS: trapezoid t1 dragged on the velocity graph, eq. 14 kept, one undo step, clamp explained"
