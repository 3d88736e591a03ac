#!/bin/sh
# The collapse-test validation runs of docs/validation.md (Figs. 22-27 of the
# paper). Each sweep is resumable: rerun the script and finished points are
# skipped. Usage: validation/collapse-sweeps.sh [PART] with PART one of
#   fig22 (600 grains, K = 1, 2, 5, 10), fig24-26 (300 grains, K = 1: friction,
#   stiffness, restitution), fig24-k10 (300 grains, K = 10: friction, stiffness, restitution),
#   floors (300 spheres on the three floors), fig27 (3000 grains, K = 1 and 10),
#   scatter-k10 (600 ten-sphere clumps, two more seeds),
# or nothing for all. Output in validation-runs/.
set -eu
cd "$(dirname "$0")/.."
R=${REGOLITH:-./build/release/apps/regolith}  # REGOLITH=path: another build
OUT=validation-runs
part=${1:-all}
run() { [ "$part" = all ] || [ "$part" = "$1" ]; }

run fig22 && $R sweep --preset paper --vary elements=1,2,5,10 --jobs 1 --checkpoint-every 0.05 --out $OUT/fig22-600
if run fig24-26; then
  $R sweep --preset paper --set grains=300 --set elements=1 --vary contact.friction_deg=5,15,27,40 --out $OUT/fig24-k1
  $R sweep --preset paper --set grains=300 --set elements=1 --set time_step=0 --vary contact.stiffness_scale=0.1,1,10 \
    --out $OUT/fig25-k1
  $R sweep --preset paper --set grains=300 --set elements=1 --set time_step=0 --vary contact.restitution=0.1,0.5,0.9 --out $OUT/fig26-k1
fi
if run fig24-k10; then
  $R sweep --preset paper --set grains=300 --set elements=10 --vary contact.friction_deg=5,15,27,40 \
    --jobs 1 --checkpoint-every 0.05 --out $OUT/fig24-k10
  $R sweep --preset paper --set grains=300 --set elements=10 --set time_step=0 \
    --vary contact.stiffness_scale=0.1,1,10 --jobs 1 --checkpoint-every 0.05 --out $OUT/fig25-k10
  $R sweep --preset paper --set grains=300 --set elements=10 --set time_step=0 \
    --vary contact.restitution=0.1,0.5,0.9 --jobs 1 --checkpoint-every 0.05 --out $OUT/fig26-k10
fi
run floors && $R sweep --preset paper --set grains=300 --set elements=1 --vary floor.kind=column,smooth,full \
  --vary specimen.depth=0.2e-3,0.4e-3 --out $OUT/floors-k1
# The 3,000-grain heap runs out beyond the default floor (4 x the column's
# width, 8.9 mm): a 20 mm floor keeps its toe on it.
run fig27 && $R sweep --preset paper --set grains=3000 --set floor.length=20e-3 --vary elements=1,10 --jobs 1 \
  --checkpoint-every 0.02 --out $OUT/fig27-3000
# Seed-to-seed scatter of 600 ten-sphere clumps (K = 10 of fig22 is seed 1).
run scatter-k10 && $R sweep --preset paper --set elements=10 --vary seed=2,3 --jobs 1 --out $OUT/scatter-k10-600
exit 0
