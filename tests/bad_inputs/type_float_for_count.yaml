nodes:
  sheet: {type: lattice, nx: 10.5, ny: 10}
components:
  - type: membrane_patch
    on: sheet
