# The same anchor as range_scale_anchor_huge.yaml, through `chladni run`: it must stop before
# the solve with the same input error (exit 2), not fail in the solver (exit 3).
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    name: corners
    at: sheet.corners
    k: 1e200
