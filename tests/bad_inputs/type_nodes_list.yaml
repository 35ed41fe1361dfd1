nodes: [sheet]
components:
  - type: membrane_patch
    on: sheet
