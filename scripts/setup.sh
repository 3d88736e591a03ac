#!/usr/bin/env bash
# Installs, from Debian packages only, whatever regolith needs to build and test
# that is not already on the machine. Idempotent: a second run installs nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev        # small fixed-size linear algebra (inertia tensors, quaternions)
  libtbb-dev           # oneTBB: data-parallel sweeps over pairs and clumps
  libhdf5-dev          # grain libraries and snapshots (preprocessing, scenarios)
  libbenchmark-dev     # Google Benchmark: bench/
  libgtest-dev         # GoogleTest: tests/
  libtomlplusplus-dev  # TOML scenario files
  libcli11-dev         # command-line parsing of the regolith tool
  nlohmann-json3-dev   # JSON reports
  libtiff-dev          # multi-page TIFF volumes (micro-CT stacks, label volumes)
  zlib1g-dev           # compressed MetaImage volumes
  python3-matplotlib   # the PNG plots of --plots (scripts/plot_*.py)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
