# Seed §3.3, type 2: a 50 x 50 fabric sheet held only at its four corners, each still tied to its two outside fixed points.
name: membrane_fixed_corners_50
description: "Seed §3.3, type 2: a 50 x 50 fabric sheet held only at its four corners, each still tied to its two outside fixed points."
parameters:
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m]; c = Fs/(m d) = 1, as in the seed
nodes:
  sheet: {type: lattice, nx: 50, ny: 50, spacing: $d}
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
