nodes:
  sheet: {type: lattice, nx: 3, ny: 3}
