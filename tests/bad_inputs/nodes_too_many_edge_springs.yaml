nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: {set: sheet, per_edge: 9}
    k: 1
