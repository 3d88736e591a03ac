#!/usr/bin/env bash
# Side-by-side timing of `regolith segment` and scikit-image's watershed
# (Debian's python3-skimage, installed here if missing) on the same synthetic
# CT volume, in one run, alternating, and the ratio of their wall times.
# Usage: bench/compare-skimage.sh [SIZE (default 400)] [REPEATS (default 2)]
set -euo pipefail
cd "$(dirname "$0")/.."
size="${1:-400}"
repeats="${2:-2}"
if ! /usr/bin/python3 -c "import skimage, scipy" 2>/dev/null; then
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq python3-skimage python3-scipy
fi
cmake --build --preset release --target regolith >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
./build/release/apps/regolith phantom --size "$size" --diameter 30 --out "$work/ct.mhd" --truth "$work/truth.mhd"
for run in $(seq "$repeats"); do
  start=$(date +%s.%N)
  ./build/release/apps/regolith segment "$work/ct.mhd" --out "$work/grains.h5" --quiet
  end=$(date +%s.%N)
  regolith_s=$(echo "$end - $start" | bc)
  skimage_s=$(/usr/bin/python3 bench/skimage_watershed.py "$work/ct.mhd")
  echo "run $run: regolith segment ${regolith_s} s, scikit-image ${skimage_s} s, ratio skimage/regolith $(echo "scale=2; $skimage_s / $regolith_s" | bc)"
done
