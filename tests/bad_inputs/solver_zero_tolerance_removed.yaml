nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
solver: {modes: 4, zero_tolerance: 1e-6}
