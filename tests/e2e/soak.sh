#!/usr/bin/env bash
# The e2e tests under load (issue 12), not part of the default run: every *_e2e.sh script, RUNS
# times in a row (default 20), while BUSY shell loops (default 2, one per core of the CI machine)
# keep the CPUs saturated. A copy of the binary is tested, so a rebuild meanwhile changes nothing.
# Needs a display, like the e2e tests (scripts/dev test's Xvfb, or DISPLAY=:N).
#   usage: tests/e2e/soak.sh MOTIONPATH_BINARY [RUNS] [BUSY]
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${1:?usage: soak.sh MOTIONPATH_BINARY [RUNS] [BUSY]}
runs=${2:-20}
busy=${3:-2}

work=$(mktemp -d "${TMPDIR:-/tmp}/motionpath-soak.XXXXXX")
cp "$bin" "$work/motionpath"
loops=()
cleanup() {
    local pid
    for pid in "${loops[@]}"; do kill "$pid" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT
for _ in $(seq 1 "$busy"); do
    (while :; do :; done) &
    loops+=($!)
done

passed=0 failed=0 start=$SECONDS
for run in $(seq 1 "$runs"); do
    ok=1
    for script in "$here"/*_e2e.sh; do
        name=$(basename "$script" .sh)
        t0=$SECONDS
        # A failed run keeps its scratch dir (report, screenshots, editor log) and says where.
        if E2E_KEEP=failed bash "$script" "$work/motionpath" >"$work/$name.log" 2>&1; then
            echo "run $run: $name passed ($((SECONDS - t0)) s)"
        else
            ok=0
            echo "run $run: $name FAILED ($((SECONDS - t0)) s):"
            sed 's/^/    /' "$work/$name.log" | tail -n 15
        fi
    done
    if [ "$ok" = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
echo "soak: $passed of $runs runs passed, $failed failed, with $busy busy loops, $((SECONDS - start)) s"
[ "$failed" -eq 0 ]
