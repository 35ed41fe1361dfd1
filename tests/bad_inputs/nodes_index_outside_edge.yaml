nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: {set: sheet.bottom, indices: [1, 11]}
    k: 1
