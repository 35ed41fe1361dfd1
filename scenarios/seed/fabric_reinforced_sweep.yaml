# Seed §6.4 (Figures 28-33) as one sweep: the 150 x 150 reinforced fabric of
# fabric_reinforced.yaml with the canvas spring force Fs, the corner spring force Fc and the
# number of extra springs per edge varied together, 20 modes at each of the 18 points, and the
# modes tracked from point to point by MAC (docs/seed-comparison.md, "The seed's sweep").
#   chladni sweep scenarios/seed/fabric_reinforced_sweep.yaml --out out/sweep
name: fabric_reinforced_sweep
description: "Seed §6: Fs in {1, 100} x Fc in {1, 100, 1e4} x edge_springs in {0, 3, 75} on the 150 x 150 reinforced fabric, 20 modes, tracked."
parameters:
  n: 150
  Fs: 1
  Fc: 1
  edge_springs: 0
  b: 0.05
  E: 2e11
  I: 7.85398e-13
  mu: 2.52898e-2
  d: $1/(n-1)
  m: $0.25/(n^2-4*n)
nodes:
  sheet: {type: lattice, nx: $n, ny: $n, spacing: $d}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: $Fs
    m: $m
    left: free
    right: free
    bottom: free
    top: free
    boundary_nodes: external
  - type: closed_wire
    name: wire
    path: sheet.boundary
    E: $E
    I: $I
    mu: $mu
    h: $d
  - type: anchor_spring
    name: springs
    at:
      - sheet.corners
      - {set: sheet, per_edge: $edge_springs, placement: seed}
    Fc: $Fc
    b: $b
solver:
  modes: 20
sweep:
  combine: grid          # every combination; the last parameter varies fastest
  over:
    Fs: [1, 100]
    Fc: [1, 100, 1e4]
    edge_springs: [0, 3, 75]
