# Seed §2.2 (Figure 6): a string of n = 100 masses fixed at both ends, c = Fs/(m d) = 1.
# Seed Appendix B builds A = toeplitz([-2 1 0 ...]) and solves z'' = c A z; chladni solves the same
# system as K x = λ M x with λ = ω² = -(seed eigenvalue): exact λ_j = 2 - 2cos(jπ/(n+1)).
name: string_fixed
description: "Seed §2.2, Figure 6: a 100-mass string fixed at both ends, c = Fs/(m d) = 1."
parameters:
  n: 100  # number of masses (seed: n = 100)
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m] (seed: d = L/(n+1)); c = Fs/(m d) = 1, as in the seed
components:
  - type: string
    name: string
    n: $n
    Fs: $Fs
    m: $m
    d: $d
    left: fixed   # spring to the wall: row [-2 1]
    right: fixed  # row [1 -2]
solver:
  modes: 10
