scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: airframe.mass_kg, mode: scale, choice: [0.9, 1.1]}
