# Seed §3.2, type 0: a 150 x 150 fabric sheet with all four edges fixed (seed Figures 13-16).
name: membrane_fixed_150
description: "Seed §3.2, type 0: a 150 x 150 fabric sheet with all four edges fixed (seed Figures 13-16)."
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

solver:
  modes: 20
