#!/usr/bin/env bash
# Installs the Debian 12 packages stwo needs, only those that are missing.
# Usage: install-deps.sh [EXTRA-PACKAGE...]. Runs as root (or through sudo when available); does nothing when all are present.
set -euo pipefail
packages=(build-essential cmake nlohmann-json3-dev libcli11-dev googletest libgtest-dev
          libbenchmark-dev python3 python3-matplotlib)
packages+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas)  # the Python module (python/)
packages+=(libcpp-httplib-dev libsqlite3-dev)  # stwo serve: HTTP (header-only) and SQLite
packages+=("$@")  # extra packages a make target needs (test-cluster: slurm-wlm munge; fuzz: clang-14 libfuzzer-14-dev)
# Exports (PROJ, GDAL), the ns-3 trace check, the report's browser tests.
packages+=(pkg-config libproj-dev proj-bin libgdal-dev gdal-bin ns3 libns3-dev chromium python3-pil)
missing=()
for p in "${packages[@]}"; do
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
