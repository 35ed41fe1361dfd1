# A clamped square plate of side 1 (D = 1, rho_h = 1); Leissa (NASA SP-160, Table 4.23) gives
# omega a^2 sqrt(rho h / D) = 35.99, 73.41, 73.41, 108.27, ...
name: clamped_square_plate
plugins: [../build/libkirchhoff_plate.so]
parameters:
  n: 65
nodes:
  sheet: {type: lattice, nx: $n, ny: $n, spacing: $1/(n-1)}
components:
  - type: kirchhoff_plate
    on: sheet
    left: clamped
    right: clamped
    bottom: clamped
    top: clamped
fixed: sheet.boundary          # clamped edges: w = 0 on their nodes; the slope is in the stencil
solver: {backend: eigen, modes: 6}
