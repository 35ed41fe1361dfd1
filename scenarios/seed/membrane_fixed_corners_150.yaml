# Seed §3.3, type 2: a 150 x 150 fabric sheet held only at its four corners (seed Figures 17-18).
name: membrane_fixed_corners_150
description: "Seed §3.3, type 2: a 150 x 150 fabric sheet held only at its four corners (seed Figures 17-18)."
parameters:
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m]; c = Fs/(m d) = 1, as in the seed
nodes:
  sheet: {type: lattice, nx: 150, ny: 150, spacing: $d}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: $Fs
    m: $m
    d: $d
    left: free
    right: free
    bottom: free
    top: free
    corner_ties: 2
solver:
  modes: 20
