airframe:
  inertia_kg_m2: [1.0e-3, 1.0e-3, 5.0e-3]
