# Seed §6 (Figures 28-33): a 1 m × 1 m fabric of n × n nodes whose boundary ring is a steel wire,
# held by springs at the four corners and at edge_springs extra nodes per edge (§6.3), in the
# consistent symmetric model of docs/physics-notes (the seed's own §6 matrix mixes signs):
#   K = canvas springs Fs/d between neighbours with at least one interior node
#     + wire bending EI/d³·[1 -4 6 -4 1] around the 4(n-1) boundary nodes
#     + anchors Fc/b at the corners and the extra nodes;
#   M = 0.25/(n²-4n) per canvas node (250 g/m², seed §6.2) and μd per wire node; d = 1/(n-1).
# Sweeps: --set Fs=100, --set Fc=100, --set Fc=1e4, --set edge_springs=3 (or 75).
name: fabric_reinforced
description: "Seed §6: a 150 x 150 fabric with a steel wire around its edge, corner springs and edge_springs extra springs per edge (consistent model)."
parameters:
  n: 150               # nodes per row and column (seed: n = 150)
  Fs: 1                # canvas spring force [N] (seed: Fcanvas)
  Fc: 1                # anchor spring force [N] (seed: Fcorner)
  edge_springs: 0      # extra springs per edge, v of §6.3
  b: 0.05              # anchor spring length [m]
  E: 2e11              # steel wire, as in §5.2 [Pa]
  I: 7.85398e-13       # [m^4]
  mu: 2.52898e-2       # [kg/m]
  d: $1/(n-1)          # node spacing [m] (seed: d = L/(n-1), L = 1 m)
  m: $0.25/(n^2-4*n)   # canvas node mass [kg] (seed §6.2: ≈ 1.14155e-5 at n = 150)
nodes:
  sheet: {type: lattice, nx: $n, ny: $n, spacing: $d}
components:
  - type: membrane_patch
    name: canvas
    on: sheet
    Fs: $Fs            # stiffness Fs/d per spring; c_d = Fs/(m d) ≈ 1.30524e7·Fs s⁻² (seed)
    m: $m
    left: free         # the edge is the wire, not a wall
    right: free
    bottom: free
    top: free
    boundary_nodes: external   # boundary nodes and boundary-boundary links belong to the wire
  - type: closed_wire
    name: wire
    path: sheet.boundary       # the 4(n-1) boundary nodes, counter-clockwise
    E: $E
    I: $I
    mu: $mu                    # wire node mass μd
    h: $d                      # c_w = EI/(μd⁴) ≈ 3.0614e9 s⁻² (seed)
  - type: anchor_spring
    name: springs
    at:
      - sheet.corners
      - {set: sheet, per_edge: $edge_springs, placement: seed}   # floor(s(n-1)/(v+1)) + 1
    Fc: $Fc
    b: $b                      # stiffness Fc/b; c_s = Fc/(bμd) ≈ 1.17834e5·Fc s⁻² at a wire node
solver:
  modes: 20
