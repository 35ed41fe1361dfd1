# A free violin-top-like plate of spruce, as a luthier taps it before gluing: a spline through
# the control points below (a body 35 cm long, bouts 20.8 and 16.8 cm, waist 11.4 cm; shaped
# after the usual proportions, not any particular instrument), grain along the long axis (y:
# grain_angle 90), arched thickness graduated from 3.0 mm at the centre to about 2.4 mm at the
# edge. Spruce constants: Sitka spruce in the Wood Handbook (USDA FPL-GTR-190), E_L = 10.8 GPa,
# E_R/E_L = 0.078, G_LR/E_L = 0.064, ν_LR = 0.372, 450 kg/m³ (docs/plates.md). After the three
# rigid modes come a twist (a nodal cross) and bendings across and along the grain.
# Run with: chladni run scenarios/plates/violin_top.yaml --out out/violin_top
name: violin_top
description: "A free spruce violin-top-like plate: spline outline, grain along its length, graduated thickness."
nodes:
  plate:
    type: mesh
    # Control points [m], counter-clockwise from the bottom (the lower bout), right half then left.
    outline:
      spline: [[0, -0.178], [0.055, -0.171], [0.090, -0.148], [0.104, -0.110], [0.100, -0.070],
               [0.080, -0.038], [0.058, -0.012], [0.057, 0.015], [0.070, 0.045], [0.084, 0.080],
               [0.080, 0.118], [0.058, 0.152], [0, 0.170],
               [-0.058, 0.152], [-0.080, 0.118], [-0.084, 0.080], [-0.070, 0.045],
               [-0.057, 0.015], [-0.058, -0.012], [-0.080, -0.038], [-0.100, -0.070],
               [-0.104, -0.110], [-0.090, -0.148], [-0.055, -0.171]]
    size: 0.006
    order: 2
components:
  - type: plate
    on: plate
    Ex: 10.8e9
    Ey: 0.842e9
    Gxy: 0.691e9
    nuxy: 0.372
    grain_angle: 90
    density: 450
    thickness: {expression: "0.0030 - 0.0006 * ((x / 0.104)^2 + (y / 0.178)^2)"}
solver:
  modes: 12
  # A tighter tolerance keeps every mode's angle bound below 1e-6 (tests/cli/test_all_scenarios.cpp).
  tolerance: 1e-13
