parameters: {Fs: 1, springs: 0}
nodes:
  sheet: {type: lattice, nx: 8, ny: 8}
components:
  - type: membrane_patch
    on: sheet
    Fs: $Fs
  - type: anchor_spring
    at: [{set: sheet, per_edge: $springs}]
    k: 1
solver: {modes: 3}
sweep:
  over:
    Fs: []
