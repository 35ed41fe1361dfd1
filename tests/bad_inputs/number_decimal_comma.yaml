nodes:
  sheet:
    type: lattice
    nx: 10
    ny: 10
    spacing: 0,01
components:
  - type: membrane_patch
    on: sheet
