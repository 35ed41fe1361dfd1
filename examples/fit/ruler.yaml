# A steel ruler (30 mm x 1 mm, 30 cm long) clamped at one end on a table, its tip resting on a
# soft spring: the example of `chladni fit` (docs/fit.md). The bending stiffness EI and the spring
# k are the constants to fit; the start values below are the handbook guesses
# (E = 200 GPa, I = b t^3 / 12 = 2.5e-12 m^4, so EI = 0.5 N m^2; a spring of about 50 N/m).
#   chladni fit examples/fit/ruler.yaml --measured examples/fit/ruler_measured.csv \
#     --fit EI,k --out out/ruler_fit
name: ruler
description: "A clamped steel ruler with a spring under its tip: EI and k from its tap tones."
parameters:
  n: 40          # nodes along the ruler
  L: 0.3         # free length [m]
  EI: 0.5        # bending stiffness [N m^2] (start value of the fit)
  k: 50          # tip spring [N/m] (start value of the fit)
  mu: 0.2355     # mass per length [kg/m]: 7850 kg/m^3 x 30 mm x 1 mm
components:
  - {type: beam_segment, name: ruler, n: $n, EI: $EI, mu: $mu, h: $L/n, left: clamped, right: free}
  - {type: anchor_spring, name: tip, at: {set: ruler, indices: [$n]}, k: $k}
solver:
  modes: 8
