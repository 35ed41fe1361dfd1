nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
 components:
  - type: membrane_patch
