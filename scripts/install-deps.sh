#!/usr/bin/env bash
# Installs the Debian 12 packages stwo needs, only those that are missing.
# Runs as root (or through sudo when available); does nothing when all are present.
set -euo pipefail
packages=(build-essential cmake nlohmann-json3-dev libcli11-dev googletest libgtest-dev
          libbenchmark-dev python3 python3-matplotlib
          libgdal-dev gdal-bin proj-bin)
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
