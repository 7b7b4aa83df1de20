# A turbulence intensity below zero is not physical.
world:
  wind:
    turbulence: {w20_m_s: -3}
