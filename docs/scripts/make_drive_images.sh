#!/usr/bin/env bash
# Driven figures of the 150 x 150 fixed-edge sheet at the seed's repeated eigenvalues (modes 2/3
# and 14/15) for three drive points, for docs/driven-response.md; with the canonical modes beside.
#   bash docs/scripts/make_drive_images.sh [path/to/chladni]
set -euo pipefail
cd "$(dirname "$0")/../.."
chladni=${1:-build/bin/chladni}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
points=("0.3,0.7" "0.15,0.4" "0.5,0.5")
for mode in 3 14; do
  for k in 1 2 3; do
    "$chladni" drive scenarios/seed/membrane_fixed_150.yaml --at "${points[k-1]}" --mode "$mode" \
      --zeta 0.001 --figure-size 360 --out "$work/m${mode}_p$k" > /dev/null
    cp "$work/m${mode}_p$k/figures/response_001_sheet_sand.png" "docs/images/drive_m${mode}_p${k}_sand.png"
  done
done
"$chladni" drive scenarios/seed/fabric_reinforced.yaml --at 0.5,0.02 --probe 0.5,0.5 \
  --frequency-range 0:10:2000 --figure-size 480 --out "$work/frf" > /dev/null
cp "$work/frf/figures/frf.png" docs/images/drive_fabric_frf.png
echo "docs/images updated"
