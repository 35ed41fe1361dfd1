#!/usr/bin/env bash
# Regenerates the pictures in docs/images from the seed scenarios with the project's own figures.
#   bash docs/scripts/make_images.sh [path/to/chladni]
set -euo pipefail
cd "$(dirname "$0")/../.."
chladni=${1:-build/bin/chladni}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { # scenario output-name options...
  "$chladni" run "scenarios/seed/$1.yaml" --out "$work/$2" -q --figure-size 480 "${@:3}" > /dev/null
}
run membrane_fixed_150 membrane_fixed_150 --figures all --modes 14
run membrane_fixed_corners_150 membrane_fixed_corners_150 --modes 14
run fabric_reinforced fabric_reinforced --modes 6
run fabric_reinforced fabric_pinned --modes 6 --set edge_springs=75 --set Fc=10000
run wire_four_springs wire_four_springs --modes 5 --set Fc=1000
run beam_cantilever beam_cantilever --modes 3
cp "$work/membrane_fixed_150/figures/mode_014_sheet_gray.png" docs/images/membrane_fixed_150_mode14_gray.png
cp "$work/membrane_fixed_150/figures/mode_014_sheet_sand.png" docs/images/membrane_fixed_150_mode14_sand.png
cp "$work/membrane_fixed_150/figures/mode_004_sheet_surface.png" docs/images/membrane_fixed_150_mode4_surface.png
cp "$work/membrane_fixed_corners_150/figures/mode_014_sheet_sand.png" docs/images/membrane_fixed_corners_150_mode14_sand.png
cp "$work/fabric_reinforced/figures/mode_005_sheet_sand.png" docs/images/fabric_reinforced_mode5_sand.png
cp "$work/fabric_pinned/figures/mode_005_sheet_sand.png" docs/images/fabric_reinforced_pinned_mode5_sand.png
cp "$work/wire_four_springs/figures/mode_005_wire_ring.png" docs/images/wire_four_springs_Fc1000_mode5.png
cp "$work/beam_cantilever/figures/modes_beam.png" docs/images/beam_cantilever_modes.png
# The seed's sweep, without point figures: its frequency plot against Fc and one MAC matrix.
"$chladni" sweep scenarios/seed/fabric_reinforced_sweep.yaml --figures none --quiet --out "$work/sweep"
cp "$work/sweep/figures/frequency_vs_Fc__Fs_1__edge_springs_0.png" docs/images/sweep_frequency_vs_Fc.png
cp "$work/sweep/figures/mac_point_0004.png" docs/images/sweep_mac_point4.png
echo "docs/images updated"
