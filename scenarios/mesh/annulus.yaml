# An annulus clamped on both circles: outer radius 0.2 m, inner 0.08 m, T = 1000 N/m,
# ρ = 0.25 kg/m². Its modes come in pairs (cos nθ, sin nθ), which the mesh splits slightly.
name: mesh_annulus
description: "An annulus clamped on both rims, meshed by gmsh."
parameters:
  R: 0.2
  r: 0.08
nodes:
  ring: {type: mesh, outline: {circle: {radius: $R}}, holes: [{circle: {radius: $r}, name: inner}], size: 0.006}
components:
  - {type: membrane, on: ring, T: 1000, rho: 0.25}
solver:
  modes: 10
