scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: airframe.mass_kg, normal: {mean: 0.468, std: -0.01}}
