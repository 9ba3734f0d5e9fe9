#!/bin/sh
# A CSV file converted by orient over every core with GNU parallel, in order, the output
# byte-identical to one orient process's (header included):
#   examples/parallel.sh FILE [COMMAND [OPTIONS...]] > out.csv   (default: euler2quat)
#   examples/parallel.sh --check     (the self-test CTest runs; exits 77 without parallel)
# parallel cuts the file (--pipepart: byte ranges at line ends, read by each job from the
# file itself) and runs one orient a block. Only the first block holds the header line, so
# every job is told it (--header, the file's first line); every job but the first leaves
# the output header out (--headerless-output), and the outputs concatenate as they are.
# (The options are passed word by word: none may hold a space.) A failing job stops the
# run once the running jobs end (--halt soon: their output, the message with it, kept).
# orient's own --threads does the same inside one process, with less copying: prefer it on
# one machine (README, "More cores").
set -e
orient=${ORIENT:-orient}
command -v parallel > /dev/null 2>&1 || { echo "skipped: GNU parallel is not installed"; exit 77; }

convert() {  # FILE COMMAND...: the file through orient on every core, to standard output
  file=$1
  shift
  ORIENT_HEADER=$(head -n 1 "$file")
  ORIENT_ARGS="$*"
  export ORIENT ORIENT_HEADER ORIENT_ARGS
  ORIENT=$orient
  # {#} is the job's number: job 1 has the file's first block, and writes the header.
  parallel --pipepart -a "$file" --keep-order --block "${BLOCK:-1M}" --halt soon,fail=1 \
    'if [ {#} = 1 ]; then h=; else h=--headerless-output; fi; "$ORIENT" $ORIENT_ARGS --header "$ORIENT_HEADER" $h'
}

if [ "$1" != --check ]; then
  [ $# -ge 1 ] || { echo "usage: $0 FILE [COMMAND [OPTIONS...]]  |  $0 --check" >&2; exit 2; }
  file=$1
  shift
  [ $# -ge 1 ] || set -- euler2quat
  convert "$file" "$@"
  exit
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# A pass-through frame number before the angles: each job must be told the names.
awk 'BEGIN { print "frame,alpha,beta,gamma"
             for (i = 0; i < 20000; i++) printf "%d,%d,%d,%d\n", i, i % 360 - 180, i % 181 - 90, (7 * i) % 360 - 180 }' \
  > "$tmp/angles.csv"
"$orient" euler2quat < "$tmp/angles.csv" > "$tmp/one.csv"
BLOCK=64k convert "$tmp/angles.csv" euler2quat > "$tmp/parallel.csv"
cmp "$tmp/one.csv" "$tmp/parallel.csv"
# A bad record fails the run with orient's message and status.
printf '20000,1,2,x\n' >> "$tmp/angles.csv"
if BLOCK=64k convert "$tmp/angles.csv" euler2quat > /dev/null 2> "$tmp/err"; then
  echo "a bad record did not fail the run" >&2
  exit 1
fi
grep -q "not a number" "$tmp/err" || { echo "no orient message for a bad record:" >&2; cat "$tmp/err" >&2; exit 1; }
echo "parallel output identical to one process: $(wc -l < "$tmp/one.csv") lines; a bad record fails the run"
