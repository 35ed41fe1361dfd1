parameters:
  Fs: 1
  Fs: 2
nodes:
  sheet: {type: lattice, nx: 0, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    Fss: 2
    m: -1
  - type: anchr_spring
solver:
  modes: many
  tolerence: 1
