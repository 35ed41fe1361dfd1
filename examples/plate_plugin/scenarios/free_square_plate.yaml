# Chladni's metal plate: a free square plate (steel-like Poisson ratio 0.3) whose sand figures are
# the ones in Chladni's "Entdeckungen über die Theorie des Klanges" (1787). The plate has side 1,
# D = 1 and rho_h = 1, so sqrt(eigenvalue) is Leissa's frequency parameter omega a^2 sqrt(rho h / D).
# The first three modes are the rigid-body zero modes (a translation and two rotations).
name: free_square_plate
description: Free square Kirchhoff plate, nu = 0.3 - Chladni's sand figures
plugins: [../build/libkirchhoff_plate.so]
parameters:
  n: 81
nodes:
  sheet: {type: lattice, nx: $n, ny: $n, spacing: $1/(n-1)}
components:
  - type: kirchhoff_plate
    on: sheet
    D: 1
    rho_h: 1
    nu: 0.3
solver: {backend: eigen, modes: 18}
