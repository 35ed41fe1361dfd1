# A circular drum: a membrane on the lattice points inside a circle of radius R spacings, its
# missing neighbours fixed (the clamped rim). With Fs = m = d = 1 the eigenvalues approach the
# circular membrane's, λ = (j_mn / R)²: j01 = 2.4048, j11 = 3.8317 (a pair), j21 = 5.1356,
# j02 = 5.5201. Build the plugin first (see ../README.md), then
#   chladni run drum.yaml            # or --set R=30 for a coarser drum
name: drum
plugins: [../build/libcircle_lattice.so]
parameters:
  R: 60
nodes:
  drum: {type: circle_lattice, radius: $R}
components:
  - type: membrane_patch
    name: skin
    on: drum
    Fs: 1
    m: 1
    missing: fixed
solver:
  modes: 12
