# Cheeseman-Bennett diverges at z = R/4: the clip height must stay above it.
world:
  ground_effect: {enabled: true, min_height_ratio: 0.2}
