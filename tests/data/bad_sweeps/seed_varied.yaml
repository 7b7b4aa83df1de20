scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: seed, list: [1, 2]}
