nodes:
  sheet: {type: grid, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
