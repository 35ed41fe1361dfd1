# A guitar-like polygon top, clamped on its outline, with a free round sound hole off-centre.
# The polygon's edges are the parts edge0 ... edge7 (here all fixed by default), the hole `sound`.
name: mesh_polygon_hole
description: "A polygon plate outline with a free sound hole, membrane on gmsh triangles."
nodes:
  top:
    type: mesh
    outline: {polygon: [[0, 0], [0.3, -0.05], [0.6, 0], [0.65, 0.2], [0.6, 0.4], [0.3, 0.45], [0, 0.4], [-0.05, 0.2]]}
    holes: [{circle: {radius: 0.05}, center: [0.42, 0.2], name: sound}]
    size: 0.012
components:
  - {type: membrane, on: top, T: 500, rho: 0.4, edges: {sound: free}}
solver:
  modes: 10
