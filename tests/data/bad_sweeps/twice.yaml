scenario: scenarios/hover.yaml
samples: 4
set: [airframe.mass_kg=0.5]
vary:
  - {key: airframe.mass_kg, uniform: {low: 0.4, high: 0.5}}
