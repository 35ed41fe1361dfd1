components:
  - type: closed_wire
    n: 12
    EI: 1
