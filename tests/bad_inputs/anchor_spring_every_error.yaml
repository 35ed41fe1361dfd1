nodes:
  sheet: {type: lattice, nx: 50, ny: 50}
components:
  - type: membrane_patch
    on: sheet
  - type: anchor_spring
    name: a
    at: {set: sheet.boundary, indices: [1501]}
    k: 1
  - type: anchor_spring
    name: b
    at: {set: sheet, per_edge: 2.5}
    k: 1
  - type: anchor_spring
    name: c
    at: {set: sheet, per_edge: 60}
    k: 1
