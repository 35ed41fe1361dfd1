# A tension of 1e-200 N on masses of 1 kg: eigenvalues of 1e-200, whose inverses (shift-invert)
# overflow. Before the scale check `run` exited 3 with "the solver returned a non-finite
# eigenvalue".
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    Fs: 1e-200
