nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: {set: sheet, per_edge: 2, indices: [1]}
    k: 1
