#!/usr/bin/env bash
# End to end, handle types (issue 10): click three Hermite points and the middle tangent is the
# auto one, (P2 - P0) / 2, not the old straight first segment; then select the middle point, press
# V and choose Vector (5) in the menu: the saved file has the type and the tangents pointing at the
# neighbours, and the curve panel names the corner it made.
#   usage: handles_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/handles.json"
e2e_start "$bin" "$scene" --window-size 1280x800

# Inside the canvas (between the left panel, ~21%, and the plots, ~28%), as hermite_e2e.sh.
read -r x0 y0 < <(e2e_at 0.32 0.70)
read -r x1 y1 < <(e2e_at 0.46 0.32)
read -r x2 y2 < <(e2e_at 0.63 0.62)

e2e_key 4 # Hermite
e2e_click "$x0" "$y0"
e2e_click "$x1" "$y1"
e2e_click "$x2" "$y2"
e2e_wait points '==' 3
e2e_key ctrl+s
e2e_wait dirty '==' 0
e2e_wait_file "$scene"

python3 - "$scene" <<'PY' || e2e_fail "three clicks did not give the auto curve"
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
p, t = c["points"], c["tangents"]
assert c["kind"] == "hermite" and len(p) == 3, c
assert c.get("handle_types") == ["auto", "auto", "auto"], c.get("handle_types")
want = [(p[2][0] - p[0][0]) / 2, (p[2][1] - p[0][1]) / 2]
assert max(abs(t[1][k] - want[k]) for k in range(2)) < 1e-9, ("middle tangent", t[1], want)
first = [p[1][k] - p[0][k] for k in range(2)]
assert max(abs(t[0][k] - first[k]) for k in range(2)) < 1e-9, ("first tangent", t[0], first)
print("auto: middle tangent", t[1], "= (P2 - P0) / 2")
PY

# Select the middle point (a click without a drag), open the V menu and choose Vector by its key.
e2e_click "$x1" "$y1"
e2e_wait selected '==' 1
e2e_key v
e2e_key 5
e2e_until "the handle type set" sh -c "grep -q 'status=Vector handles at point 1' '$E2E_REPORT'"
e2e_wait points '==' 3 # still three points: 5 chose the type, it did not switch the curve kind
e2e_key ctrl+s
e2e_wait dirty '==' 0

python3 - "$scene" <<'PY' || e2e_fail "the V menu did not set the vector type"
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
p, t, tin = c["points"], c["tangents"], c["tangents_in"]
assert c["kind"] == "hermite", c["kind"]
assert c["handle_types"] == ["auto", "vector", "auto"], c["handle_types"]
out = [p[2][k] - p[1][k] for k in range(2)]
inn = [p[1][k] - p[0][k] for k in range(2)]
assert max(abs(t[1][k] - out[k]) for k in range(2)) < 1e-9, ("out points at P2", t[1], out)
assert max(abs(tin[1][k] - inn[k]) for k in range(2)) < 1e-9, ("in comes from P0", tin[1], inn)
print("vector: out", t[1], "in", tin[1])
PY

# A vector point's in tangent has its own handle at P1 - T_in / 3: drag it 40 px down and only
# the in tangent changes (the point becomes free; its out tangent stays).
read -r hx hy < <(python3 - "$scene" "$(e2e_field map)" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
ox, oy, k = map(float, sys.argv[2].split(","))
p, tin = c["points"][1], c["tangents_in"][1]
x, y = p[0] - tin[0] / 3, p[1] - tin[1] / 3
print(round(ox + k * x), round(oy - k * y))
PY
)
e2e_drag "$hx" "$hy" "$hx" $((hy + 40))
e2e_until "the in tangent set" sh -c "grep -q 'status=.*Set the in tangent of point 1' '$E2E_REPORT'"
e2e_key ctrl+s
e2e_wait dirty '==' 0
python3 - "$scene" <<'PY' || e2e_fail "dragging the in handle did not set the in tangent alone"
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
p, t, tin = c["points"], c["tangents"], c["tangents_in"]
assert c["handle_types"][1] == "free", c["handle_types"]
out = [p[2][k] - p[1][k] for k in range(2)]
inn = [p[1][k] - p[0][k] for k in range(2)]
assert max(abs(t[1][k] - out[k]) for k in range(2)) < 1e-9, ("out unchanged", t[1], out)
assert max(abs(tin[1][k] - inn[k]) for k in range(2)) > 1.0, ("in moved", tin[1], inn)
print("in handle: in", tin[1], "out", t[1])
PY
e2e_key ctrl+z
e2e_wait dirty '==' 1

# Undo takes the type back in one step.
e2e_key ctrl+z
e2e_key ctrl+s
e2e_wait dirty '==' 0
python3 - "$scene" <<'PY' || e2e_fail "undo did not restore the auto type"
import json, sys
c = json.load(open(sys.argv[1]))["curve"]
assert c["handle_types"] == ["auto", "auto", "auto"], c["handle_types"]
PY

e2e_quit_with ctrl+q
echo "PASS: auto middle tangent, V menu -> vector, in handle dragged alone, one undo step"
