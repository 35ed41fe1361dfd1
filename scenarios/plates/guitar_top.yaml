# A free guitar-top-like plate of spruce with a sound hole, before gluing: a spline outline
# (48 cm long, lower bout 37 cm, upper bout 28 cm, waist 24 cm; usual proportions, no particular
# instrument), a round sound hole of radius 4.3 cm, grain along the long axis (y: grain_angle
# 90), and a graduated thickness read from a table (guitar_top_thickness.csv: x, y, h on a 5 cm
# grid, bilinear; 2.8 mm at the centre to 2.2 mm at the rim). Spruce as in violin_top.yaml.
# Run with: chladni run scenarios/plates/guitar_top.yaml --out out/guitar_top
name: guitar_top
description: "A free spruce guitar-top-like plate with a sound hole and a thickness table."
nodes:
  plate:
    type: mesh
    # Control points [m], counter-clockwise from the bottom, right half then left.
    outline:
      spline: [[0, -0.240], [0.090, -0.232], [0.150, -0.205], [0.183, -0.150], [0.185, -0.090],
               [0.165, -0.035], [0.125, 0.010], [0.122, 0.040], [0.135, 0.085], [0.140, 0.140],
               [0.118, 0.195], [0.070, 0.230], [0, 0.240],
               [-0.070, 0.230], [-0.118, 0.195], [-0.140, 0.140], [-0.135, 0.085],
               [-0.122, 0.040], [-0.125, 0.010], [-0.165, -0.035], [-0.185, -0.090],
               [-0.183, -0.150], [-0.150, -0.205], [-0.090, -0.232]]
    holes: [{circle: {radius: 0.043}, center: [0, 0.095], name: sound_hole}]
    size: 0.01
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
    thickness: {table: guitar_top_thickness.csv}
solver:
  modes: 12
  # The top modes' Ritz vectors converge last; a tighter tolerance keeps every mode's angle bound
  # below 1e-6 (tests/cli/test_all_scenarios.cpp).
  tolerance: 1e-13
