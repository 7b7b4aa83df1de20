scenario: scenarios/hover.yaml
sampels: 4
vary: []
