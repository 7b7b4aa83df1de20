scenario: scenarios/hover.yaml
samples: 4
vary:
  - {key: controller.type, choice: []}
