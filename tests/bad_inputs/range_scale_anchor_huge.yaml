# An anchor spring of 1e200 N/m: its stiffness entry is too large to square. Before the scale
# check this passed `check` and `run` exited 3 with "TridiagEigen: eigen decomposition failed".
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    name: corners
    at: sheet.corners
    k: 1e200
