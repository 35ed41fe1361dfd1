nodes:
  sheet: {type: lattice, nx: 1e400, ny: 10}
components:
  - type: membrane_patch
    on: sheet
