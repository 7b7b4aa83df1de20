# A gust reaches its amplitude over a positive length.
world:
  wind:
    gusts:
      - {amplitude_m_s: [0, 3, 0], length_m: [10, 0, 10], speed_m_s: 5}
