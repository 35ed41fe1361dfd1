nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
components:
  - type: closed_wire
    path: {set: sheet.boundary, indices: [1, 2]}
    h: 1
    EI: 1
    mu: 1
