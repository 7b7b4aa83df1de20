# The intensities are MIL-F-8785C's light, moderate and severe.
world:
  wind:
    turbulence: {intensity: moderat}
