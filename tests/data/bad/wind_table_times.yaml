# Wind table rows must come in increasing time.
world:
  wind:
    table:
      - [0, 0, 0, 0]
      - [2, 1, 0, 0]
      - [1, 2, 0, 0]
