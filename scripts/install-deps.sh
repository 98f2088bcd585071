#!/usr/bin/env bash
# Installs the Debian 12 packages a make target needs, only those that are missing.
# Usage: install-deps.sh GROUP|PACKAGE...
#   run        compiler, CMake, nlohmann-json, CLI11, GDAL and PROJ: enough to build stwo
#              and run `make run` (CMake requires GDAL and PROJ at configure time)
#   test       run + GoogleTest and the outside tools the suite checks against (Python 3 with
#              matplotlib, numpy, pytest, pandas, PIL; pybind11; GDAL/PROJ command-line tools;
#              Chromium; ns-3)
#   bench      run + Google Benchmark
#   python     run + pybind11 and the Python headers (the `stwo` module)
#   reproduce  run + Python 3 with matplotlib (Figures 2-4)
#   cluster    run + Slurm and munge (`make test-cluster`)
#   fuzz       run + clang-14 and libFuzzer (`make fuzz`)
#   package    run + dpkg-dev and file (`make package`: dpkg-shlibdeps writes the Depends field)
#   tidy       run + clang-tidy-14 (`make tidy`)
# Any other word is taken as a Debian package name. Nothing is done, and nothing goes over the
# network, when every package is installed; otherwise apt-get installs the missing ones, as
# root or through sudo.
set -euo pipefail

group() {
  case "$1" in
    run) echo build-essential cmake pkg-config nlohmann-json3-dev libcli11-dev libgdal-dev libproj-dev \
             libcpp-httplib-dev libsqlite3-dev ;;  # stwo serve: HTTP (header-only) and SQLite
    test) group run; group python
          echo googletest libgtest-dev python3-matplotlib python3-pytest python3-pandas python3-pil \
               gdal-bin proj-bin chromium ns3 libns3-dev clang-format-14 ;;
    bench) group run; echo libbenchmark-dev ;;
    python) group run; echo python3 pybind11-dev python3-dev python3-numpy ;;
    reproduce) group run; echo python3 python3-matplotlib ;;
    cluster) group run; echo python3 slurm-wlm munge ;;
    fuzz) group run; echo clang-14 libfuzzer-14-dev libclang-rt-14-dev ;;
    package) group run; echo dpkg-dev file ;;
    tidy) group run; echo clang-tidy-14 ;;
    *) echo "$1" ;;
  esac
}

[ $# -gt 0 ] || set -- run
packages=()
for arg in "$@"; do
  # shellcheck disable=SC2207  # package names have no spaces
  packages+=($(group "$arg"))
done
missing=()
for p in "${packages[@]}"; do
  case " ${missing[*]:-} " in *" $p "*) continue ;; esac
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
