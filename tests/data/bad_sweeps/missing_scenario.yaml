scenario: no_such_scenario.yaml
samples: 4
vary: []
