#!/bin/sh
# examples/spark_pipe.py on PySpark in local[2]: a CSV with a pass-through column cut into
# 4 partitions gives, concatenated, the bytes of one orient process; a first partition of
# the header line alone still gives the header once; a bad record fails the job with
# orient's message. Skipped (77) without the PySpark scripts/oracles.sh installs, or Java.
#   check_spark.sh ORACLES_DIR ORIENT
set -e
python=$1/spark/bin/python
orient=$2
here=$(dirname "$0")
example=$here/../../examples/spark_pipe.py
[ -x "$python" ] && "$python" -c 'import pyspark' 2> /dev/null ||
  { echo "skipped: PySpark is not installed (bash scripts/oracles.sh)"; exit 77; }
command -v java > /dev/null 2>&1 || { echo "skipped: no Java runtime (bash scripts/oracles.sh)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

awk 'BEGIN { print "frame,alpha,beta,gamma"
             for (i = 0; i < 200000; i++) printf "%d,%d,%.3f,%d\n", i, i % 360 - 180, (i % 1801) / 10 - 90, (7 * i) % 360 - 180 }' \
  > "$tmp/angles.csv"
"$orient" euler2quat < "$tmp/angles.csv" > "$tmp/one.csv"
"$python" "$example" "$tmp/angles.csv" "$tmp/out" --partitions 4 --master 'local[2]' --orient "$orient" 2> "$tmp/log" ||
  { cat "$tmp/log"; exit 1; }
parts=$(ls "$tmp/out"/part-* | wc -l)
[ "$parts" -ge 4 ] || { echo "expected at least 4 part files, found $parts"; exit 1; }
cat "$tmp/out"/part-* > "$tmp/spark.csv"
cmp "$tmp/one.csv" "$tmp/spark.csv"
echo "spark: $parts partitions, $(wc -l < "$tmp/spark.csv") lines identical to one process"

# Three records in 8 partitions: the first holds the header line alone.
head -n 4 "$tmp/angles.csv" > "$tmp/small.csv"
"$orient" euler2quat < "$tmp/small.csv" > "$tmp/small-one.csv"
"$python" "$example" "$tmp/small.csv" "$tmp/small-out" --partitions 8 --orient "$orient" 2> "$tmp/log" ||
  { cat "$tmp/log"; exit 1; }
cat "$tmp/small-out"/part-* > "$tmp/small-spark.csv"
cmp "$tmp/small-one.csv" "$tmp/small-spark.csv"
echo "spark: a first partition of the header alone: identical"

# Another command with its options after --, and a bad record failing the job.
"$orient" euler2mat --to-row-vectors < "$tmp/small.csv" > "$tmp/mat-one.csv"
"$python" "$example" "$tmp/small.csv" "$tmp/mat-out" --partitions 2 --orient "$orient" -- euler2mat --to-row-vectors 2> "$tmp/log" ||
  { cat "$tmp/log"; exit 1; }
cat "$tmp/mat-out"/part-* | cmp "$tmp/mat-one.csv" -
printf '200000,1,x,3\n' >> "$tmp/angles.csv"
if "$python" "$example" "$tmp/angles.csv" "$tmp/bad" --partitions 4 --orient "$orient" > "$tmp/log" 2>&1; then
  echo "a bad record did not fail the job"
  exit 1
fi
grep -q "exited with status 3 on partition [0-9]* (lines counted in the partition): orient: stdin:[0-9]*:[0-9]*: not a number: .x" "$tmp/log" ||
  { echo "the job's failure does not give orient's message:"; grep -i "orient" "$tmp/log" | head -5; exit 1; }
echo "spark: a bad record fails the job with orient's message"
