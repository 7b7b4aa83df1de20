# tests/render: owned by that area
