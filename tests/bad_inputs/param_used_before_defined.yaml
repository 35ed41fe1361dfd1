parameters:
  d: $1/(n-1)
  n: 10
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    d: $d
