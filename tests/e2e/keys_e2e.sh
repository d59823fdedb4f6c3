#!/usr/bin/env bash
# End to end: keyed timing in the editor. Step to frame 12 with '.', add a key there with K, drag
# its marker on the timeline to frame 30, save with Ctrl+S; the file has the key at 30 / 24 s and
# `motionpath info` reads it; reopened, the timeline shows the three keys again.
#   usage: keys_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/keys.json"
cp "$root/assets/scenes/demo.json" "$scene" # 4 s at 24 fps: frames 0 .. 96
e2e_start "$bin" "$scene" --window-size 1280x800

# shellcheck source=timeline_markers.sh
source "$here/timeline_markers.sh"

e2e_key Home
for _ in $(seq 1 12); do e2e_key period; done
e2e_key k
e2e_wait motion_keys '==' 3
e2e_shot "$E2E_TMP/added.png"
mapfile -t found < <(markers "$E2E_TMP/added.png")
[ "${#found[@]}" -eq 3 ] || e2e_fail "expected 3 key markers after K, found ${#found[@]}: ${found[*]}"
read -r x0 y < <(echo "${found[0]}")
read -r x1 _ < <(echo "${found[1]}")
read -r x2 _ < <(echo "${found[2]}")
# Frame 12 of 96 is an eighth of the track.
python3 -c "import sys; f = ($x1 - $x0) / ($x2 - $x0) * 96; sys.exit(abs(f - 12) > 1.5)" ||
    e2e_fail "the new key's marker is not at frame 12 ($x0 $x1 $x2)"

# Drag it to frame 30 (a little past, then back, as a hand would).
target=$(python3 -c "print(round($x0 + ($x2 - $x0) * 30 / 96))")
e2e_drag "$x1" "$y" "$target" "$y"
e2e_key ctrl+s
e2e_wait dirty '==' 0
e2e_wait_file "$scene"

python3 - "$scene" <<'PY' || e2e_fail "the saved keys are not what was done"
import json, sys
m = json.load(open(sys.argv[1]))["motion"]
keys = m["keys"]
assert len(keys) == 3, keys
assert keys[0]["time"] == 0.0 and abs(keys[2]["time"] - 4.0) < 1e-12, keys
assert abs(keys[1]["time"] - 30 / 24) < 1e-12, keys[1]
assert len(m["spans"]) == 2 and all(s["profile"] == "sine-constant" for s in m["spans"]), m["spans"]
print("saved: key 1 at", keys[1]["time"], "s = frame 30")
PY
"$bin" info "$scene" >"$E2E_TMP/info.json" || e2e_fail "motionpath info refused the saved file"
python3 -c "
import json; k = json.load(open('$E2E_TMP/info.json'))['keys']
assert len(k) == 3 and k[1]['frame'] == 30, k" || e2e_fail "info does not list the key at frame 30"

# Reopen: the timeline shows the three keys, the middle one at frame 30.
kill "$E2E_PID" 2>/dev/null || true
wait "$E2E_PID" 2>/dev/null || true
e2e_start "$bin" "$scene" --window-size 1280x800
e2e_shot "$E2E_TMP/reopened.png"
mapfile -t again < <(markers "$E2E_TMP/reopened.png")
[ "${#again[@]}" -eq 3 ] || e2e_fail "reopened: expected 3 key markers, found ${#again[@]}"
read -r a0 _ < <(echo "${again[0]}")
read -r a1 _ < <(echo "${again[1]}")
read -r a2 _ < <(echo "${again[2]}")
python3 -c "import sys; f = ($a1 - $a0) / ($a2 - $a0) * 96; sys.exit(abs(f - 30) > 1.5)" ||
    e2e_fail "reopened: the key's marker is not at frame 30 ($a0 $a1 $a2)"
echo "PASS: K added a key at frame 12, its marker dragged to frame 30, saved, reopened"
