#!/usr/bin/env bash
# End to end: a reference image picked in the file dialog. View > Reference image..., Browse...:
# the dialog opens in the scene's folder and lists its subfolder; a click goes into layout/, a
# click on the drawing and one on Choose pick it. The status bar names it, the canvas shows it (its
# colour at the bottom of the view, where a first image is placed), and Ctrl+S saves its path
# relative to the scene file.
#   usage: browse_image_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
mkdir -p "$E2E_TMP/shot/layout"
scene="$E2E_TMP/shot/scene.json"
cp "$root/assets/scenes/demo.json" "$scene"
# A flat magenta drawing, four times as wide as high: placed as wide as the view from its lower
# left corner, it covers the bottom of the canvas.
convert -size 400x100 xc:'#ff00ff' "$E2E_TMP/shot/layout/sketch.png"
e2e_start "$bin" "$scene" --window-size 1280x800

# How much redder than green a strip at the bottom of the canvas is (0 on the grey canvas).
magenta() {
    local x y
    read -r x y < <(e2e_at 0.45 0.80)
    e2e_shot "$E2E_TMP/shot.png"
    convert "$E2E_TMP/shot.png" -crop "$((E2E_W / 5))x$((E2E_H / 25))+$x+$y" +repage \
        -format '%[fx:round(100 * (mean.r - mean.g))]' info:
}
before=$(magenta)
[ "$before" -lt 5 ] || e2e_fail "the canvas is magenta before any image: $before"

# The menu and window places at 1280 x 800 (the same font and layout every run).
e2e_click 110 11  # View
e2e_click 160 151 # Reference image...
e2e_click 108 169 # Browse...
e2e_wait modal '==' 1
e2e_click 400 407 # layout/ (below ../)
e2e_click 420 407 # sketch.png, now the first entry below ../: into the path field
e2e_click 418 533 # Choose (one click each: no double-click timing to depend on)
e2e_wait modal '==' 0
named() { case "$(e2e_status)" in *"Reference image: layout/sketch.png"*) return 0 ;; esac; return 1; }
e2e_until "the status names the image" named

after=$(magenta)
[ "$after" -gt 20 ] || e2e_fail "the image is not on the canvas (magenta $after, before $before)"

e2e_key ctrl+s
e2e_wait dirty '==' 0
python3 - "$scene" <<'PY' || e2e_fail "the saved scene does not name layout/sketch.png"
import json, sys
image = json.load(open(sys.argv[1]))["reference_image"]
assert image["path"] == "layout/sketch.png", image
assert image["width"] > 0, image
PY
echo "PASS: Browse... went into layout/, picked the drawing, showed it and saved it relative ($before -> $after)"
