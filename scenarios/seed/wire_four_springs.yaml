# Seed §5.2 (Figures 24-26): a steel ring of 1 m with n = 80 nodes (h = 1/80 m), held at the four
# equidistant nodes 1, k+1, 2k+1, 3k+1 (k = n/4 = 20) by springs of length b under force Fc.
# Steel wire of 2 mm diameter: E = 2e11 Pa, I = π/4·(1e-3)⁴ m⁴, μ = 8050·π·1e-6 kg/m.
# Then c_w = EI/(μh⁴) = 2.5441e8 s⁻² and c_s = Fc/(bμh) = 6.32666e4·Fc s⁻² (seed §5.2).
# Fc = 10 is the seed's Figure 24; --set Fc=100 gives Figure 25, --set Fc=1000 Figure 26.
name: wire_four_springs
description: "Seed §5.2, Figures 24-26: a 1 m steel ring of 80 nodes on four springs (Fc = 10; set Fc=100 or 1000)."
parameters:
  n: 80              # nodes on the ring (seed: k = 20, n = 4k)
  length: 1          # circumference [m]
  E: 2e11            # elastic modulus of steel [Pa]
  I: 7.85398e-13     # second moment of area π/4·(1e-3)^4 [m^4]
  mu: 2.52898e-2     # mass per length ρ·π·(1e-3)^2, ρ = 8050 kg/m^3 [kg/m]
  b: 0.05            # spring length [m]
  Fc: 10             # spring force [N] (seed Figure 24; 100 and 1000 for Figures 25, 26)
components:
  - type: closed_wire
    name: wire
    n: $n
    length: $length
    E: $E
    I: $I
    mu: $mu
  - type: anchor_spring
    name: springs
    at: {set: wire, indices: [1, 21, 41, 61]}   # nodes 1, k+1, 2k+1, 3k+1
    Fc: $Fc
    b: $b          # stiffness Fc/b, so the diagonal of M⁻¹K gains c_s = Fc/(b μ h)
solver:
  modes: 20
