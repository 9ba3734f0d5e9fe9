#!/bin/sh
# Runs one oracle test with the tools scripts/oracles.sh installed in DIR, or skips it
# (exit 77, CTest's SKIP_RETURN_CODE) with a message saying how to install them.
#   run.sh DIR blender|three|scipy_*|evo_* ORIENT
dir=$1 test=$2 orient=$3
here=$(dirname "$0")
if [ "$test" = three ]; then
  command -v node >/dev/null 2>&1 || { echo "skipped: node is not installed"; exit 77; }
  exec node "$here/three.mjs" "$orient" "$dir/js"
fi
python="$dir/venv/bin/python"
case $test in evo_*) python="$dir/evo/bin/python" ;; esac  # evo wants numpy 2, bpy numpy 1
[ -x "$python" ] || { echo "skipped: no $python; bash scripts/oracles.sh installs bpy, scipy, evo and three"; exit 77; }
exec "$python" -W ignore "$here/$test.py" "$orient"
