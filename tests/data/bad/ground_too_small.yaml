# The ground is a finite square; it must outlast the divergence limit (engine/sim.cpp).
limits:
  max_position_m: 2.0e5
