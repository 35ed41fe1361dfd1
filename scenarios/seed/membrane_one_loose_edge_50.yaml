# Seed §3.2, type 1: a 50 x 50 fabric sheet whose bottom edge is loose.
name: membrane_one_loose_edge_50
description: "Seed §3.2, type 1: a 50 x 50 fabric sheet whose bottom edge is loose."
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
    bottom: free
solver:
  modes: 20
