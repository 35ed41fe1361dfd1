nodes:
  sheet: {nx: 10, ny: 10}
components:
  - {type: membrane_patch, on: sheet, Fs: 1, m: 1, d: 1}
solver: {modes: 4, max_frequency_hz: 0.1}
