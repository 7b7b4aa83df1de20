scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: airframe.mass_kg, uniform: {low: 0.4, high: 0.5}, list: [0.4]}
