nodes:
  sheet: {type: lattice, nx: 10, ny: 10, spacing: -.inf}
components:
  - type: membrane_patch
    on: sheet
