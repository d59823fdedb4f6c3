#!/usr/bin/env bash
# End to end: a bad scene on the command line opens an empty scene and says why in the status
# bar; the editor does not crash and leaves the file alone.
#   usage: bad_file_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
bad="$E2E_TMP/bad.json"
printf '{"version": 1, "curve": {"kind": "linear", "points": [[0, 0], [1e999, 2]]}}' >"$bad"
before=$(sha256sum "$bad")
e2e_start "$bin" "$bad" --window-size 1100x700
says_could_not_open() { case "$(e2e_status)" in "Could not open $bad"*) return 0 ;; esac; return 1; }
e2e_until "the error in the status bar" says_could_not_open
e2e_frames 2
kill -0 "$E2E_PID" 2>/dev/null || e2e_fail "the editor died on a bad file"
e2e_shot "$E2E_TMP/bad.png"
# The status bar (bottom strip) shows the error in the error colour.
errors=$(e2e_count "$E2E_TMP/bad.png" 0 $((E2E_H - 30)) "$E2E_W" 30 '#ff7373')
[ "$errors" -ge 40 ] || e2e_fail "no error in the status bar ($errors pixels)"
[ "$(sha256sum "$bad")" = "$before" ] || e2e_fail "the bad file was changed"
# Nothing was edited, so Ctrl+Q quits at once, cleanly.
e2e_quit_with ctrl+q
echo "PASS: bad file reported ($errors error pixels), file untouched, clean quit"
