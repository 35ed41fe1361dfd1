# Entries within range (K ≈ 4e100, M = 1e-60) but an eigenvalue scale K/M ≈ 4e160 that the
# solvers cannot square.
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    Fs: 1e100
    m: 1e-60
