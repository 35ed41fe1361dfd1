components:
  - type: string
    n: 10
  - type: anchor_spring
    at: {set: string, per_edge: 2}
    k: 1
