components:
  - type: beam_segment
    n: 10
    EI: -1
