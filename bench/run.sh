#!/usr/bin/env bash
# Measures orient against the floor (bench/floor.cpp) in one run, and prints the ratios:
#   bash bench/run.sh [ROWS]        (default 1000000)
# Each program runs 7 times on the same file; the best wall time counts. The programs
# compared with each other run in turn (the floor, then orient, then the floor...), so
# that a busy minute on a shared machine slows them alike. Peak RSS (GNU time's %M) is
# measured for orient at 250k and 2M rows.
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-1000000}
build=build/bench
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DORIENT_BUILD_BENCH=ON \
      -DORIENT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 >/dev/null
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
for kind in csv jsonl jsonl-objects csv-header; do
  "$build/orient_bench_gen" "$rows" "$kind" > "$data/$kind"
done

rss() {  # peak resident set in KiB
  local input=$1; shift
  { /usr/bin/time -f "%M" "$@" < "$input" > /dev/null; } 2>&1 | tail -1
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

declare -A fastest
measure() {  # once: NAME INPUT COMMAND...; fastest[NAME] keeps the best wall-clock seconds
  local name=$1 input=$2
  shift 2
  local start=$EPOCHREALTIME
  "$@" < "$input" > /dev/null
  local t
  t=$(awk -v s="$start" -v e="$EPOCHREALTIME" 'BEGIN { printf "%.4f", e - s }')
  fastest[$name]=$(awk -v a="$t" -v b="${fastest[$name]:-999999}" 'BEGIN { print (a < b) ? a : b }')
}

orient="$build/orient"
for _ in 1 2 3 4 5 6 7; do
  measure floor "$data/csv" "$build/orient_bench_floor"
  measure csv "$data/csv" "$orient" euler2quat
  measure csv_exact "$data/csv" "$orient" euler2quat --exact
  measure csv_header "$data/csv-header" "$orient" euler2quat
  measure jsonl "$data/jsonl" "$orient" euler2quat
  measure jsonl_objects "$data/jsonl-objects" "$orient" euler2quat
  measure dom "$data/jsonl" "$build/orient_bench_json_designs" dom
  measure sax "$data/jsonl" "$build/orient_bench_json_designs" sax
done
floor=${fastest[floor]} csv=${fastest[csv]} csv_exact=${fastest[csv_exact]} csv_header=${fastest[csv_header]}
jsonl=${fastest[jsonl]} jsonl_objects=${fastest[jsonl_objects]} dom=${fastest[dom]} sax=${fastest[sax]}

"$build/orient_bench_gen" 250000 csv > "$data/small"
"$build/orient_bench_gen" 2000000 csv > "$data/large"
rss_small=$(rss "$data/small" "$orient" euler2quat)
rss_large=$(rss "$data/large" "$orient" euler2quat)
rss_jsonl=$(rss "$data/jsonl" "$orient" euler2quat --output-format json)
# interp: keyframes (a time, then Euler angles) resampled twice per keyframe interval.
awk -F, '{ print NR "," $0 }' "$data/small" > "$data/keys-small"
awk -F, '{ print NR "," $0 }' "$data/large" > "$data/keys-large"
rss_interp_small=$(rss "$data/keys-small" "$orient" interp --from euler --method squad --dt 0.5)
rss_interp_large=$(rss "$data/keys-large" "$orient" interp --from euler --method squad --dt 0.5)

# Start-up: a shell loop calling orient once per value, against /bin/true the same way.
calls() {  # best of 7 wall-clock seconds of 300 calls of: $@
  local b=999999
  for _ in 1 2 3 4 5 6 7; do
    local start=$EPOCHREALTIME
    for _ in $(seq 300); do "$@" > /dev/null; done
    local t
    t=$(awk -v s="$start" -v e="$EPOCHREALTIME" 'BEGIN { printf "%.4f", e - s }')
    b=$(awk -v a="$t" -v b="$b" 'BEGIN { print (a < b) ? a : b }')
  done
  echo "$b"
}
# --threads: two threads against one on the same rows, the outputs compared byte for byte;
# the serial part (one thread reading and cutting the blocks) on its own.
for _ in 1 2 3 4 5 6 7; do
  measure threads1_csv "$data/csv" "$orient" euler2quat --threads 1
  measure threads2_csv "$data/csv" "$orient" euler2quat --threads 2
  measure threads1_jsonl "$data/jsonl" "$orient" euler2quat --threads 1
  measure threads2_jsonl "$data/jsonl" "$orient" euler2quat --threads 2
done
threads1_csv=${fastest[threads1_csv]} threads2_csv=${fastest[threads2_csv]}
threads1_jsonl=${fastest[threads1_jsonl]} threads2_jsonl=${fastest[threads2_jsonl]}
identical=yes
for kind in csv jsonl csv-header jsonl-objects; do
  cmp -s <("$orient" euler2quat < "$data/$kind") <("$orient" euler2quat --threads 2 < "$data/$kind") || identical=NO
  cmp -s <("$orient" euler2quat --keep-going --output-format json < "$data/$kind") \
         <("$orient" euler2quat --keep-going --output-format json --threads 2 --block-size 4096 < "$data/$kind") || identical=NO
done
split_only=$("$build/orient_bench_blocks" 262144 < "$data/csv" | cut -d' ' -f1)
true_calls=$(calls /bin/true)
one_value=$(calls "$orient" euler2quat 10 20 30)

echo "rows: $rows; $(nproc) cores; $(uname -m); $(g++ --version | head -1)"
echo "floor (from_chars, quaternion, to_chars, no checks), CSV:   ${floor} s"
echo "orient euler2quat, CSV:                 ${csv} s   ratio to floor $(ratio "$csv" "$floor")  (target <= 1.15)"
echo "orient euler2quat --exact, CSV:         ${csv_exact} s   ratio to floor $(ratio "$csv_exact" "$floor")  (no cleaning of numbers)"
echo "orient euler2quat, CSV with a header:   ${csv_header} s   ratio to floor $(ratio "$csv_header" "$floor")"
echo "orient euler2quat, JSON Lines arrays:   ${jsonl} s   ratio to orient CSV $(ratio "$jsonl" "$csv")  (target <= 1.45)"
echo "orient euler2quat, JSON Lines objects:  ${jsonl_objects} s   ratio to orient CSV $(ratio "$jsonl_objects" "$csv")"
echo "design: nlohmann DOM per line, JSONL:   ${dom} s   ratio to orient CSV $(ratio "$dom" "$csv")"
echo "design: nlohmann SAX per line, JSONL:   ${sax} s   ratio to orient CSV $(ratio "$sax" "$csv")"
echo "--threads 2 against --threads 1, CSV:           ${threads2_csv} s   speed-up $(ratio "$threads1_csv" "$threads2_csv")  (target >= 1.8)"
echo "--threads 2 against --threads 1, JSON Lines:    ${threads2_jsonl} s   speed-up $(ratio "$threads1_jsonl" "$threads2_jsonl")  (target >= 1.8)"
echo "  outputs byte-identical to one thread (4 inputs, 2 output forms): $identical"
echo "  serial part (reading and cutting CSV blocks, no work): ${split_only} s, $(awk -v a="$split_only" -v b="$threads1_csv" 'BEGIN { printf "%.1f%%", 100 * a / b }') of one thread's run"
echo "  16 cores, estimated: speed-up $(awk -v t1="$threads1_csv" -v t2="$threads2_csv" -v s="$split_only" 'BEGIN { e = t1 / (2 * t2); w = t1 / (16 * e); printf "%.1f", t1 / (w > s ? w : s) }') (the workers at the 2-thread efficiency, bounded by the serial part; writing to a pipe costs more)"
echo "one-value call (orient euler2quat 10 20 30), 300 calls: ${one_value} s   ratio to /bin/true $(ratio "$one_value" "$true_calls")  (target <= 2.5)"
echo "peak RSS, CSV 250k rows: ${rss_small} KiB; 2M rows: ${rss_large} KiB; growth $((rss_large - rss_small)) KiB (targets < 16384, growth < 1024)"
echo "peak RSS, JSONL -> JSON document, $rows rows: ${rss_jsonl} KiB"
echo "peak RSS, interp --method squad --dt 0.5, 250k keyframes: ${rss_interp_small} KiB; 2M: ${rss_interp_large} KiB"
