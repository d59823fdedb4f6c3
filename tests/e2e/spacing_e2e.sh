#!/usr/bin/env bash
# End to end: the spacing display and the onion skin. Open the demo (4 s at 24 fps), step to
# frame 24 with '.', switch the frame dots on with J and the onion skin with Shift+O, and check the
# screenshots at the positions the core gives for each frame (`motionpath sample --fps 24`, mapped
# to window pixels by the report's map=ox,oy,k): a dot of the dot colour at every frame clear of
# the ball and the control points, and at each ghost's frame the ghost colour blended over the
# picture without the onion skin, at the alpha its distance gives (onion_skin.hpp).
# (The spacing chart's drag is spacing_chart_e2e.sh.)
#   usage: spacing_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/spacing.json"
cp "$root/assets/scenes/demo.json" "$scene" # frames 0 .. 96
"$bin" sample "$scene" --fps 24 >"$E2E_TMP/frames.csv" || e2e_fail "motionpath sample --fps failed"
e2e_start "$bin" "$scene" --window-size 1280x800

e2e_wait playing '==' 0
e2e_key Home
# A burst of 24 taps, each waiting only for its release to arrive: every tap must be one step,
# even two taps inside one event poll (src/app/key_latch.hpp keeps a key up for a frame between
# two presses). The frame shown tells when all 24 were taken.
for _ in $(seq 1 24); do e2e_send_keys period; done
e2e_wait shown_frame '==' 24
e2e_key j
e2e_wait dots '==' 97
e2e_shot "$E2E_TMP/dots.png"
e2e_key shift+o
e2e_wait ghosts '==' 6 # 3 before, 3 after (the panel's default N, step 1)
e2e_shot "$E2E_TMP/onion.png"
map=$(e2e_field map)

convert "$E2E_TMP/dots.png" -alpha off "$E2E_TMP/dots.ppm"
convert "$E2E_TMP/onion.png" -alpha off "$E2E_TMP/onion.ppm"
python3 - "$E2E_TMP" "$map" "$scene" <<'PY' || e2e_fail "the dots or ghosts are not where the core puts the frames"
import csv, json, math, sys
tmp, mapping, scene = sys.argv[1], sys.argv[2], sys.argv[3]
ox, oy, k = map(float, mapping.split(","))

def read_ppm(path):
    data = open(path, "rb").read()
    fields, i = [], 0
    while len(fields) < 4:  # P6 width height maxval, separated by whitespace
        while data[i:i + 1].isspace():
            i += 1
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[i + 1:]

def pixel(img, x, y):
    w, h, px = img
    x, y = int(math.floor(x)), int(math.floor(y))
    o = (y * w + x) * 3
    return px[o], px[o + 1], px[o + 2]

def dist(a, b):
    return max(abs(p - q) for p, q in zip(a, b))

dots, onion = read_ppm(tmp + "/dots.ppm"), read_ppm(tmp + "/onion.ppm")
frames = {}
for row in csv.DictReader(open(tmp + "/frames.csv")):
    x, y = float(row["x"]), float(row["y"])
    frames[int(row["frame"])] = (ox + k * x, oy - k * y)
assert len(frames) == 97, len(frames)
points = [(ox + k * x, oy - k * y) for x, y in json.load(open(scene))["curve"]["points"]]
ball = frames[24]

# Dots: the SpacingOverlay dot colour (0.96, 0.96, 0.80) at every frame clear of the ball
# (9 px) and the control points (5 px) drawn over them.
dot = tuple(round(255 * c) for c in (0.96, 0.96, 0.80))
checked = bad = 0
for n, p in frames.items():
    if math.dist(p, ball) < 14 or any(math.dist(p, q) < 10 for q in points):
        continue
    checked += 1
    best = min(dist(pixel(dots, p[0] + dx, p[1] + dy), dot) for dx in (-1, 0, 1) for dy in (-1, 0, 1))
    if best > 12:
        bad += 1
        print(f"frame {n} at {p}: {pixel(dots, *p)} is not the dot colour {dot}", file=sys.stderr)
assert checked >= 70 and bad == 0, (checked, bad)

# Ghosts: frames 21..23 (before, warm) and 25..27 (after, cool), alpha 0.55 (4 - |d|) / 3, over
# the picture with the dots; their centres are 9 px discs of uniform colour.
before, after = (1.00, 0.45, 0.35), (0.35, 0.90, 0.55)
ghosts_checked = 0
for d in (-3, -2, -1, 1, 2, 3):
    p = frames[24 + d]
    # Nearer ghosts and the ball are drawn over farther ones: a centre they cover is skipped.
    if math.dist(p, ball) < 11 or any(
            abs(e) < abs(d) and math.dist(p, frames[24 + e]) < 10.5 for e in (-2, -1, 1, 2)):
        continue
    ghosts_checked += 1
    a = 0.55 * (4 - abs(d)) / 3
    c = before if d < 0 else after
    under = pixel(dots, *p)
    want = tuple(a * 255 * ci + (1 - a) * u for ci, u in zip(c, under))
    got = pixel(onion, *p)
    assert dist(got, want) <= 8, f"ghost {d} at {p}: got {got}, want {tuple(round(w) for w in want)}"
assert ghosts_checked >= 2, f"only {ghosts_checked} ghost centres are clear of the others"
# Far from every ghost the picture did not change.
far = frames[80]
assert dist(pixel(onion, *far), pixel(dots, *far)) <= 2, "the onion skin changed frame 80's dot"
print(f"dots checked at {checked} frames; {ghosts_checked} of 6 ghost centres checked")
PY
e2e_key shift+o
e2e_wait ghosts '==' 0
e2e_key j
e2e_wait dots '==' 0

echo "PASS: frame dots at the core's 97 frames, onion ghosts at frames 21-27"
