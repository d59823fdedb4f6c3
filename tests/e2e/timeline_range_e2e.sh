#!/usr/bin/env bash
# End to end: the timeline's key selection across undo, and the playback range. K at frame 48,
# K at frame 24 (frames picked by clicking the track), click the marker of the key at frame 48
# (key 2), Ctrl+Z (the key at 24 goes): the selection is still the key at frame 48, now key 1
# (clamping would have left key 2, the last key). Then I at frame 24, O at frame 60, Space: the
# ball loops within t = 0.25 .. 0.625 (wrapping at least once) and never leaves it; Alt+X clears
# the range.
#   usage: timeline_range_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
# shellcheck source=timeline_markers.sh
source "$here/timeline_markers.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/range.json"
cp "$root/assets/scenes/demo.json" "$scene" # 4 s at 24 fps: frames 0 .. 96, keys at 0 and 96
e2e_start "$bin" "$scene" --window-size 1280x800

field_is() { [ "$(e2e_field "$1")" = "$2" ]; }

# The track: the first and last key markers are frames 0 and 96; a click on the track away from
# a marker scrubs to the frame under it.
e2e_shot "$E2E_TMP/two.png"
mapfile -t ends < <(markers "$E2E_TMP/two.png")
[ "${#ends[@]}" -eq 2 ] || e2e_fail "expected 2 key markers, found ${#ends[@]}: ${ends[*]}"
read -r x0 y < <(echo "${ends[0]}")
read -r x96 _ < <(echo "${ends[1]}")
x_of() { python3 -c "print(round($x0 + ($x96 - $x0) * $1 / 96))"; }
scrub_to() { # FRAME
    e2e_click "$(x_of "$1")" "$y"
    e2e_wait t '>' "$(python3 -c "print($1 / 96 - 0.004)")"
    e2e_wait t '<' "$(python3 -c "print($1 / 96 + 0.004)")"
}

scrub_to 48
e2e_key k
e2e_wait motion_keys '==' 3
scrub_to 24
e2e_key k
e2e_wait motion_keys '==' 4
e2e_wait key '==' 1
e2e_move "$(x_of 72)" $((y - E2E_H / 4)) # off the timeline: no marker tooltip over the markers
e2e_shot "$E2E_TMP/four.png"
mapfile -t found < <(markers "$E2E_TMP/four.png")
[ "${#found[@]}" -eq 4 ] || e2e_fail "expected 4 key markers, found ${#found[@]}: ${found[*]}"
read -r x2 _ < <(echo "${found[2]}")
python3 -c "import sys; sys.exit(abs($x2 - $(x_of 48)) > 3)" || e2e_fail "key 2 is not at frame 48"
e2e_click "$x2" "$y"
e2e_wait key '==' 2
e2e_key ctrl+z
e2e_wait motion_keys '==' 3
e2e_check key '==' 1 ||
    e2e_fail "after undo the selection is key $(e2e_field key), not the key at frame 48 (key 1)"

# The range: in at frame 24, out at frame 60 (t = 0.25 .. 0.625).
scrub_to 24
e2e_key i
e2e_until "range 24,96" field_is range 24,96
scrub_to 60
e2e_key o
e2e_until "range 24,60" field_is range 24,60
mark=$(wc -l <"$E2E_REPORT")
e2e_key space
e2e_wait playing '==' 1
e2e_wait t '<' 0.3 # from frame 60 on, a frame before 0.3 means it wrapped back to frame 24
e2e_key space
e2e_wait playing '==' 0
tail -n +"$((mark + 1))" "$E2E_REPORT" | python3 -c '
import sys
ts = []
for line in sys.stdin:
    f = dict(w.split("=", 1) for w in line.split() if "=" in w and not w.startswith("status="))
    if f.get("playing") == "1" and line.rstrip().endswith(" ."):
        ts.append(float(f["t"]))
bad = [t for t in ts if not 0.25 - 1e-6 <= t <= 0.625 + 1e-6]
print("played", len(ts), "frames within the range, t from", min(ts), "to", max(ts))
sys.exit(1 if bad or len(ts) < 3 else 0)
' || e2e_fail "playback left the range 0.25 .. 0.625"
e2e_key alt+x
e2e_until "range cleared" field_is range -1,-1
echo "PASS: the key selection followed its key across undo; play looped within frames 24..60"
