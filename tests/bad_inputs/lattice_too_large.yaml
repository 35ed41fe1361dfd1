nodes:
  sheet: {type: lattice, nx: 20000, ny: 20000}
components:
  - type: membrane_patch
    on: sheet
