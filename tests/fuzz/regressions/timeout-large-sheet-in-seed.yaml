# Seed В§3.2, type 0: a 90 x 210 fabric sheet (n = 90 across, kееееееееееееееееееееееееееееееееееееееееееееееееееееееееееееееееееее = 210 up) with fixed edges (seed Figures 11-12).
name: membrane_fixed_90x210
description: "Seed В§3.2, type 0: a 90 x 210 fabric sheet (n = 90 across, k = 210 up) with fixed edges (seed Figures 11-12)."
parameters:
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m]; c = Fs/(m d) = 1, as in the seed
nodes:
  sheet: {type: lattice, nx: 90, ny: 210, spacing: $d}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: $Fs
    m: $m
    d: $d

solver:
  modes: 20
