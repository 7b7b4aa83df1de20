scenario: {duration_s: -1}
samples: 4
vary: []
