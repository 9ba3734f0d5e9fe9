#!/bin/sh
# One golden case: CASE/cmd holds orient's arguments (or "SHELL ..." for a pipeline that
# starts with orient), CASE/in its standard input, CASE/out the expected standard output,
# CASE/status the expected exit status (0 if absent), CASE/err lines that standard error
# must contain (and when absent, standard error must be empty).
set -u
case_dir=$1
ORIENT=$2
export ORIENT
cmd=$(cat "$case_dir/cmd")
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
case $cmd in
  SHELL*) sh -c "\"\$ORIENT\" ${cmd#SHELL }" < "$case_dir/in" > "$out" 2> "$err" ;;
  *) # shellcheck disable=SC2086
     "$ORIENT" $cmd < "$case_dir/in" > "$out" 2> "$err" ;;
esac
status=$?
fail=0
expected_status=$(cat "$case_dir/status" 2>/dev/null || echo 0)
if [ "$status" != "$expected_status" ]; then
  echo "exit status $status, expected $expected_status"
  fail=1
fi
if ! cmp -s "$out" "$case_dir/out"; then
  echo "standard output differs from $case_dir/out:"
  diff "$case_dir/out" "$out"
  fail=1
fi
if [ -f "$case_dir/err" ]; then
  while IFS= read -r line; do
    if ! grep -qF -- "$line" "$err"; then
      echo "standard error lacks: $line"
      fail=1
    fi
  done < "$case_dir/err"
elif [ -s "$err" ]; then
  echo "unexpected standard error:"
  cat "$err"
  fail=1
fi
[ $fail = 0 ] || { echo "--- stderr was:"; cat "$err"; }
exit $fail
