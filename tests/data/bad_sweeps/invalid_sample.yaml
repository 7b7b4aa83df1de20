scenario: scenarios/hover.yaml
samples: 20
seed: 3
vary:
  - {key: airframe.mass_kg, uniform: {low: -0.2, high: 0.6}}
