scenario: scenarios/hover.yaml
samples: 600000
vary:
  - {key: controller.type, grid: [pd, fuzzy]}
