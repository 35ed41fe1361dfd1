# check applies the chosen backend's limits, as run does: 80 x 80 free nodes > 6000
nodes:
  sheet: {type: lattice, nx: 80, ny: 80}
components:
  - type: membrane_patch
    on: sheet
    left: free
    right: free
    bottom: free
    top: free
  - type: anchor_spring
    at: sheet.corners
    k: 1
