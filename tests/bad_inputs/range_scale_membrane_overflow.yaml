# A sheet whose tension and mass are 310 orders of magnitude apart: its stiffness entries (4e300)
# are too large to square, and K/M = 4e310 overflows. Before the scale check this passed `check`
# and `run` exited 3 with Spectra's "TridiagEigen: eigen decomposition failed".
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: 1e300
    m: 1e-10
