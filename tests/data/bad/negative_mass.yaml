# validate() in models/airframe.cpp rejects it; the message points at the key.
airframe:
  mass_kg: -0.468
