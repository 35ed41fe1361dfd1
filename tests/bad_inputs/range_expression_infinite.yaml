parameters: {d: 0}
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    Fs: $1/d
