#!/usr/bin/env bash
# Byte-identity of plans between two stwo binaries, for refactors:
#   scripts/same-results.sh OLD/stwo NEW/stwo
# Plans the default scenario with every method, and STWO and Optical with own
# traffic, a handover cost, --suboptimality, every --cost-to-go option, a small
# table budget, --no-tables and a generated congested city; prints "same" or
# "DIFF" per run and exits 1 on any difference (result files or exit status).
set -uo pipefail
old=$(realpath "$1") new=$(realpath "$2")
dir=$(mktemp -d /tmp/stwo-same-XXXXXX)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$new" generate --seed 5 --width 60 --height 60 --uavs 30 --goals 3 --departure-window 40 --bs-agg-gbps 5 \
  --out city.json >/dev/null 2>&1 || { echo "same-results: generate failed" >&2; exit 2; }
fail=0
run() {
  local name=$1
  shift
  "$old" "$@" --no-timing --out "old-$name.json" >/dev/null 2>&1
  local a=$?
  "$new" "$@" --no-timing --out "new-$name.json" >/dev/null 2>&1
  local b=$?
  if [ "$a" != "$b" ] || ! cmp -s "old-$name.json" "new-$name.json"; then
    echo "DIFF $name (exit $a / $b)"
    fail=1
  else
    echo "same $name"
  fi
}
# Every method both binaries know (a method added since OLD has nothing to compare with).
names() { "$1" methods --format json | /usr/bin/python3 -c 'import json,sys; print("\n".join(r["name"] for r in json.load(sys.stdin)))'; }
for m in $(comm -12 <(names "$old" | sort) <(names "$new" | sort)); do
  run "default-$m" plan --method "$m"
done
for m in optical stwo; do
  run "own-$m" plan --method "$m" --own-traffic
  run "handover-$m" plan --method "$m" --handover-cost 50 --uavs 40
  run "eps-$m" plan --method "$m" --suboptimality 0.05
  run "regions-$m" plan --method "$m" --cost-to-go regions
  run "coarse-$m" plan --method "$m" --cost-to-go coarse --uavs 60
  run "budget-$m" plan --method "$m" --table-memory-mb 4
  run "city-$m" plan --method "$m" --scenario city.json
  run "no-tables-$m" plan --method "$m" --no-tables --uavs 50
done
exit $fail
