components:
  - on: sheet
