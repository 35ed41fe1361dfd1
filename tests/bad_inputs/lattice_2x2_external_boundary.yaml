nodes:
  sheet: {type: lattice, nx: 2, ny: 2}
components:
  - type: membrane_patch
    on: sheet
    boundary_nodes: external
solver: {modes: 1}
