# tests/estimation: the identification of an airframe from flight logs, against the logs' known airframes.
quadsim_unit_tests(estimation quadsim_estimation)
