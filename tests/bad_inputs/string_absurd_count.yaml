components:
  - type: string
    n: 1e12
