# A fuzzy config whose first channel points at a bad rule table (tests/controllers/test_fuzzy.cpp).
channels:
  x:
    rules: unknown_term.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
