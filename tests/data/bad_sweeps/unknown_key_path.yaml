scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: airframe.mas_kg, uniform: {low: 0.4, high: 0.5}}
