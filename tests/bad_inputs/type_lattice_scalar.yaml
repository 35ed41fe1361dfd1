nodes:
  sheet: 10
components:
  - type: membrane_patch
    on: sheet
