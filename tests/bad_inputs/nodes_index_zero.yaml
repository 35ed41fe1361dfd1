nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: {set: sheet, indices: [0]}
    k: 1
