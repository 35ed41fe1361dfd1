components:
  - membrane_patch
