nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
components:
  - type: anchor_spring
    at: sheet
    k: 1
