controller:
  type: fuzzy
  config: rules/fuzzy_v2.yaml
