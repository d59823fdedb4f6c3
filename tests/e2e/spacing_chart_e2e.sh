#!/usr/bin/env bash
# End to end: the spacing chart. Open the demo (4 s at 24 fps, one sine-constant-sine span),
# scroll the left panel to the chart and drag frame 48's tick along it (s = 0.5: the profile is
# symmetric) to 70% of the line, using the report's chart=shown,span,x0,x1,y for where the line
# is. Saved, the span is a cubic-bezier and `motionpath sample --fps 24` puts frame 48 at the
# dropped place; Ctrl+Z brings the sine-constant-sine back in one step.
#   usage: spacing_chart_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/chart.json"
cp "$root/assets/scenes/demo.json" "$scene"
"$bin" sample "$scene" --fps 24 >"$E2E_TMP/frames.csv" || e2e_fail "motionpath sample --fps failed"
e2e_start "$bin" "$scene" --window-size 1280x800
e2e_wait playing '==' 0

# Scroll the left panel down to the chart.
e2e_move 120 400
e2e_xdo click --repeat 12 5
e2e_frames 3
IFS=, read -r shown span cx0 cx1 cy < <(e2e_field chart)
[ "$shown" = 1 ] && [ "$span" = 0 ] || e2e_fail "the spacing chart of span 0 is not shown"
python3 -c "import sys; sys.exit(not (20 < $cy < $E2E_H - 40))" || e2e_fail "the chart (y $cy) is off the window"
s48=$(awk -F, '$1 == 48 { print $4 }' "$E2E_TMP/frames.csv")
read -r from to y < <(python3 -c "print(round($cx0 + $s48 * ($cx1 - $cx0)), round($cx0 + 0.7 * ($cx1 - $cx0)), round($cy))")
revision=$(e2e_field revision)
e2e_drag "$from" "$y" "$to" "$y"
e2e_wait revision '>' "$revision"
case "$(e2e_status)" in "Frame 48 at place"*) ;; *) e2e_fail "the drag did not move frame 48: $(e2e_status)" ;; esac
e2e_key ctrl+s
e2e_wait dirty '==' 0
"$bin" sample "$scene" --fps 24 >"$E2E_TMP/dragged.csv" || e2e_fail "sample of the saved scene failed"
python3 - "$scene" "$E2E_TMP/dragged.csv" "$to" "$cx0" "$cx1" <<'PY' || e2e_fail "the saved span does not put frame 48 where it was dropped"
import csv, json, sys
scene, rows, to, x0, x1 = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:])
span = json.load(open(scene))["motion"]
profile = span.get("profile") or span["spans"][0]["profile"]
assert profile == "cubic-bezier", profile
want = (to - x0) / (x1 - x0) # the pointer's pixel on the line; the report gives x0, x1 to 1e-3
got = next(float(r["s"]) for r in csv.DictReader(open(rows)) if r["frame"] == "48")
assert abs(got - want) < 2e-5, (got, want)
print(f"frame 48 saved at s = {got:.6f}, dropped at {want:.6f}")
PY
e2e_key ctrl+z
e2e_key ctrl+s
e2e_wait dirty '==' 0
python3 - "$scene" <<'PY' || e2e_fail "undo did not bring the sine-constant-sine span back"
import json, sys
m = json.load(open(sys.argv[1]))["motion"]
span = m["spans"][0] if "spans" in m else m
assert span["profile"] == "sine-constant" and span["k1"] == 0.25 and span["k2"] == 0.75, span
PY
echo "PASS: frame 48 dragged on the spacing chart, saved where dropped, undone in one step"
