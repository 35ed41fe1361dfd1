nodes:
  sheet: {type: lattice, nx: 1e15, ny: 10}
components:
  - type: membrane_patch
    on: sheet
