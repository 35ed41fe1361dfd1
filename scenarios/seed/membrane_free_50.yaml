# A truly free 50 x 50 sheet: no edge or corner is tied, so the whole sheet moving up and down is a zero-frequency mode.
name: membrane_free_50
description: "A truly free 50 x 50 sheet: no edge or corner is tied, so the whole sheet moving up and down is a zero-frequency mode."
parameters:
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m]; c = Fs/(m d) = 1, as in the seed
nodes:
  sheet: {type: lattice, nx: 50, ny: 50, spacing: $d}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: $Fs
    m: $m
    d: $d
    left: free
    right: free
    bottom: free
    top: free
solver:
  modes: 20
