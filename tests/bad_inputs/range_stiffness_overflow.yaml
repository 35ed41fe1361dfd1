nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: sheet.corners
    Fc: 1e300
    b: 1e-300
