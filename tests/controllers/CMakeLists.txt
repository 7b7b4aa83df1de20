# tests/controllers: owned by that area
