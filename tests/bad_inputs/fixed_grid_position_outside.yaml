nodes:
  sheet: {type: lattice, nx: 30, ny: 30}
components:
  - type: membrane_patch
    on: sheet
fixed: ["sheet(31,2)"]
