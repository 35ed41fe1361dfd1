# A 1 x 1 lattice has no nodes between its corners: the message must say so rather than ask for
# a per_edge "between 0 and -1".
nodes:
  sheet: {type: lattice, nx: 1, ny: 1}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    at: {set: sheet, per_edge: 2}
    k: 1
