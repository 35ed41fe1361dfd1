# Seed type 3 ('completely loose'), exactly as the seed's code builds it: every edge free, yet each corner keeps one spring to a fixed point, so K is nonsingular.
name: membrane_loose_50
description: "Seed type 3 ('completely loose'), exactly as the seed's code builds it: every edge free, yet each corner keeps one spring to a fixed point, so K is nonsingular."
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
    corner_ties: 1
solver:
  modes: 20
