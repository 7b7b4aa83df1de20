# tests/engine: owned by that area
