#!/usr/bin/env bash
# End to end: a scene with an arrow object and a reference image. The arrow points along the
# path's tangent at the ball and the image lies under the path at its place and opacity, at pixels
# computed from the editor's report (ball, view, canvas) and the renderer's geometry
# (object_drawing.hpp: arrow length 4 ball radii = 36 px, barbs 0.35 back and 0.25 aside).
# A second scene names a missing image: the editor says so and keeps the scene.
#   usage: orient_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
mkdir -p "$E2E_TMP/layout"
# A solid 64 x 32 image, #2060e0, kept next to the scene in layout/ (a relative path).
convert -size 64x32 xc:'#2060e0' "$E2E_TMP/layout/ref.png"
scene="$E2E_TMP/arrow.json"
cat >"$scene" <<'JSON'
{"version": 2,
 "curve": {"kind": "linear", "points": [[100, 100], [400, 250]]},
 "motion": {"keys": [{"time": 0, "at": 0}, {"time": 3, "at": 1}], "spans": [{"profile": "sine"}]},
 "object": {"shape": "arrow"},
 "reference_image": {"path": "layout/ref.png", "opacity": 0.5, "origin": [150, 50], "width": 200}}
JSON
e2e_start "$bin" "$scene" --window-size 1200x760
if [ "$(e2e_field playing)" = 1 ]; then e2e_key space; fi
e2e_wait playing '==' 0
e2e_frames 2
e2e_shot "$E2E_TMP/arrow.png"
line=$(e2e_line)
field() { echo "$line" | awk -v k="$1" '{ for (i = 1; i <= NF; i++) if (index($i, k "=") == 1) { print substr($i, length(k) + 2); exit } }'; }
ball=$(field ball) view=$(field view) canvas=$(field canvas)

# Window pixel of a scene point: canvas origin + size / 2 + (p - centre) * zoom, y flipped.
pixel() { # x y [dx dy]: the scene point, then a pixel offset; prints "X Y" (integers, floor)
    awk -v p="$1,$2" -v d="${3:-0},${4:-0}" -v v="$view" -v c="$canvas" 'BEGIN {
        split(p, q, ","); split(d, o, ","); split(v, w, ","); split(c, r, ",");
        x = r[1] + r[3] / 2 + (q[1] - w[1]) * w[3] + o[1];
        y = r[2] + r[4] / 2 - (q[2] - w[2]) * w[3] + o[2];
        printf "%d %d\n", int(x), int(y) }'
}
IFS=, read -r bx by <<<"$ball"
# The heading of the segment (300, 150) on screen: (cos h, -sin h).
read -r dx dy <<<"$(awk 'BEGIN { h = atan2(150, 300); printf "%.6f %.6f\n", cos(h), -sin(h) }')"
lx=$dy ly=$(awk -v x="$dx" 'BEGIN { print -x }') # the heading's left on screen: (dir.y, -dir.x)
offset() { awk -v a="$1" -v b="$2" -v dx="$dx" -v dy="$dy" -v lx="$lx" -v ly="$ly" \
    'BEGIN { printf "%.3f %.3f\n", a * dx + b * lx, a * dy + b * ly }'; }
ball_colour='#fa4073' # CanvasStyle::ball (0.98, 0.25, 0.45)
count_at() { # PNG "X Y" COLOUR [HALF]: matches in the (2 HALF + 1)^2 box centred there
    local x y h=${4:-2}
    read -r x y <<<"$2"
    e2e_count "$1" $((x - h)) $((y - h)) $((2 * h + 1)) $((2 * h + 1)) "$3"
}
# Just behind the tip (16 px ahead of the ball) and halfway along the left barb: the arrow.
tip=$(pixel "$bx" "$by" $(offset 15 0))
barb=$(pixel "$bx" "$by" $(offset 11.7 4.5))
wrong=$(pixel "$bx" "$by" $(offset -11.7 4.5)) # where a backwards arrow's barb would be
n_tip=$(count_at "$E2E_TMP/arrow.png" "$tip" "$ball_colour")
n_barb=$(count_at "$E2E_TMP/arrow.png" "$barb" "$ball_colour" 1)
n_wrong=$(count_at "$E2E_TMP/arrow.png" "$wrong" "$ball_colour" 1)
[ "$n_tip" -ge 5 ] || e2e_fail "no arrow at the tip ($tip: $n_tip pixels)"
[ "$n_barb" -ge 2 ] || e2e_fail "no arrow barb at $barb ($n_barb pixels)"
[ "$n_wrong" -eq 0 ] || e2e_fail "the arrow points backwards ($wrong: $n_wrong pixels)"

# The reference image at 50% over the background (0.13, 0.14, 0.16): #1b3b84 within 8%, in a
# 10 x 10 box around scene (200, 75), 67 units from the path (grid lines show through at most
# two rows and columns of it).
read -r rx ry <<<"$(pixel 200 75)"
expected=$(awk 'BEGIN { printf "#%02x%02x%02x\n", (33 + 32) / 2 + 0.5, (36 + 96) / 2 + 0.5, (41 + 224) / 2 + 0.5 }')
n_ref=$(e2e_count "$E2E_TMP/arrow.png" $((rx - 5)) $((ry - 5)) 10 10 "$expected")
[ "$n_ref" -ge 60 ] || e2e_fail "no reference image at ($rx, $ry): $n_ref pixels of $expected"
# Outside the image (scene (120, 200)): none of it.
read -r ox oy <<<"$(pixel 120 200)"
n_out=$(e2e_count "$E2E_TMP/arrow.png" $((ox - 5)) $((oy - 5)) 10 10 "$expected")
[ "$n_out" -eq 0 ] || e2e_fail "reference colour outside the image ($n_out pixels)"
e2e_quit_with ctrl+q

# A missing reference image: a status-bar message naming it, the scene and its path kept.
sed 's#layout/ref.png#layout/missing.png#' "$scene" >"$E2E_TMP/missing.json"
before=$(sha256sum "$E2E_TMP/missing.json")
e2e_start "$bin" "$E2E_TMP/missing.json" --window-size 1200x760
says_missing() { case "$(e2e_status)" in */reference_image/path*missing.png*) return 0 ;; esac; return 1; }
e2e_until "the missing image in the status bar" says_missing
[ "$(e2e_field points)" = 2 ] || e2e_fail "the scene was not kept ($(e2e_field points) points)"
[ "$(sha256sum "$E2E_TMP/missing.json")" = "$before" ] || e2e_fail "the scene file was changed"
e2e_quit_with ctrl+q
echo "PASS: arrow along the tangent ($n_tip/$n_barb/$n_wrong px), reference image ($n_ref px), missing image reported"
