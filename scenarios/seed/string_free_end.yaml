# Seed §2.3 (Figure 7): the same string with its last mass free (no wall to the right), so the
# last row of A is [1 -1] (Appendix B, typeProblem = 1). Exact λ_j = 2 - 2cos((2j-1)π/(2n+1)):
# mode j is (2j-1)/4 of a sine period (the seed's text says "i/4").
name: string_free_end
description: "Seed §2.3, Figure 7: a 100-mass string fixed at the first end, free at the last, c = 1."
parameters:
  n: 100  # number of masses (seed: n = 100)
  Fs: 1   # spring force [N]
  m: 1    # node mass [kg]
  d: 1    # spring length [m]; c = Fs/(m d) = 1
components:
  - type: string
    name: string
    n: $n
    Fs: $Fs
    m: $m
    d: $d
    left: fixed
    right: free   # seed: z''_n = c (z_{n-1} - z_n)
solver:
  modes: 10
