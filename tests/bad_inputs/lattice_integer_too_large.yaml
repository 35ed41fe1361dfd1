# 1e19 is a whole number, but past 9e15 doubles skip integers: the message must say it is too
# large, not that it is no integer.
nodes:
  sheet: {type: lattice, nx: 1e19, ny: 10}
components:
  - type: membrane_patch
    on: sheet
