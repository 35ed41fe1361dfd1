nodes:
  sheet: {type: lattice, nx: 10, ny: -3}
components:
  - type: membrane_patch
    on: sheet
