#!/usr/bin/env bash
# Installs the build into a temporary prefix and uses it as a consumer would (docs/INSTALL.md):
# the installed layout, examples/consumer through find_package(stwo) and through pkg-config alone,
# its plan against the installed `stwo plan` on the same scenario, and the installed binaries.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "consumer_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
for f in bin/stwo bin/stwo-geo lib/libstwo_model.a lib/libstwo_search.a lib/libstwo_run.a lib/cmake/stwo/stwoConfig.cmake \
         lib/cmake/stwo/stwoConfigVersion.cmake lib/cmake/stwo/stwoTargets.cmake lib/pkgconfig/stwo.pc \
         share/stwo/tools/report.py include/stwo/search/planners.hpp; do
  [ -e "$prefix/$f" ] || fail "cmake --install did not write $f"
done
# Exactly the public headers: src/stwo's *.hpp, nothing else (no sources, no CLI headers).
diff <(cd "$src/src" && find stwo -name '*.hpp' | sort) <(cd "$prefix/include" && find . -type f | sed 's|^\./||' | sort) \
  || fail "include/ differs from src/stwo's headers (< only in src, > only installed)"
[ ! -e "$prefix/include/cli" ] || fail "the CLI's headers were installed"
[ -z "$(find "$prefix/include" -type d -empty)" ] || fail "empty directories under include/: $(find "$prefix/include" -type d -empty)"

# ccache, where installed, makes reruns cheap: paths under $tmp are hashed relative to it.
launcher=() cxx=(g++)
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$tmp
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache) cxx=(ccache g++)
fi
# The two consumer builds in parallel (one translation unit each).
cmake -S "$src/examples/consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      "${launcher[@]}" >"$tmp/consumer.log" 2>&1 && cmake --build "$tmp/consumer" -j 2 >>"$tmp/consumer.log" 2>&1 &
cmake_build=$!
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
pc_flags=$(pkg-config --cflags --libs stwo) || fail "pkg-config --cflags --libs stwo failed"
# shellcheck disable=SC2086  # pkg-config's output is a list of words
"${cxx[@]}" -O2 -o "$tmp/consumer_pc" "$src/examples/consumer/main.cpp" $pc_flags 2>"$tmp/pc.log" \
  || { cat "$tmp/pc.log" >&2; fail "g++ main.cpp \$(pkg-config --cflags --libs stwo) failed"; }
wait "$cmake_build" || { cat "$tmp/consumer.log" >&2; fail "examples/consumer did not configure or build"; }

# The reference: the installed binary's result file for the same scenario, summed the same way
# (UAV order, doubles; the result file keeps every bit of each cost). ARGS: stwo plan's scenario options.
reference() {
  "$prefix/bin/stwo" plan --method stwo "$@" --no-timing --out "$tmp/plan.json" 2>/dev/null \
    || fail "$prefix/bin/stwo plan $* failed"
  /usr/bin/python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
if not r["uavs"]:
    sys.exit("consumer_test: stwo plan planned no UAVs")
total = 0.0
for u in r["uavs"]:
    total += u["cost"]
print("stwo: %d UAVs planned, total cost %.17g, peak load %.17g" % (len(r["uavs"]), total, r["metrics"]["peak_load"]))
' "$tmp/plan.json"
}
# CONSUMER EXPECTED [UAVS]: the consumer's line for the default scenario (with UAVS regenerated UAVs).
check_consumer() {
  local got
  got=$("$1" "${@:3}") || fail "$1 ${*:3} exited with $?"
  [ "$got" = "$2" ] || fail "$1 ${*:3} printed \"$got\", stwo plan gives \"$2\""
}
expected=$(reference)
expected_20=$(reference --uavs 20)
check_consumer "$tmp/consumer/stwo_consumer" "$expected"
check_consumer "$tmp/consumer_pc" "$expected"
check_consumer "$tmp/consumer/stwo_consumer" "$expected_20" 20

"$prefix/bin/stwo" --help >/dev/null || fail "$prefix/bin/stwo --help failed"
"$prefix/bin/stwo-geo" --help >/dev/null || fail "$prefix/bin/stwo-geo --help failed"
echo "consumer_test: installed, both consumers print \"$expected\""
