#!/usr/bin/env bash
# Installs the tools orient's presets and poses are checked against, for the oracle tests
# only: Blender as a Python module (bpy, about 400 MB) and SciPy into a virtual
# environment, evo into another, PySpark into a third (and a Java runtime from Debian when
# there is none), three.js with npm, all under build/oracles/ (never
# system-wide; orient never needs them).
#   bash scripts/oracles.sh        then   ctest --preset release -L oracle
# The versions are pinned so that a run can be repeated; bpy 5.0 needs Python 3.11.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/oracles
mkdir -p "$dir"

if [[ ! -x $dir/venv/bin/python ]]; then
  python3 -m venv "$dir/venv"
fi
"$dir/venv/bin/pip" install --quiet --disable-pip-version-check bpy==5.0.1 scipy==1.17.1 transforms3d==0.4.2

# evo (the trajectory tool) wants numpy 2, which bpy 5.0 does not take: a venv of its own.
if [[ ! -x $dir/evo/bin/python ]]; then
  python3 -m venv "$dir/evo"
fi
"$dir/evo/bin/pip" install --quiet --disable-pip-version-check evo==1.38.1

# PySpark for examples/spark_pipe.py's test (label spark), with the Java it runs on.
command -v java > /dev/null 2>&1 || bash scripts/apt-install.sh default-jre-headless
if [[ ! -x $dir/spark/bin/python ]]; then
  python3 -m venv "$dir/spark"
fi
"$dir/spark/bin/pip" install --quiet --disable-pip-version-check pyspark==3.5.7

mkdir -p "$dir/js"
if [[ ! -f $dir/js/node_modules/three/package.json ]]; then
  (cd "$dir/js" && npm install --silent --no-audit --no-fund --prefix . three@0.187.0 >/dev/null)
fi
# The web page's browser tests (label browser): Debian's Chromium, driven by playwright-core.
bash scripts/apt-install.sh chromium
if [[ ! -f $dir/js/node_modules/playwright-core/package.json ]]; then
  (cd "$dir/js" && npm install --silent --no-audit --no-fund --prefix . playwright-core@1.57.0 >/dev/null)
fi
echo "oracles installed in $dir: bpy $("$dir/venv/bin/python" -c 'import bpy; print(bpy.app.version_string)' 2>/dev/null), evo $("$dir/evo/bin/python" -c 'import evo; print(evo.__version__)'), three $(node -p "require('./$dir/js/node_modules/three/package.json').version"), pyspark $("$dir/spark/bin/python" -c 'import pyspark; print(pyspark.__version__)')"
