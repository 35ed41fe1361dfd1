components:
  - type: {name: membrane_patch}
