# A simply supported square plate of side 1 (D = 1, rho_h = 1): sqrt(eigenvalue) converges to
# omega a^2 sqrt(rho h / D) = pi^2 (m^2 + n^2), exactly (Leissa, NASA SP-160, eq. 4.20).
name: simply_supported_square_plate
plugins: [../build/libkirchhoff_plate.so]
parameters:
  n: 65
nodes:
  sheet: {type: lattice, nx: $n, ny: $n, spacing: $1/(n-1)}
components:
  - type: kirchhoff_plate
    on: sheet
    left: simply_supported
    right: simply_supported
    bottom: simply_supported
    top: simply_supported
fixed: sheet.boundary          # supported edges: w = 0 on their nodes
solver: {backend: eigen, modes: 10}
