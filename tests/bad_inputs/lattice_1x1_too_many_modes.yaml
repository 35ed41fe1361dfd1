nodes:
  sheet: {type: lattice, nx: 1, ny: 1}
components:
  - type: membrane_patch
    on: sheet
solver: {modes: 2}
