#!/usr/bin/env bash
# run.sh: run the fuzz targets of build-fuzz/ one after another (docs/fuzzing.md).
#
#   bash tests/fuzz/run.sh [LIBFUZZER_OPTION ...] [-- TARGET ...]
#
# e.g. `-max_total_time=600` (the 10-minute runs of docs/fuzzing.md) or
# `-runs=20000` (CI). Each target starts from its seeds (tests/fuzz/corpus/T)
# and regression inputs (tests/fuzz/regressions/T); what it finds new goes to
# build-fuzz/corpus/T, a crashing input to build-fuzz/artifacts/T/, its log to
# build-fuzz/logs/T.log. Exits non-zero when any target fails. BUILD (default
# build-fuzz) names the build folder.
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD:-build-fuzz}
options=() targets=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then shift; targets=("$@"); break; fi
  options+=("$1"); shift
done
[ ${#targets[@]} -gt 0 ] || targets=(ply obj mtl off stl scene camera path script ids)
status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t" "$build/logs" "tests/fuzz/regressions/$t"
  start=$(date +%s)
  "$build/fuzz_$t" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" \
    "${options[@]}" "$build/corpus/$t" "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t" > "$build/logs/$t.log" 2>&1
  rc=$?
  # The last status line: "#N DONE cov: ..." (or "#N: cov: ..." with -fork).
  last=$(grep -E '^#[0-9]+(:? +cov:|.*(DONE|pulse|NEW|REDUCE|INITED))' "$build/logs/$t.log" | tail -1)
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$build/logs/$t.log" | grep -oE '[0-9]+$')
  echo "fuzz $t: rc $rc, $(( $(date +%s) - start )) s, ${runs:-?} runs; ${last}"
  if [ $rc -ne 0 ]; then
    status=1
    grep -E 'ERROR|SUMMARY|Test unit written' "$build/logs/$t.log" | head -5
  fi
done
exit $status
