# A fuzzy config whose first channel points at a bad rule table (tests/scenario/test_config_files.cpp);
# the others at the shipped tables.
channels:
  x:
    rules: unknown_term.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
  y:
    rules: rules/x.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
  z:
    rules: rules/x.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
  phi:
    rules: rules/x.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
  theta:
    rules: rules/x.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
  psi:
    rules: rules/x.csv
    error: {scale: 1.0}
    rate: {scale: 1.0}
    output: {neutral: 0.0, gain: 1.0}
