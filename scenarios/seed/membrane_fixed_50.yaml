# Seed §3.2, type 0: a 50 x 50 fabric sheet with all four edges fixed.
name: membrane_fixed_50
description: "Seed §3.2, type 0: a 50 x 50 fabric sheet with all four edges fixed."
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

solver:
  modes: 20
