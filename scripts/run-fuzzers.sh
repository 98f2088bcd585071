#!/usr/bin/env bash
# Runs each libFuzzer harness of BUILD (make fuzz) for SECONDS, starting from
# its checked-in seed corpus. New corpus entries go to BUILD/corpus/<harness>,
# crashes to BUILD/findings/<harness>/. Exits 1 if any harness found one.
# FUZZ_KEEP_GOING=1 continues past crashes (libFuzzer -fork=1 -ignore_crashes=1).
set -uo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
cd "$(dirname "$0")/.."
status=0
for harness in scenario result jobfile request; do
  corpus="$build/corpus/$harness" findings="$build/findings/$harness"
  mkdir -p "$corpus" "$findings"
  extra=()
  [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && extra=(-fork=1 -ignore_crashes=1)
  [ -f "fuzz/$harness.dict" ] && extra+=(-dict="fuzz/$harness.dict")
  echo "fuzz: $harness for ${seconds}s" >&2
  "$build/fuzz/fuzz_$harness" "${extra[@]}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "fuzz/corpus/$harness" \
    >"$build/fuzz-$harness.log" 2>&1
  rc=$?
  # The last progress line: executions, coverage, corpus, oom/timeout/crash counts.
  grep -E "^#[0-9]+:|stat::number_of_executed_units|ERROR|SUMMARY" "$build/fuzz-$harness.log" | tail -n 3 >&2
  if [ $rc -ne 0 ] || ls "$findings" | grep -q .; then
    echo "fuzz: $harness found a problem (see $build/fuzz-$harness.log and $findings)" >&2
    status=1
  fi
done
exit $status
