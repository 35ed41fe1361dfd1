# Seed §4.3 (Figure 20): a cantilever of n = 50 nodes, c = EI/(μh⁴) = 1. The clamp (z0 = 0,
# z'0 = 0) lies one spacing before node 1, so L = n·h (seed eq. 9 and h = L/n); node n is the free
# tip. M⁻¹K reproduces the seed's A = [7 -4 1; -4 6 -4 1; ...; 1 -4 5 -2; 2 -4 2] (Appendix C)
# with half mass at the tip, the lumped form that makes K symmetric.
name: beam_cantilever
description: "Seed §4.3, Figure 20: a 50-node cantilever beam, clamped before node 1, free at node 50, c = EI/(μh⁴) = 1."
parameters:
  n: 50    # nodes (seed: n = 50)
  EI: 1    # bending stiffness [N m²]
  mu: 1    # mass per length [kg/m]
  h: 1     # node spacing [m]; c = EI/(mu h^4) = 1, as in the seed
components:
  - type: beam_segment
    name: beam
    n: $n
    EI: $EI
    mu: $mu
    h: $h
    left: clamped   # ghost z_-1 = z_1 gives the 7 of row 1
    right: free     # z''_n = z'''_n = 0 give rows [1 -4 5 -2], [2 -4 2]
solver:
  modes: 10
