#!/bin/sh
# The web page's tests (check_web.js) against the native binary; label browser. Skipped
# (77) without the page (bash scripts/build-web.sh), Chromium or playwright-core (both
# installed by scripts/oracles.sh).
#   check_web.sh WEB_DIR ORIENT ORACLES_DIR
set -e
web=$1 orient=$2 oracles=$3
[ -f "$web/orient.wasm" ] || { echo "skipped: the page is not built (bash scripts/build-web.sh)"; exit 77; }
[ -x /usr/bin/chromium ] || { echo "skipped: no /usr/bin/chromium (bash scripts/oracles.sh)"; exit 77; }
[ -d "$oracles/js/node_modules/playwright-core" ] || { echo "skipped: no playwright-core (bash scripts/oracles.sh)"; exit 77; }
exec node "$(dirname "$0")/check_web.js" "$(cd "$web" && pwd)" "$orient" "$(cd "$oracles/js" && pwd)"
