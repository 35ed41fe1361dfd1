# Seed §5.1 (Figure 22): a free circular wire of n = 100 nodes, c = EI/(μh⁴) = 1. The periodic
# stencil [1 -4 6 -4 1] (Appendix C) has exact eigenvalues (2 - 2cos(2πj/n))²: one zero mode
# (j = 0, the ring moving up and down) and degenerate sin/cos pairs for 0 < j < n/2.
name: wire_free
description: "Seed §5.1, Figure 22: a free 100-node circular wire, c = EI/(μh⁴) = 1; a zero mode, then degenerate pairs."
parameters:
  n: 100   # nodes (seed: n = 100)
  EI: 1    # bending stiffness [N m²]
  mu: 1    # mass per length [kg/m]
  h: 1     # node spacing [m]; c = EI/(mu h^4) = 1
components:
  - type: closed_wire
    name: wire
    n: $n
    EI: $EI
    mu: $mu
    h: $h
solver:
  modes: 11   # the zero mode and five pairs
