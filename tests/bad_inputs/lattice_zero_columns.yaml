nodes:
  sheet: {type: lattice, nx: 0, ny: 10}
components:
  - type: membrane_patch
    on: sheet
