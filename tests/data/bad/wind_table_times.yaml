# Wind table rows must come in increasing time.
world:
  wind:
    table_W_m_s:
      - [0, 0, 0, 0]
      - [2, 1, 0, 0]
      - [1, 2, 0, 0]
