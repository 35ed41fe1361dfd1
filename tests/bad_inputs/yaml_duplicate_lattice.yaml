nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
  sheet: {type: lattice, nx: 4, ny: 4}
components:
  - type: membrane_patch
    on: sheet
