# Sourced by the timeline e2e tests (keys_e2e.sh, timeline_range_e2e.sh), after e2e_lib.sh.
# markers PNG: the key markers on the timeline as "x y" lines, left to right: connected blobs of
# the marker colour (#ffd34a, timeline_view.cpp) in the timeline's strip under the canvas (the
# canvas's own key diamonds are above it). The playhead may cut a marker in two: blobs closer than
# 12 px are one marker.
markers() {
    local y0=$((E2E_H * 89 / 100)) h=$((E2E_H * 7 / 100))
    convert "$1" -crop "${E2E_W}x${h}+0+${y0}" +repage -alpha off -fuzz 5% \
        -fill black +opaque '#ffd34a' -fill white -opaque '#ffd34a' \
        -define connected-components:verbose=true -define connected-components:area-threshold=12 \
        -connected-components 8 null: 2>/dev/null | python3 -c '
import sys
y0 = int(sys.argv[1])
blobs = []
for line in sys.stdin.read().splitlines()[1:]:
    f = line.split()
    if len(f) >= 5 and f[-1] == "srgb(255,255,255)":
        x, y = map(float, f[2].split(","))
        blobs.append((x, y + y0))
groups = []
for x, y in sorted(blobs):
    if groups and x - groups[-1][-1][0] <= 12:
        groups[-1].append((x, y))
    else:
        groups.append([(x, y)])
for g in groups:
    print(round(sum(p[0] for p in g) / len(g)), round(sum(p[1] for p in g) / len(g)))
' "$y0"
}
