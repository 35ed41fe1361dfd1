nodes:
  sheet: {type: lattice, nx: 1, ny: 1}
components:
  - type: membrane_patch
    on: sheet
    boundary_nodes: external
solver: {modes: 1}
