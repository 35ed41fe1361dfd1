components:
  - type: string
    n: 5
  - type: membrane_patch
    on: sheet
