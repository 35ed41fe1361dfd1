# A mass of 1e-320 kg is positive but subnormal (below 2.2e-308): it passes `m > 0`, carries
# fewer than 53 bits and its squares are zero.
nodes:
  sheet: {type: lattice, nx: 10, ny: 10}
components:
  - type: membrane_patch
    on: sheet
    m: 1e-320
