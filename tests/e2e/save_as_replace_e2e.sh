#!/usr/bin/env bash
# End to end: Save As onto an existing file asks "Replace file?" first. Edit the scene, Ctrl+Shift+S,
# type the name of another existing file, Enter: the question is shown and the file is untouched;
# Escape answers no: the file keeps its bytes, the scene stays unsaved, the status says so. Save As
# to a new name saves without asking.
#   usage: save_as_replace_e2e.sh MOTIONPATH_BINARY
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=e2e_lib.sh
source "$here/e2e_lib.sh"
e2e_require

bin=$1
e2e_init
scene="$E2E_TMP/mine.json"
other="$E2E_TMP/other.json"
cp "$root/assets/scenes/demo.json" "$scene"
cp "$root/assets/scenes/bezier.json" "$other"
before=$(sha256sum "$other" | cut -d' ' -f1)
e2e_start "$bin" "$scene" --window-size 1280x800

# An edit: a point added by a click on the empty canvas.
read -r cx cy < <(e2e_at 0.55 0.2)
e2e_click "$cx" "$cy"
e2e_wait dirty '==' 1

save_as() { # PATH
    e2e_key ctrl+shift+s
    e2e_wait modal '==' 1
    e2e_key ctrl+a
    e2e_xdo type --delay 20 "$1"
    e2e_key Return
}

save_as "$other"
e2e_wait replacing '==' 1
[ "$(sha256sum "$other" | cut -d' ' -f1)" = "$before" ] || e2e_fail "$other changed before the answer"
e2e_key Escape
e2e_wait replacing '==' 0
e2e_wait modal '==' 0
[ "$(sha256sum "$other" | cut -d' ' -f1)" = "$before" ] || e2e_fail "$other was replaced after No"
e2e_check dirty '==' 1 || e2e_fail "the scene is marked saved though nothing was saved"
case "$(e2e_status)" in
*"Not saved"*"left as it is"*) ;;
*) e2e_fail "status: $(e2e_status)" ;;
esac

fresh="$E2E_TMP/fresh.json"
save_as "$fresh"
e2e_wait dirty '==' 0
e2e_wait_file "$fresh"
e2e_check replacing '==' 0 || e2e_fail "a new name asked to replace"
"$bin" info "$fresh" >/dev/null || e2e_fail "the new file does not read"
echo "PASS: Save As asked before replacing $other, No left it alone, a new name saved directly"
