#!/bin/sh
# Every elementary function orient computes is its own (src/core/libm.hpp), so that the
# binary and the web page write the same bits: no call of the C library's sin, cos, tan,
# atan2, atan, asin, acos, hypot, exp, log, log10, pow or cbrt anywhere in src/ but libm.
# Comments are left out; std::NAME( counts anywhere in the code, a bare NAME( only on a
# line without a string (where it is a word of a message, not a call).
#   sh check_libm.sh SRC_DIR
src=$1
found=$(find "$src" -name '*.cpp' -o -name '*.hpp' | grep -vE '/core/libm\.(c|h)pp$' | sort |
  xargs awk '
    { code = $0; sub(/\/\/.*/, "", code) }
    code ~ /std::(sin|cos|tan|atan2|atan|asin|acos|hypot|exp|exp2|log|log2|log10|pow|cbrt)[fl]?\(/ ||
    (code !~ /"/ && code ~ /(^|[^A-Za-z0-9_:.>])(sin|cos|tan|atan2|atan|asin|acos|hypot|exp|exp2|log|log2|log10|pow|cbrt)[fl]?\(/) {
      print FILENAME ":" FNR ": " $0
    }')
if [ -n "$found" ]; then
  echo "the C library's elementary functions, called outside src/core/libm:"
  echo "$found"
  exit 1
fi
echo "every sin, cos, atan2, hypot and pow in $src is orient's own (src/core/libm)"
