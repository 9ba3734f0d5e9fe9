#!/usr/bin/env bash
# Installs the tools whose conventions orient's presets encode, for the oracle tests only:
# Blender as a Python module (bpy, about 400 MB) and SciPy into a virtual environment,
# three.js with npm, all under build/oracles/ (never system-wide; orient never needs them).
#   bash scripts/oracles.sh        then   ctest --preset release -L oracle
# The versions are pinned so that a run can be repeated; bpy 5.0 needs Python 3.11.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/oracles
mkdir -p "$dir"

if [[ ! -x $dir/venv/bin/python ]]; then
  python3 -m venv "$dir/venv"
fi
"$dir/venv/bin/pip" install --quiet --disable-pip-version-check bpy==5.0.1 scipy==1.17.1

mkdir -p "$dir/js"
if [[ ! -f $dir/js/node_modules/three/package.json ]]; then
  (cd "$dir/js" && npm install --silent --no-audit --no-fund --prefix . three@0.187.0 >/dev/null)
fi
echo "oracles installed in $dir: bpy $("$dir/venv/bin/python" -c 'import bpy; print(bpy.app.version_string)' 2>/dev/null), three $(node -p "require('./$dir/js/node_modules/three/package.json').version")"
