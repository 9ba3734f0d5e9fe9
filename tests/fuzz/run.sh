#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer (clang-14 from Debian, installed if missing), with
# AddressSanitizer and UndefinedBehaviorSanitizer:
#   bash tests/fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]     (default 60; all targets)
# Each target starts from tests/fuzz/corpus (copied, so the repository is not changed) and
# the crashes kept in tests/fuzz/crashes. Any finding fails the run: its input is left in
# build/fuzz/findings/ (copy it to tests/fuzz/crashes/ with the fix). See README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(csv jsonl json text detect)

bash tests/fuzz/install-clang.sh
build=build/fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DORIENT_FUZZ=ON -DORIENT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target "${targets[@]/#/orient_fuzz_}" >/dev/null
mkdir -p "$build/findings"
status=0
passed=0 failed=0
for t in "${targets[@]}"; do
  work="$build/corpus-$t"
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/* tests/fuzz/crashes/* "$work"/ 2>/dev/null || true
  rm -f "$work/README.md"
  echo "fuzz: $t for ${seconds}s"
  if ! "$build/orient_fuzz_$t" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/findings/$t-" \
       > "$build/$t.log" 2>&1; then
    echo "fuzz: $t FOUND A FAILURE; its log: $build/$t.log; inputs: $build/findings/"
    tail -40 "$build/$t.log"
    status=1
    failed=$((failed + 1))
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$t.log" | tr '\n' ' '
    echo
    passed=$((passed + 1))
  fi
done
echo "fuzz: $passed passed, $failed failed"
exit $status
