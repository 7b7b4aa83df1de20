# tests/cli: owned by that area
