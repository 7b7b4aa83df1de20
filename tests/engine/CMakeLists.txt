# tests/engine: the Bullet world against closed forms, the tick, sensors, contacts, comparison.
quadsim_unit_tests(engine quadsim_engine)
