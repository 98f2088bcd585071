#!/usr/bin/env bash
# Plans, exports the ns-2 trace and lets ns-3 (stwo_ns3_check) replay it:
# the default scenario at N = 200 with STWO, and a scenario with waits,
# late departures and half-second steps.
set -euo pipefail
stwo=$1 check=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
"$stwo" plan --method stwo --uavs 200 --no-timing --out default.json >/dev/null
"$stwo" export default.json --format ns2 --out default.ns2 >/dev/null
"$check" default.json default.ns2 1
"$stwo" scenario --uavs 30 --out waits.json >/dev/null
/usr/bin/python3 - <<'PY'
import json
s = json.load(open("waits.json"))
s["motion"]["allow_wait"] = True
for k, u in enumerate(s["uavs"]):
    u["departure"] = 3 * k
json.dump(s, open("waits.json", "w"))
PY
"$stwo" plan --scenario waits.json --method stwo --no-timing --out waits-result.json >/dev/null
"$stwo" export waits-result.json --format ns2 --step-s 0.5 --out waits.ns2 >/dev/null
"$check" waits-result.json waits.ns2 0.5
