components: [
  - type: membrane_patch
